#pragma once
// `ocpaudit report`: the mean-square-error report across many files (thesis
// Table 8 over a sweep) as Markdown, CSV or HTML, from solution files audited
// here and JSON reports merged as they are.

#include "check_command.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace ocpaudit::app {

struct report_options {
    /// Solution files (audited as `check` audits them) and JSON reports of
    /// `check --json` or `--jsonl` (merged without auditing), told apart by content.
    std::vector<std::string> inputs;
    std::string markdown_out;
    std::string csv_out;
    std::string html_out;
    int jobs = 0;        ///< -j N: the audits' workers; 0: the cores
    check_options audit; ///< --case and the audit options, for the solution files
};

/// Adds the `report` subcommand and its options to @p app.
CLI::App* add_report_command(CLI::App& app, report_options& options);

/// Writes the outputs asked for and a summary on stdout (one line per file, the
/// duplicates, the counts). A bad input (an unreadable or malformed file, a JSON
/// file that is no report) is its own error row and never stops the others.
/// @return the worst of the files (2 any error, else 1 any fail or inconclusive,
///         else 0); 2 for bad usage (no output, a case or option that is wrong,
///         an output that cannot be written).
int run_report(const report_options& options);

} // namespace ocpaudit::app
