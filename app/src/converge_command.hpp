#pragma once
// `ocpaudit converge`: one problem at increasing node counts (or mesh
// refinements), audited file by file: the convergence study of
// reports/convergence_study.hpp on stdout, as JSON and as an HTML page.

#include "check_command.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace ocpaudit::app {

struct converge_options {
    std::vector<std::string> files; ///< the same problem at several N, in any order
    std::string json_out;
    std::string html_out;
    int jobs = 0;
    check_options audit; ///< --case and the audit options
};

CLI::App* add_converge_command(CLI::App& app, converge_options& options);

/// Audits every file, refuses files that are not the same problem (model, cost,
/// parameters, phase count, and the case's problem with --case), prints the study
/// and writes the outputs. @return 0 when the study was made, 2 on bad input (a
/// message naming the file and what differs): the study reports the verdicts of
/// the files, it does not gate on them.
int run_converge(const converge_options& options);

} // namespace ocpaudit::app
