#pragma once
/// @file
/// A sandboxed child process kept for many requests of one kind of work, so
/// that a batch pays for a fork once per worker instead of once per file (a
/// fork and exit cost ~2.5 ms of CPU on this machine class; bench/batch).
/// Internal to ocpaudit_importers.

#include "sandbox.hpp"

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

namespace ocpaudit::detail {

class child_process;

/// Whether a child that answered cleanly serves the next request too.
enum class child_reuse {
    kept,             ///< until an answer that is not ok (the batch reader)
    fresh_per_request ///< never: each request has a child of its own, as run_sandboxed's
};

/// Each run() sends one request to the child, which answers with @p work's
/// result under the same limits and with the same results as run_sandboxed
/// (per request: the wall-clock timeout, the CPU limit counted from the
/// request's start, RLIMIT_AS, RLIMIT_CORE = RLIMIT_FSIZE = 0).
///
/// Isolation: a child is kept only after a request it answered with kind ok;
/// after any other answer, crash, hang or exhausted limit it is discarded and
/// the next request gets a fresh one. A request whose answer is not ok from a
/// child that had already answered others is run again in a fresh child, and
/// that answer is the result: so no request's result depends on what the
/// child did before (it is what run_sandboxed would have returned), even when a
/// file read cleanly left the library's state damaged.
///
/// With child_reuse::fresh_per_request every child is discarded after its
/// answer, so each request gets a fresh one.
///
/// Not thread-safe: one worker per thread. The child is forked from the calling
/// thread, as run_sandboxed's is (sandbox_supervisor forks it from a process of
/// one thread instead).
class sandbox_worker {
public:
    using work_function = std::function<std::string(const std::string& request)>;
    sandbox_worker(work_function work, sandbox_limits limits, child_reuse reuse = child_reuse::kept);
    sandbox_worker(const sandbox_worker&) = delete;
    sandbox_worker& operator=(const sandbox_worker&) = delete;
    ~sandbox_worker();

    /// @throws std::system_error when no socket or child process can be made.
    [[nodiscard]] child_result run(const std::string& request);
    /// Children forked so far (a test's window on the reuse).
    [[nodiscard]] std::size_t children_started() const { return m_started; }
    /// Forks the child now if there is none, instead of at the first request.
    /// (A child forked while other threads run inherits their locks:
    /// sandbox_supervisor.hpp, which runs a worker where there is one thread.)
    /// @throws std::system_error as run.
    void start_now();

private:
    child_result run_once(const std::string& request);
    void start();
    void discard();

    work_function m_work;
    sandbox_limits m_limits;
    child_reuse m_reuse;
    int m_socket = -1;
    std::unique_ptr<child_process> m_child;
    std::size_t m_answered = 0; ///< requests the current child answered
    std::size_t m_started = 0;
};

} // namespace ocpaudit::detail
