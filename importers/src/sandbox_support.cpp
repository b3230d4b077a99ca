#include "sandbox_support.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <new>
#include <system_error>
#include <thread>

namespace ocpaudit::detail {

namespace {

// NOTE: the soft CPU limit sits one second above the wall-clock timeout so
// that a busy loop is normally stopped by the timeout (with the clearer
// message); the hard limit one second later kills a child that ignores SIGXCPU.
constexpr double cpu_margin_seconds = 1.0;

// NOTE: how long the parent sleeps between polls of a child that has closed
// its pipe but not yet exited; it exits right after closing, so this is short.
constexpr auto reap_poll_interval = std::chrono::milliseconds(1);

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

/// This process's address space in bytes (/proc/self/statm, its first field in
/// pages), read without allocating: it runs in a freshly forked child. 0 when
/// it cannot be read.
rlim_t address_space_bytes()
{
    const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
    if (fd < 0) return 0;
    std::array<char, 64> text{};
    const ssize_t n = ::read(fd, text.data(), text.size() - 1);
    ::close(fd);
    rlim_t pages = 0;
    for (ssize_t i = 0; i < n && text[static_cast<std::size_t>(i)] >= '0' && text[static_cast<std::size_t>(i)] <= '9'; ++i)
        pages = 10 * pages + static_cast<rlim_t>(text[static_cast<std::size_t>(i)] - '0');
    return pages * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
}

} // namespace

void unique_fd::reset()
{
    if (m_fd >= 0) ::close(m_fd);
    m_fd = -1;
}

child_process::~child_process()
{
    if (!m_reaped) kill_and_reap();
}

int child_process::kill_and_reap()
{
    ::kill(m_pid, SIGKILL);
    int status = 0;
    while (::waitpid(m_pid, &status, 0) < 0 && errno == EINTR) {}
    m_reaped = true;
    return status;
}

std::optional<int> child_process::wait_until(sandbox_clock::time_point deadline)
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
        if (sandbox_clock::now() >= deadline) return std::nullopt;
        std::this_thread::sleep_for(reap_poll_interval);
    }
}

