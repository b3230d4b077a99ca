#pragma once
/// @file
/// Runs a piece of work in a forked child process under resource limits and a
/// wall-clock timeout, and brings its result back through a pipe. Whatever the
/// child does (crash, hang, exhaust memory, write garbage) the parent gets a
/// child_result, never a crash. Internal to ocpaudit_importers.

#include <cstddef>
#include <functional>
#include <string>

namespace ocpaudit::detail {

struct sandbox_limits {
    double timeout_seconds = 20.0;                    ///< wall clock, then SIGKILL
    std::size_t memory_bytes = std::size_t{2} << 30;  ///< RLIMIT_AS of the child, above its address space at fork
    std::size_t max_result_bytes = std::size_t{2} << 30; ///< a longer result is refused
};

struct child_result {
    enum class kind {
        ok,          ///< payload is what the work returned
        input_error, ///< payload is the what() of the input_error the work threw
        failure      ///< payload says what went wrong, e.g. "crashed: signal 11 (SIGSEGV)"
    };
    kind status = kind::failure;
    std::string payload;
};

/// Forks; the child sets RLIMIT_AS, RLIMIT_CPU, RLIMIT_CORE = 0 and
/// RLIMIT_FSIZE = 0, runs @p work, sends its return value (or the message of an
/// exception) and _exit()s. The parent waits at most limits.timeout_seconds.
/// @throws std::system_error when the pipe or the fork cannot be made.
[[nodiscard]] child_result run_sandboxed(const std::function<std::string()>& work,
                                         const sandbox_limits& limits);

} // namespace ocpaudit::detail
