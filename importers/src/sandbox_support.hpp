#pragma once
/// @file
/// What the two sandboxes (run_sandboxed: one child per piece of work;
/// sandbox_worker: one child kept for many) share: the reply wire format, the
/// child's set-up, owning wrappers of a descriptor and of a child process, and
/// the names of the ways a child ends. Internal to ocpaudit_importers.

#include "sandbox.hpp"

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

namespace ocpaudit::detail {

using sandbox_clock = std::chrono::steady_clock;

// Wire format of a reply, child to parent: one byte child_result::kind, the
// payload length as a native std::uint64_t, then the payload. Parent and child
// are the same binary, so native byte order is safe. A request of the worker
// (parent to child) is framed the same way, its kind byte always ok.
constexpr std::size_t reply_header_bytes = 1 + sizeof(std::uint64_t);

constexpr int exit_sent = 0;
constexpr int exit_send_failed = 3;

class unique_fd {
public:
    explicit unique_fd(int fd = -1) : m_fd(fd) {}
    unique_fd(const unique_fd&) = delete;
    unique_fd& operator=(const unique_fd&) = delete;
    ~unique_fd() { reset(); }
    [[nodiscard]] int get() const { return m_fd; }
    void reset();
    /// Gives up ownership: the caller closes the descriptor.
    [[nodiscard]] int release()
    {
        const int fd = m_fd;
        m_fd = -1;
        return fd;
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
    ~child_process();

    int kill_and_reap();
    /// @return the wait status, or std::nullopt when the child still runs at @p deadline.
    std::optional<int> wait_until(sandbox_clock::time_point deadline);
    [[nodiscard]] pid_t pid() const { return m_pid; }

private:
    pid_t m_pid;
    bool m_reaped = false;
};

enum class read_end { complete, closed, timed_out };
/// Reads exactly @p size bytes of @p fd into @p data, through EINTR, unless the
/// peer closes first or @p deadline passes (none: blocks until then).
/// @throws std::system_error on a poll or read error other than a reset.
read_end read_exactly(int fd, char* data, std::size_t size,
                      std::optional<sandbox_clock::time_point> deadline = std::nullopt);
/// How a blocking read of one framed request ended.
enum class request_end {
    complete,
    closed_between, ///< the peer closed before a header: its normal end
    closed_within   ///< the peer closed inside a frame
};
/// Reads one framed request (framed as a reply, kind byte ok) into @p request.
request_end read_request(int fd, std::string& request);

/// Every byte of @p data to @p fd, through EINTR; false on any other error.
/// A socket is written with MSG_NOSIGNAL, so a peer that is gone is an error,
/// not a SIGPIPE.
bool write_all(int fd, const void* data, std::size_t size);
/// One framed message: header, then @p size bytes of @p data, then @p suffix
/// (a trailer the receiver reads after the frame), in one gathered write, as
/// write_all writes: the receiver wakes once for the whole message.
bool send_framed(int fd, child_result::kind status, const char* data, std::size_t size,
                 std::span<const char> suffix = {});

/// Closes every descriptor of this process but stdio and @p keep_fd.
void close_all_descriptors_but(int keep_fd);

/// In a freshly forked child of @p parent: killed when its parent ends
/// (PR_SET_PDEATHSIG; at once if it already has), stdout to /dev/null (a
/// report may be going to the parent's), every descriptor but stdio and
/// @p keep_fd closed, default signal dispositions, and RLIMIT_CORE =
/// RLIMIT_FSIZE = 0, RLIMIT_AS = memory_bytes above the child's address space
/// at this call.
/// RLIMIT_CPU is the caller's: one piece of work or one request at a time.
/// @throws std::system_error when a limit cannot be set.
void prepare_child(pid_t parent, int keep_fd, const sandbox_limits& limits);
enum class cpu_hard_limit {
    /// One margin above the soft limit: kills a child that ignores SIGXCPU.
    /// Once set it cannot be raised again by an unprivileged process, so it
    /// suits a child that does one piece of work.
    one_margin_above,
    /// The hard limit in force: a kept child, whose soft limit moves with each
    /// request (the parent's wall-clock timeout is the backstop).
    unchanged
};
/// Sets the soft RLIMIT_CPU @p seconds of CPU (and a margin) above what this
/// process has used so far, never above the hard limit, so that each piece of
/// work gets the same budget.
void limit_cpu_from_now(double seconds, cpu_hard_limit hard);

/// The bytes sent right after a reply of a kind, in the same write (a kept
/// child's trailer); the span must outlive the call.
using reply_suffix = std::span<const char> (*)(child_result::kind);
/// Runs @p work, maps its result or exception to a reply and sends it on @p fd,
/// followed by @p suffix of the reply's kind when given.
/// @p out_of_memory is made before the work runs, so that reporting an
/// exhausted memory limit needs no allocation.
/// @return the kind sent, or std::nullopt when the reply could not be written.
std::optional<child_result::kind> reply_with(int fd, const std::function<std::string()>& work,
                                             const std::string& out_of_memory, reply_suffix suffix = nullptr);
std::string out_of_memory_message(const sandbox_limits& limits);

/// "crashed: signal 11 (SIGSEGV)", "exceeded its CPU time limit: ...".
std::string describe_signal(int sig);
child_result sandbox_failure(std::string text);
/// How a child that did not send a complete reply ended, from its wait status.
child_result describe_end(int wait_status);
/// A complete framed reply (header and payload) back into a child_result; a
/// truncated or unknown one is a failure saying so.
child_result decode_reply(const std::string& data);
int poll_timeout_ms(sandbox_clock::duration remaining);
std::string timed_out_message(double timeout_seconds);

} // namespace ocpaudit::detail