read_end read_exactly(int fd, char* data, std::size_t size, std::optional<sandbox_clock::time_point> deadline)
{
    while (size > 0) {
        if (deadline) {
            const auto remaining = *deadline - sandbox_clock::now();
            if (remaining <= sandbox_clock::duration::zero()) return read_end::timed_out;
            pollfd p{fd, POLLIN, 0};
            const int ready = ::poll(&p, 1, poll_timeout_ms(remaining));
            if (ready < 0 && errno != EINTR) throw std::system_error(errno, std::generic_category(), "poll");
            if (ready <= 0) continue;
        }
        const ssize_t n = ::read(fd, data, size);
        if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
        if (n < 0 && errno != ECONNRESET) throw std::system_error(errno, std::generic_category(), "read");
        if (n <= 0) return read_end::closed;
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return read_end::complete;
}

request_end read_request(int fd, std::string& request)
{
    std::array<char, reply_header_bytes> header{};
    if (read_exactly(fd, header.data(), header.size()) != read_end::complete) return request_end::closed_between;
    std::uint64_t length = 0;
    std::memcpy(&length, header.data() + 1, sizeof length);
    request.resize(length);
    return read_exactly(fd, request.data(), request.size()) == read_end::complete ? request_end::complete
                                                                                   : request_end::closed_within;
}

namespace {

/// Every byte of the @p count parts in order, in as few writes as the kernel
/// takes (one, for these sizes), through EINTR; false on any other error.
bool write_parts(int fd, iovec* parts, int count)
{
    bool socket = true; // NOTE: until the kernel says otherwise (ENOTSOCK): no fstat per message
    while (count > 0) {
        ssize_t n = -1;
        if (socket) {
            msghdr message{};
            message.msg_iov = parts;
            message.msg_iovlen = static_cast<std::size_t>(count);
            n = ::sendmsg(fd, &message, MSG_NOSIGNAL);
            if (n < 0 && errno == ENOTSOCK) {
                socket = false;
                continue;
            }
        } else {
            n = ::writev(fd, parts, count);
        }
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        auto left = static_cast<std::size_t>(n);
        while (count > 0 && left >= parts->iov_len) {
            left -= parts->iov_len;
            ++parts;
            --count;
        }
        if (count > 0) {
            parts->iov_base = static_cast<char*>(parts->iov_base) + left;
            parts->iov_len -= left;
        }
    }
    return true;
}

} // namespace

bool write_all(int fd, const void* data, std::size_t size)
{
    iovec part{const_cast<void*>(data), size};
    return write_parts(fd, &part, 1);
}

bool send_framed(int fd, child_result::kind status, const char* data, std::size_t size, std::span<const char> suffix)
{
    std::array<char, reply_header_bytes> header{};
    header[0] = static_cast<char>(status);
    const std::uint64_t length = size;
    std::memcpy(header.data() + 1, &length, sizeof length);
    std::array<iovec, 3> parts{iovec{header.data(), header.size()}, iovec{const_cast<char*>(data), size},
                               iovec{const_cast<char*>(suffix.data()), suffix.size()}};
    return write_parts(fd, parts.data(), static_cast<int>(parts.size()));
}

void close_all_descriptors_but(int keep_fd)
{
    if (keep_fd > STDERR_FILENO + 1) ::close_range(STDERR_FILENO + 1, static_cast<unsigned>(keep_fd - 1), 0);
    ::close_range(static_cast<unsigned>(keep_fd + 1), ~0U, 0);
}

void prepare_child(pid_t parent, int keep_fd, const sandbox_limits& limits)
{
    // NOTE: a child whose parent is gone has no one to answer, and one asleep
    // in the work (a hang that uses no CPU) would outlive it for ever.
    if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0)
        throw std::system_error(errno, std::generic_category(), "prctl(PR_SET_PDEATHSIG)");
    if (::getppid() != parent) ::_exit(exit_send_failed);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    if (null_fd >= 0) {
        ::dup2(null_fd, STDOUT_FILENO);
        ::close(null_fd);
    }
    // NOTE: a batch forks readers from several threads at once, so this child
    // may hold the write end of another reader's pipe (O_CLOEXEC closes it only
    // at exec); holding it would keep that reader's parent from seeing its end
    // until this child exits, so a hanging file could time out a good one.
    // Every descriptor but stdio and @p keep_fd is closed.
    close_all_descriptors_but(keep_fd);
    restore_default_signals();
    set_limit(RLIMIT_CORE, 0, 0);
    set_limit(RLIMIT_FSIZE, 0, 0);
    // NOTE: RLIMIT_AS is memory_bytes above the address space the child has at
    // fork, not memory_bytes in all. An absolute limit measured the parent too:
    // its mappings (a batch's worker threads' stacks, its audits' heaps) are the
    // child's, so the child's own budget shrank as the parent grew; and under
    // AddressSanitizer, which reserves terabytes of shadow memory at start-up,
    // no absolute limit of a few GiB leaves the child room to run at all. What
    // the child maps beyond the fork is what the limit bounds, as before. (Under
    // ASan only its large allocations are new mappings; its small ones come from
    // a region reserved at start-up, which no RLIMIT_AS sees. And a refused
    // operator new ends the child with ASan's report, not std::bad_alloc: it is
    // stopped all the same, as "exited with status 1 without a complete result".)
    const rlim_t at_fork = address_space_bytes();
    const rlim_t budget = static_cast<rlim_t>(limits.memory_bytes);
    const rlim_t limit = at_fork > RLIM_INFINITY - 1 - budget ? RLIM_INFINITY - 1 : at_fork + budget;
    set_limit(RLIMIT_AS, limit, limit);
}

