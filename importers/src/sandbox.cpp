#include "sandbox.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>
#include <optional>
#include <system_error>
#include <thread>

namespace ocpaudit::detail {

namespace {

using clock = std::chrono::steady_clock;

// Wire format, child to parent: one byte child_result::kind, the payload
// length as a native std::uint64_t, then the payload. Parent and child are the
// same binary, so native byte order is safe.
constexpr std::size_t header_bytes = 1 + sizeof(std::uint64_t);

constexpr int exit_sent = 0;
constexpr int exit_send_failed = 3;

// NOTE: the soft CPU limit sits one second above the wall-clock timeout so
// that a busy loop is normally stopped by the timeout (with the clearer
// message); the hard limit one second later kills a child that ignores SIGXCPU.
constexpr rlim_t cpu_margin_seconds = 1;

// NOTE: how long the parent sleeps between polls of a child that has closed
// its pipe but not yet exited; it exits right after closing, so this is short.
constexpr auto reap_poll_interval = std::chrono::milliseconds(1);

class unique_fd {
public:
    explicit unique_fd(int fd = -1) : m_fd(fd) {}
    unique_fd(const unique_fd&) = delete;
    unique_fd& operator=(const unique_fd&) = delete;
    ~unique_fd() { reset(); }
    [[nodiscard]] int get() const { return m_fd; }
    void reset()
    {
        if (m_fd >= 0) ::close(m_fd);
        m_fd = -1;
    }

private:
    int m_fd;
};

/// Kills and reaps the child on every path out of the parent, exceptions included.
class child_process {
public:
    explicit child_process(pid_t pid) : m_pid(pid) {}
    child_process(const child_process&) = delete;
    child_process& operator=(const child_process&) = delete;
    ~child_process()
    {
        if (!m_reaped) kill_and_reap();
    }

    int kill_and_reap()
    {
        ::kill(m_pid, SIGKILL);
        int status = 0;
        while (::waitpid(m_pid, &status, 0) < 0 && errno == EINTR) {}
        m_reaped = true;
        return status;
    }

