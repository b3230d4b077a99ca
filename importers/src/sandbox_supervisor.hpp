#pragma once
/// @file
/// A sandbox_worker kept in a supervisor process of its own, so that every
/// sandboxed child is forked by a process that runs one thread, whatever the
/// caller runs. Internal to ocpaudit_importers.
///
/// Why: a child forked while other threads run inherits every lock one of them
/// held at that instant (POSIX allows such a child only async-signal-safe
/// calls). glibc's malloc guards its own locks across fork; GCC 12's
/// AddressSanitizer allocator does not (LLVM added its fork handler in 18), and
/// no library's own locks are. A batch's workers are threads, and a reader
/// replaced after a bad file used to be forked by its worker's thread.
///
/// The supervisor is forked once, by start_now() while the caller has one
/// thread. It runs only this library's code, never the work: it forks, limits,
/// times out, kills and reaps the children as sandbox_worker does, and relays
/// each result over a socket. So a result is exactly sandbox_worker::run's.

#include "sandbox_worker.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

namespace ocpaudit::detail {

class sandbox_supervisor {
public:
    sandbox_supervisor(sandbox_worker::work_function work, sandbox_limits limits,
                       child_reuse reuse = child_reuse::kept);
    sandbox_supervisor(const sandbox_supervisor&) = delete;
    sandbox_supervisor& operator=(const sandbox_supervisor&) = delete;
    /// Closes the socket: the supervisor discards its child and exits, and is reaped.
    ~sandbox_supervisor();

    /// Forks the supervisor now if there is none.
    /// @pre this process runs one thread (otherwise the supervisor, and so
    ///      every child, would start from a fork of a threaded process).
    /// @throws std::system_error when no socket or process can be made.
    void start_now();
    /// sandbox_worker::run's result for @p request, computed in the supervisor
    /// (started now if start_now was not called). A supervisor that ends or does
    /// not answer within twice the timeout and a margin (only a kill from
    /// outside or a defect of ours can do that: it runs no work) makes this
    /// request's result a failure saying so; the next request starts a new one,
    /// from the calling thread.
    /// @throws std::system_error as start_now.
    [[nodiscard]] child_result run(const std::string& request);
    /// Children the supervisors forked so far, as of their last answer.
    [[nodiscard]] std::size_t children_started() const { return m_started_before + m_started_now; }
    /// The supervisor's process id, 0 when there is none (a test's window).
    [[nodiscard]] int supervisor_pid() const;

private:
    enum class stop_kind { wait, kill };
    void stop(stop_kind how);
    child_result answer();

    std::optional<sandbox_worker> m_worker; ///< used in the supervisor only
    sandbox_limits m_limits;
    int m_socket = -1;
    std::unique_ptr<child_process> m_supervisor;
    std::size_t m_started_before = 0; ///< by supervisors stopped since
    std::size_t m_started_now = 0;    ///< by the current one
};

} // namespace ocpaudit::detail
