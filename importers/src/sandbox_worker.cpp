#include "sandbox_worker.hpp"

#include "sandbox_support.hpp"

#include <fmt/format.h>

#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <system_error>

namespace ocpaudit::detail {

namespace {

// Wire format: a request is framed as a reply is (sandbox_support.hpp, kind
// byte ok); the answer is a framed reply followed by one trailer byte, which
// says whether the child stays for the next request.
constexpr char trailer_stays = 0;
constexpr char trailer_leaves = 1;

/// The trailer after a reply of @p kind: the child stays after an ok one only.
std::span<const char> trailer_of(child_result::kind kind)
{
    return {kind == child_result::kind::ok ? &trailer_stays : &trailer_leaves, 1};
}

[[noreturn]] void serve(pid_t parent, int fd, const sandbox_worker::work_function& work, const sandbox_limits& limits)
{
    const std::string out_of_memory = out_of_memory_message(limits);
    try {
        prepare_child(parent, fd, limits);
    } catch (const std::exception& e) {
        send_framed(fd, child_result::kind::failure, e.what(), std::strlen(e.what()),
                    trailer_of(child_result::kind::failure));
        ::_exit(exit_sent);
    }
    std::string request;
    for (;;) {
        // NOTE: end of file between requests: the parent is done with this worker.
        if (const request_end end = read_request(fd, request); end != request_end::complete)
            ::_exit(end == request_end::closed_between ? exit_sent : exit_send_failed);
        std::optional<child_result::kind> sent;
        try {
            limit_cpu_from_now(limits.timeout_seconds, cpu_hard_limit::unchanged);
            sent = reply_with(fd, [&] { return work(request); }, out_of_memory, trailer_of);
        } catch (const std::exception& e) {
            sent = send_framed(fd, child_result::kind::failure, e.what(), std::strlen(e.what()),
                               trailer_of(child_result::kind::failure))
                       ? std::optional(child_result::kind::failure)
                       : std::nullopt;
        }
        if (!sent) ::_exit(exit_send_failed);
        // NOTE: the trailer went with the reply: only an ok reply's child stays.
        if (*sent != child_result::kind::ok) ::_exit(exit_sent);
    }
}

} // namespace

sandbox_worker::sandbox_worker(work_function work, sandbox_limits limits, child_reuse reuse)
    : m_work(std::move(work)), m_limits(limits), m_reuse(reuse)
{
}

sandbox_worker::~sandbox_worker()
{
    discard();
}

void sandbox_worker::start()
{
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
        throw std::system_error(errno, std::generic_category(), "socketpair");
    unique_fd parent_end(fds[0]);
    unique_fd child_end(fds[1]);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::system_error(errno, std::generic_category(), "fork");
    if (pid == 0) {
        parent_end.reset();
        serve(parent, child_end.get(), m_work, m_limits);
    }
    child_end.reset();
    m_child = std::make_unique<child_process>(pid);
    m_socket = parent_end.release();
    m_answered = 0;
    ++m_started;
}

void sandbox_worker::start_now()
{
    if (!m_child) start();
}

void sandbox_worker::discard()
{
    if (m_socket >= 0) ::close(m_socket);
    m_socket = -1;
    m_child.reset(); // NOTE: kills and reaps a child that is still there
    m_answered = 0;
}

child_result sandbox_worker::run(const std::string& request)
{
    if (m_reuse == child_reuse::fresh_per_request) {
        child_result result = run_once(request);
        discard();
        return result;
    }
    const bool used = m_child && m_answered > 0;
    child_result result = run_once(request);
    if (result.status == child_result::kind::ok || !used) return result;
    // NOTE: this child had answered before; its failure might be theirs. The
    // answer of a fresh child is the request's own.
    return run_once(request);
}

child_result sandbox_worker::run_once(const std::string& request)
{
    start_now();
    const auto deadline = sandbox_clock::now()
                          + std::chrono::duration_cast<sandbox_clock::duration>(
                              std::chrono::duration<double>(m_limits.timeout_seconds));
    if (!send_framed(m_socket, child_result::kind::ok, request.data(), request.size())) {
        // NOTE: a child that went away between requests (killed from outside):
        // one fresh child gets the request.
        discard();
        start();
        if (!send_framed(m_socket, child_result::kind::ok, request.data(), request.size())) {
            discard();
            return sandbox_failure("could not be sent the request");
        }
    }

    std::string data;
    std::size_t expected = reply_header_bytes; // grows to header + payload + trailer once the header is in
    bool header_read = false;
    std::array<char, 1 << 16> buffer; // NOTE: not zero-filled: only what read() wrote is used
    while (data.size() < expected) {
        const auto remaining = deadline - sandbox_clock::now();
        if (remaining <= sandbox_clock::duration::zero()) {
            discard();
            return sandbox_failure(timed_out_message(m_limits.timeout_seconds));
        }
        pollfd p{m_socket, POLLIN, 0};
        const int ready = ::poll(&p, 1, poll_timeout_ms(remaining));
        if (ready < 0) {
            if (errno == EINTR) continue;
            throw std::system_error(errno, std::generic_category(), "poll");
        }
        if (ready == 0) continue;
        const std::size_t want = std::min(buffer.size(), expected - data.size());
        const ssize_t n = ::read(m_socket, buffer.data(), want);
        if (n < 0) {
            if (errno == EINTR || errno == EAGAIN) continue;
            if (errno != ECONNRESET) throw std::system_error(errno, std::generic_category(), "read");
        }
        if (n <= 0) break; // the child is gone
        data.append(buffer.data(), static_cast<std::size_t>(n));
        if (!header_read && data.size() >= reply_header_bytes) {
            header_read = true;
            std::uint64_t length = 0;
            std::memcpy(&length, data.data() + 1, sizeof length);
            if (length > m_limits.max_result_bytes) {
                discard();
                return sandbox_failure(
                    fmt::format("sent a result larger than the limit of {} bytes", m_limits.max_result_bytes));
            }
            expected = reply_header_bytes + static_cast<std::size_t>(length) + 1;
        }
    }

    const bool complete = header_read && data.size() == expected;
    if (complete && data.back() == trailer_stays) {
        data.pop_back();
        child_result result = decode_reply(data);
        if (result.status == child_result::kind::ok) {
            ++m_answered;
            return result;
        }
    }
    if (header_read && data.size() + 1 >= expected) {
        // NOTE: the reply is complete (only the trailer may be missing) and
        // says the child leaves, or the child ended right after it.
        discard();
        data.resize(expected - 1);
        return decode_reply(data);
    }
    // NOTE: the child ended without a complete reply: reap it and say how.
    ::close(m_socket);
    m_socket = -1;
    const std::optional<int> status = m_child->wait_until(deadline);
    m_child.reset();
    m_answered = 0;
    if (!status) return sandbox_failure(timed_out_message(m_limits.timeout_seconds));
    if (WIFEXITED(*status) && WEXITSTATUS(*status) == exit_sent) return decode_reply(data);
    return describe_end(*status);
}

} // namespace ocpaudit::detail
