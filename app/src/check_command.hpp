#pragma once
// `ocpaudit check`: options as plain data, and the run that turns them into an exit status.

#include "problem_options.hpp"

#include "ocpaudit/audit/audit_document.hpp"
#include "ocpaudit/cases/case_definition.hpp"
#include "ocpaudit/checks/audit_settings.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace ocpaudit::app {

struct check_options {
    /// The solution files and directories given (FILE...); one file is a
    /// single audit, anything more a batch (batch_run.hpp).
    std::vector<std::string> files;
    std::string files_from;  ///< --files-from LIST: one path per line, '-' for stdin
    std::string jsonl_out;   ///< --jsonl PATH: a batch's reports, one JSON line per file
    int jobs = 0;            ///< -j N: a batch's workers; 0: the cores
    std::string shard;       ///< --shard K/N: the K-th of N interleaved parts of the batch
    /// --reader-process: a batch's readers, "reused" (one sandboxed reader
    /// process per worker, replaced after any file it did not read cleanly) or
    /// "per-file" (a fresh child for every file, as a single audit has).
    std::string reader_process = "reused";
    std::string json_out;
    std::string html_out;  ///< --html: --report html=PATH
    std::string junit_out; ///< --junit: --report junit=PATH
    std::string case_file;
    std::string interpolant = "auto";
    std::vector<std::string> integrators;
    std::vector<std::string> compared_interpolants;
    std::vector<std::string> thresholds; ///< NAME=VALUE
    std::vector<std::string> reports;    ///< FORMAT=PATH (reports/renderers.hpp)
    double rel_tol = 1e-11;
    double abs_tol = 1e-12;
    double max_step = 0.0;
    bool step_over_nodes = false;
    bool full_matrix = false;
    bool reconstruct_costates = false;
    int samples_per_interval = 16;
    double time_budget = 300.0; ///< --time-budget S: the audit's wall clock (audit_settings::time_budget_seconds)
    double read_timeout = 20.0;
    /// NOTE: a phase's global Lagrange interpolant costs O(N) per evaluation and
    /// O(N^2) to set up, so a file of 10^6 nodes would not hang the reader but the
    /// audit; 5000 is ten times the largest pseudospectral phase in common use.
    long max_nodes = 5000;
    problem_options problem; ///< for a MAT or CSV file
};

/// Adds the `check` subcommand and its options to @p app.
CLI::App* add_check_command(CLI::App& app, check_options& options);

/// Adds the options of an audit (--case through the problem options: what
/// `check`, `report` and `converge` share) to @p command.
void add_audit_options(CLI::App& command, check_options& options);

/// Runs the audit: 0 every check passed, 1 a check failed or was inconclusive,
/// 2 bad input (message on stderr, and the JSON error report when asked for).
/// A batch (several files, a directory, --files-from) runs run_batch.
int run_check(const check_options& options);

/// @p file read in the sandbox as `check` reads it (the limits and problem of
/// @p options, the case @p the_case, may be null). @throws input_error.
[[nodiscard]] solution read_input(const check_options& options, const std::string& file, const case_definition* the_case);

/// The audit of @p file with @p settings (and @p the_case, may be null): reads
/// it in the sandbox (a child of its own, or @p reader's process when given)
/// and audits it; the document's provenance names the file.
/// @throws input_error on bad input.
[[nodiscard]] audit_document audit_file(const check_options& options, const std::string& file,
                                        const case_definition* the_case, const audit_settings& settings,
                                        solution_reader_process* reader = nullptr);

/// The bounds a file is read under: --read-timeout, --max-nodes.
[[nodiscard]] read_limits read_limits_of(const check_options& options);

/// The settings @p options ask for over @p base (the defaults or a case's).
/// @throws input_error for an unknown name or a malformed NAME=VALUE.
[[nodiscard]] audit_settings make_settings(const check_options& options, audit_settings base);

} // namespace ocpaudit::app
