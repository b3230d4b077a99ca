#pragma once
// `ocpaudit convert IN OUT.h5`: any readable solution file (HDF5 version 1, MAT,
// CSV) written as a format version 1 file with the same numbers.

#include "problem_options.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace ocpaudit::app {

struct convert_options {
    std::string input;
    std::string output;
    std::string case_file;
    double read_timeout = 20.0;
    long max_nodes = 1'000'000;
    problem_options problem;
};

CLI::App* add_convert_command(CLI::App& app, convert_options& options);

/// 0 written; 2 bad input (message on stderr).
int run_convert(const convert_options& options);

} // namespace ocpaudit::app
