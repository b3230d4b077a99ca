#include "sandbox_supervisor.hpp"

#include "sandbox_support.hpp"

#include <fmt/format.h>

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <system_error>

namespace ocpaudit::detail {

namespace {

// Wire format: a request is framed as sandbox_worker's (kind byte ok); an
// answer is a framed reply followed by the supervisor's count of children
// started, a native std::uint64_t (one binary, one byte order).
constexpr std::size_t count_bytes = sizeof(std::uint64_t);

// NOTE: sandbox_worker::run may run a request twice (in the used child, then
// in a fresh one), each up to the timeout; the margin covers two forks and the
// relay. Past it the supervisor itself is taken to be stuck.
constexpr double supervisor_margin_seconds = 5.0;

// NOTE: an idle supervisor exits as soon as its socket closes (it only kills
// and reaps its child first); one that does not by then is killed.
constexpr auto supervisor_exit_wait = std::chrono::seconds(1);

/// The supervisor's life: one answer per request until the caller closes the
/// socket, then the child is discarded (in @p worker's destructor) and it exits.
[[noreturn]] void supervise(int fd, std::optional<sandbox_worker>& worker)
{
    // NOTE: the caller's other descriptors (other supervisors' sockets among
    // them) are closed, so that each supervisor sees its own caller's end.
    close_all_descriptors_but(fd);
    int code = exit_sent;
    std::string request;
    for (;;) {
        if (const request_end end = read_request(fd, request); end != request_end::complete) {
            if (end == request_end::closed_within) code = exit_send_failed;
            break;
        }
        child_result result;
        try {
            result = worker->run(request);
        } catch (const std::exception& e) {
            result = sandbox_failure(fmt::format("could not be started: {}", e.what()));
        }
        const std::uint64_t started = worker->children_started();
        if (!send_framed(fd, result.status, result.payload.data(), result.payload.size(),
                         {reinterpret_cast<const char*>(&started), count_bytes})) {
            code = exit_send_failed;
            break;
        }
    }
    worker.reset(); // NOTE: kills and reaps a child that is still there
    ::_exit(code);
}

} // namespace

sandbox_supervisor::sandbox_supervisor(sandbox_worker::work_function work, sandbox_limits limits, child_reuse reuse)
    : m_limits(limits)
{
    m_worker.emplace(std::move(work), limits, reuse);
}

sandbox_supervisor::~sandbox_supervisor()
{
    stop(stop_kind::wait);
}

void sandbox_supervisor::start_now()
{
    if (m_supervisor) return;
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
        throw std::system_error(errno, std::generic_category(), "socketpair");
    unique_fd caller_end(fds[0]);
    unique_fd supervisor_end(fds[1]);
    const pid_t pid = ::fork();
    if (pid < 0) throw std::system_error(errno, std::generic_category(), "fork");
    if (pid == 0) {
        caller_end.reset();
        supervise(supervisor_end.get(), m_worker);
    }
    supervisor_end.reset();
    m_supervisor = std::make_unique<child_process>(pid);
    m_socket = caller_end.release();
}

int sandbox_supervisor::supervisor_pid() const
{
    return m_supervisor ? m_supervisor->pid() : 0;
}

void sandbox_supervisor::stop(stop_kind how)
{
    if (m_socket >= 0) ::close(m_socket);
    m_socket = -1;
    if (m_supervisor) {
        // NOTE: closing the socket lets an idle supervisor discard its child and
        // exit; it is given that long, then killed. (A killed supervisor's child
        // sees its socket close too, and exits.)
        const auto deadline = sandbox_clock::now() + supervisor_exit_wait;
        if (how == stop_kind::kill || !m_supervisor->wait_until(deadline)) m_supervisor->kill_and_reap();
    }
    m_supervisor.reset();
    m_started_before += m_started_now;
    m_started_now = 0;
}

child_result sandbox_supervisor::run(const std::string& request)
{
    start_now();
    if (!send_framed(m_socket, child_result::kind::ok, request.data(), request.size())) {
        // NOTE: a supervisor that went away between requests (killed from
        // outside): a new one gets the request.
        stop(stop_kind::kill);
        start_now();
        if (!send_framed(m_socket, child_result::kind::ok, request.data(), request.size())) {
            stop(stop_kind::kill);
            return sandbox_failure("could not be run: its supervisor process could not be sent the request");
        }
    }
    return answer();
}

child_result sandbox_supervisor::answer()
{
    const double answer_seconds = 2.0 * m_limits.timeout_seconds + supervisor_margin_seconds;
    const auto deadline = sandbox_clock::now()
                          + std::chrono::duration_cast<sandbox_clock::duration>(
                              std::chrono::duration<double>(answer_seconds));
    const auto lost = [&](read_end end) {
        stop(stop_kind::kill);
        return sandbox_failure(end == read_end::timed_out
                                   ? fmt::format("could not be run: its supervisor process did not answer within {} s",
                                                 answer_seconds)
                                   : std::string("could not be run: its supervisor process ended before answering"));
    };
    std::string data(reply_header_bytes, '\0');
    if (const auto end = read_exactly(m_socket, data.data(), data.size(), deadline); end != read_end::complete)
        return lost(end);
    std::uint64_t length = 0;
    std::memcpy(&length, data.data() + 1, sizeof length);
    // NOTE: the worker refused a longer result; its own failure messages are short.
    if (length > m_limits.max_result_bytes + std::size_t{4096}) {
        stop(stop_kind::kill);
        return sandbox_failure(fmt::format("could not be run: its supervisor process sent an answer of {} bytes", length));
    }
    data.resize(reply_header_bytes + static_cast<std::size_t>(length) + count_bytes);
    if (const auto end = read_exactly(m_socket, data.data() + reply_header_bytes, data.size() - reply_header_bytes,
                                      deadline);
        end != read_end::complete)
        return lost(end);
    std::uint64_t started = 0;
    std::memcpy(&started, data.data() + data.size() - count_bytes, count_bytes);
    m_started_now = static_cast<std::size_t>(started);
    data.resize(data.size() - count_bytes);
    return decode_reply(data);
}

} // namespace ocpaudit::detail
