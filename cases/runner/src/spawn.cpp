#include "spawn.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace ocpaudit::runner {

process_outcome run_process(const std::vector<std::string>& argv)
{
    process_outcome out;
    if (argv.empty()) {
        out.message = "empty command";
        return out;
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    // NOTE: posix_spawn (not posix_spawnp): the program is a path given by
    // CMake, never looked up in PATH, and no shell ever sees the arguments.
    const int rc = posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ);
    if (rc != 0) {
        out.message = fmt::format("posix_spawn {}: {}", argv[0], std::strerror(rc));
        return out;
    }
    out.started = true;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            out.message = fmt::format("waitpid: {}", std::strerror(errno));
            return out;
        }
    }
    if (WIFEXITED(status)) {
        out.exited = true;
        out.exit_code = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
        out.signal = WTERMSIG(status);
        out.message = fmt::format("killed by signal {} ({})", out.signal, strsignal(out.signal));
    }
    return out;
}

std::string command_line(const std::vector<std::string>& argv)
{
    std::string line;
    for (const auto& a : argv) {
        if (!line.empty()) line += ' ';
        const bool plain = !a.empty() && a.find_first_of(" \t\n'\"\\$`*?;&|<>()[]{}") == std::string::npos;
        if (plain) {
            line += a;
        } else {
            line += '\'';
            for (const char ch : a) line += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
            line += '\'';
        }
    }
    return line;
}

} // namespace ocpaudit::runner