    /// @return the wait status, or std::nullopt when the child still runs at @p deadline.
    std::optional<int> wait_until(clock::time_point deadline)
    {
        for (;;) {
            int status = 0;
            const pid_t r = ::waitpid(m_pid, &status, WNOHANG);
            if (r == m_pid) {
                m_reaped = true;
                return status;
            }
            if (r < 0 && errno != EINTR) {
                m_reaped = true; // NOTE: ECHILD: nothing left to reap.
                return std::nullopt;
            }
            if (clock::now() >= deadline) return std::nullopt;
            std::this_thread::sleep_for(reap_poll_interval);
        }
    }

private:
    pid_t m_pid;
    bool m_reaped = false;
};

bool write_all(int fd, const void* data, std::size_t size)
{
    const auto* bytes = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd, bytes, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        bytes += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

bool send(int fd, child_result::kind status, const char* data, std::size_t size)
{
    std::array<char, header_bytes> header{};
    header[0] = static_cast<char>(status);
    const std::uint64_t length = size;
    std::memcpy(header.data() + 1, &length, sizeof length);
    return write_all(fd, header.data(), header.size()) && write_all(fd, data, size);
}

void set_limit(int resource, rlim_t soft, rlim_t hard)
{
    const rlimit limit{soft, hard};
    if (::setrlimit(resource, &limit) != 0)
        throw std::system_error(errno, std::generic_category(), "setrlimit");
}

void restore_default_signals()
{
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGXCPU, SIGXFSZ, SIGPIPE})
        ::sigaction(sig, &dfl, nullptr);
}

[[noreturn]] void run_child(int fd, const std::function<std::string()>& work, const sandbox_limits& limits)
{
    // NOTE: only the reply pipe and stderr stay useful; the child must never
    // write to the parent's stdout (a report may be going there).
    const int null_fd = ::open("/dev/null", O_WRONLY);
    if (null_fd >= 0) {
        ::dup2(null_fd, STDOUT_FILENO);
        ::close(null_fd);
    }
    // NOTE: a batch forks readers from several threads at once, so this child
    // may hold the write end of another reader's pipe (O_CLOEXEC closes it only
    // at exec); holding it would keep that reader's parent from seeing its end
    // until this child exits, so a hanging file could time out a good one.
    // Every descriptor but stdio and the reply pipe is closed.
    if (fd > STDERR_FILENO + 1) ::close_range(STDERR_FILENO + 1, static_cast<unsigned>(fd - 1), 0);
    ::close_range(static_cast<unsigned>(fd + 1), ~0U, 0);
    // NOTE: made before the work runs, so that reporting an exhausted memory
    // limit needs no allocation.
    const std::string out_of_memory =
        fmt::format("ran out of memory (limit {} MiB)", limits.memory_bytes >> 20);
    bool sent = false;
    try {
        restore_default_signals();
        const auto cpu = static_cast<rlim_t>(std::ceil(limits.timeout_seconds)) + cpu_margin_seconds;
        set_limit(RLIMIT_CPU, cpu, cpu + cpu_margin_seconds);
        set_limit(RLIMIT_CORE, 0, 0);
        set_limit(RLIMIT_FSIZE, 0, 0);
        set_limit(RLIMIT_AS, limits.memory_bytes, limits.memory_bytes);
        const std::string payload = work();
        sent = send(fd, child_result::kind::ok, payload.data(), payload.size());
    } catch (const input_error& e) {
        sent = send(fd, child_result::kind::input_error, e.what(), std::strlen(e.what()));
    } catch (const std::bad_alloc&) {
        sent = send(fd, child_result::kind::failure, out_of_memory.data(), out_of_memory.size());
    } catch (const std::exception& e) {
        sent = send(fd, child_result::kind::failure, e.what(), std::strlen(e.what()));
    } catch (...) {
        static constexpr char text[] = "failed with an unknown exception";
        sent = send(fd, child_result::kind::failure, text, sizeof text - 1);
    }
    ::_exit(sent ? exit_sent : exit_send_failed);
}

std::string describe_signal(int sig)
{
    const char* abbrev = ::sigabbrev_np(sig);
    const std::string name = abbrev != nullptr ? fmt::format("SIG{}", abbrev) : "unknown signal";
    if (sig == SIGXCPU) return fmt::format("exceeded its CPU time limit: signal {} ({})", sig, name);
    return fmt::format("crashed: signal {} ({})", sig, name);
}

child_result failure(std::string text)
{
    return {child_result::kind::failure, std::move(text)};
}

child_result decode(const std::string& data)
{
    if (data.size() < header_bytes)
        return failure(fmt::format("sent a truncated result ({} of {} header bytes)", data.size(), header_bytes));
    const auto status = static_cast<child_result::kind>(static_cast<unsigned char>(data[0]));
    if (status != child_result::kind::ok && status != child_result::kind::input_error &&
        status != child_result::kind::failure)
        return failure(fmt::format("sent a result of unknown kind {}", static_cast<int>(data[0])));
    std::uint64_t length = 0;
    std::memcpy(&length, data.data() + 1, sizeof length);
    const std::size_t received = data.size() - header_bytes;
    if (length != received)
        return failure(fmt::format("sent a truncated result ({} of {} declared bytes)", received, length));
    return {status, data.substr(header_bytes)};
}

int poll_timeout_ms(clock::duration remaining)
{
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(remaining).count();
    return static_cast<int>(std::clamp<long long>(ms, 1, 60'000));
}

} // namespace

child_result run_sandboxed(const std::function<std::string()>& work, const sandbox_limits& limits)
{
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "pipe2");
    unique_fd read_end(fds[0]);
    unique_fd write_end(fds[1]);

    const pid_t pid = ::fork();
    if (pid < 0) throw std::system_error(errno, std::generic_category(), "fork");
    if (pid == 0) {
        read_end.reset();
        run_child(write_end.get(), work, limits);
    }
    write_end.reset();
    child_process child(pid);

    const auto timeout = std::chrono::duration_cast<clock::duration>(
        std::chrono::duration<double>(limits.timeout_seconds));
    const auto deadline = clock::now() + timeout;
    const auto timed_out = [&] { return failure(fmt::format("did not finish within {:g} s", limits.timeout_seconds)); };

    std::string data;
    std::array<char, 1 << 16> buffer{};
    for (;;) {
        const auto remaining = deadline - clock::now();
        if (remaining <= clock::duration::zero()) {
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
        if (data.size() + static_cast<std::size_t>(n) > header_bytes + limits.max_result_bytes) {
            child.kill_and_reap();
            return failure(fmt::format("sent a result larger than the limit of {} bytes", limits.max_result_bytes));
        }
        data.append(buffer.data(), static_cast<std::size_t>(n));
    }

    const auto status = child.wait_until(deadline);
    if (!status) {
        child.kill_and_reap();
        return timed_out();
    }
    if (WIFSIGNALED(*status)) return failure(describe_signal(WTERMSIG(*status)));
    if (WIFEXITED(*status) && WEXITSTATUS(*status) != exit_sent)
        return failure(fmt::format("exited with status {} without a complete result", WEXITSTATUS(*status)));
    return decode(data);
}

} // namespace ocpaudit::detail
