#pragma once
/// @file
/// CLI11 parsing with the tools' exit convention (run_tool.hpp): --help and
/// --version print and exit 0, any usage error prints CLI11's message and exits 2.
/// Header-only: only the command-line tools, which link CLI11, include it.

#include <CLI/CLI.hpp>

#include <optional>

namespace ocpaudit {

/// Parses @p argv into @p app. @return the exit status when the tool should stop
/// now (0 after help or version, 2 after a usage error), std::nullopt to go on.
[[nodiscard]] inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv)
{
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e); // help and version: CLI11's Success family
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 2; // NOTE: usage errors are exit 2, whatever code CLI11 would pick
    }
    return std::nullopt;
}

} // namespace ocpaudit
