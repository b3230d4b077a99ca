#pragma once
// Runs a program without a shell and waits for it.

#include <string>
#include <vector>

namespace ocpaudit::runner {

struct process_outcome {
    bool started = false;   ///< false: posix_spawn failed (message says why)
    bool exited = false;    ///< false: killed by a signal
    int exit_code = -1;
    int signal = 0;
    std::string message;
};

/// posix_spawn(argv[0], argv) with the caller's environment, stdout and stderr; waits.
[[nodiscard]] process_outcome run_process(const std::vector<std::string>& argv);

/// The argv as a copy-pasteable line (arguments quoted when needed).
[[nodiscard]] std::string command_line(const std::vector<std::string>& argv);

} // namespace ocpaudit::runner
