#include "sandbox.hpp"

#include "sandbox_support.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <string>
#include <system_error>

namespace ocpaudit::detail {

namespace {

[[noreturn]] void run_child(pid_t parent, int fd, const std::function<std::string()>& work, const sandbox_limits& limits)
{
    const std::string out_of_memory = out_of_memory_message(limits);
    std::optional<child_result::kind> sent;
    try {
        prepare_child(parent, fd, limits);
        limit_cpu_from_now(limits.timeout_seconds, cpu_hard_limit::one_margin_above);
        sent = reply_with(fd, work, out_of_memory);
    } catch (const std::exception& e) {
        // NOTE: the set-up itself failed (a limit could not be set).
        sent = send_framed(fd, child_result::kind::failure, e.what(), std::char_traits<char>::length(e.what()))
                   ? std::optional(child_result::kind::failure)
                   : std::nullopt;
    }
    ::_exit(sent ? exit_sent : exit_send_failed);
}

} // namespace

child_result run_sandboxed(const std::function<std::string()>& work, const sandbox_limits& limits)
{
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "pipe2");
    unique_fd read_end(fds[0]);
    unique_fd write_end(fds[1]);

    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::system_error(errno, std::generic_category(), "fork");
    if (pid == 0) {
        read_end.reset();
        run_child(parent, write_end.get(), work, limits);
    }
    write_end.reset();
    child_process child(pid);

    const auto timeout = std::chrono::duration_cast<sandbox_clock::duration>(
        std::chrono::duration<double>(limits.timeout_seconds));
    const auto deadline = sandbox_clock::now() + timeout;
    const auto timed_out = [&] { return sandbox_failure(timed_out_message(limits.timeout_seconds)); };

    std::string data;
    std::array<char, 1 << 16> buffer; // NOTE: not zero-filled: only what read() wrote is used
    for (;;) {
        const auto remaining = deadline - sandbox_clock::now();
        if (remaining <= sandbox_clock::duration::zero()) {
            child.kill_and_reap();
            return timed_out();
        }
        pollfd p{read_end.get(), POLLIN, 0};
        const int ready = ::poll(&p, 1, poll_timeout_ms(remaining));
        if (ready < 0) {
            if (errno == EINTR) continue;
            throw std::system_error(errno, std::generic_category(), "poll");
        }
        if (ready == 0) continue;
        const ssize_t n = ::read(read_end.get(), buffer.data(), buffer.size());
        if (n < 0) {
            if (errno == EINTR || errno == EAGAIN) continue;
            throw std::system_error(errno, std::generic_category(), "read");
        }
        if (n == 0) break;
        if (data.size() + static_cast<std::size_t>(n) > reply_header_bytes + limits.max_result_bytes) {
            child.kill_and_reap();
            return sandbox_failure(fmt::format("sent a result larger than the limit of {} bytes", limits.max_result_bytes));
        }
        data.append(buffer.data(), static_cast<std::size_t>(n));
    }

    const auto status = child.wait_until(deadline);
    if (!status) {
        child.kill_and_reap();
        return timed_out();
    }
    if (WIFSIGNALED(*status) || (WIFEXITED(*status) && WEXITSTATUS(*status) != exit_sent)) return describe_end(*status);
    return decode_reply(data);
}

} // namespace ocpaudit::detail