void limit_cpu_from_now(double seconds, cpu_hard_limit hard_limit)
{
    rusage used{};
    ::getrusage(RUSAGE_SELF, &used);
    const double spent = static_cast<double>(used.ru_utime.tv_sec + used.ru_stime.tv_sec)
                         + 1e-6 * static_cast<double>(used.ru_utime.tv_usec + used.ru_stime.tv_usec);
    rlimit current{};
    ::getrlimit(RLIMIT_CPU, &current);
    // NOTE: floor(spent) + ceil(seconds) + margin: a fresh child (spent < 1 s)
    // gets exactly ceil(seconds) + margin, and a worker at least seconds more.
    auto soft = static_cast<rlim_t>(std::floor(spent) + std::ceil(seconds) + cpu_margin_seconds);
    rlim_t hard = current.rlim_max;
    if (hard_limit == cpu_hard_limit::one_margin_above) hard = std::min(hard, soft + static_cast<rlim_t>(cpu_margin_seconds));
    if (hard != RLIM_INFINITY) soft = std::min(soft, hard);
    set_limit(RLIMIT_CPU, soft, hard);
}

std::string out_of_memory_message(const sandbox_limits& limits)
{
    return fmt::format("ran out of memory (limit {} MiB)", limits.memory_bytes >> 20);
}

std::optional<child_result::kind> reply_with(int fd, const std::function<std::string()>& work,
                                             const std::string& out_of_memory, reply_suffix suffix)
{
    const auto suffix_of = [suffix](child_result::kind kind) {
        return suffix != nullptr ? suffix(kind) : std::span<const char>();
    };
    child_result::kind sent_kind = child_result::kind::failure;
    bool sent = false;
    try {
        const std::string payload = work();
        sent_kind = child_result::kind::ok;
        sent = send_framed(fd, sent_kind, payload.data(), payload.size(), suffix_of(sent_kind));
    } catch (const input_error& e) {
        sent_kind = child_result::kind::input_error;
        sent = send_framed(fd, sent_kind, e.what(), std::strlen(e.what()), suffix_of(sent_kind));
    } catch (const std::bad_alloc&) {
        sent = send_framed(fd, sent_kind, out_of_memory.data(), out_of_memory.size(), suffix_of(sent_kind));
    } catch (const std::exception& e) {
        sent = send_framed(fd, sent_kind, e.what(), std::strlen(e.what()), suffix_of(sent_kind));
    } catch (...) {
        static constexpr char text[] = "failed with an unknown exception";
        sent = send_framed(fd, sent_kind, text, sizeof text - 1, suffix_of(sent_kind));
    }
    if (!sent) return std::nullopt;
    return sent_kind;
}

std::string describe_signal(int sig)
{
    const char* abbrev = ::sigabbrev_np(sig);
    const std::string name = abbrev != nullptr ? fmt::format("SIG{}", abbrev) : "unknown signal";
    if (sig == SIGXCPU) return fmt::format("exceeded its CPU time limit: signal {} ({})", sig, name);
    return fmt::format("crashed: signal {} ({})", sig, name);
}

child_result sandbox_failure(std::string text)
{
    return {child_result::kind::failure, std::move(text)};
}

child_result describe_end(int wait_status)
{
    if (WIFSIGNALED(wait_status)) return sandbox_failure(describe_signal(WTERMSIG(wait_status)));
    return sandbox_failure(
        fmt::format("exited with status {} without a complete result", WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1));
}

child_result decode_reply(const std::string& data)
{
    if (data.size() < reply_header_bytes)
        return sandbox_failure(
            fmt::format("sent a truncated result ({} of {} header bytes)", data.size(), reply_header_bytes));
    const auto status = static_cast<child_result::kind>(static_cast<unsigned char>(data[0]));
    if (status != child_result::kind::ok && status != child_result::kind::input_error &&
        status != child_result::kind::failure)
        return sandbox_failure(fmt::format("sent a result of unknown kind {}", static_cast<int>(data[0])));
    std::uint64_t length = 0;
    std::memcpy(&length, data.data() + 1, sizeof length);
    const std::size_t received = data.size() - reply_header_bytes;
    if (length != received)
        return sandbox_failure(fmt::format("sent a truncated result ({} of {} declared bytes)", received, length));
    return {status, data.substr(reply_header_bytes)};
}

int poll_timeout_ms(sandbox_clock::duration remaining)
{
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(remaining).count();
    return static_cast<int>(std::clamp<long long>(ms, 1, 60'000));
}

std::string timed_out_message(double timeout_seconds)
{
    return fmt::format("did not finish within {:g} s", timeout_seconds);
}

} // namespace ocpaudit::detail
