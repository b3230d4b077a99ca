#pragma once
/// @file
/// Reading solution files (format version 1, docs/solution-format.md).
///
/// HDF5 1.10.8 can crash or hang on malformed files before any check of ours runs,
/// so read_solution() does the HDF5 work in a forked child process under resource
/// limits and a timeout; a crash, hang or exhausted limit there becomes an
/// input_error naming the file. read_solution_in_process() is the unguarded
/// reader the child runs (also used by tests on files the tests wrote).

#include "ocpaudit/core/solution.hpp"

#include <cstddef>
#include <string>

namespace ocpaudit {

struct read_limits {
    long max_nodes = 1'000'000;      ///< per phase; a larger declared size is refused before reading
    long max_components = 64;        ///< columns of states / controls / costates
    long max_phases = 10'000;
    double timeout_seconds = 20.0;   ///< wall clock for the child
    std::size_t memory_bytes = std::size_t{2} << 30; ///< RLIMIT_AS of the child
};

/// Sandboxed read: the result, or input_error "<file>: <piece>: found ..., expected ...".
[[nodiscard]] solution read_solution(const std::string& path, const read_limits& limits = {});

/// Unguarded read in this process. Same checks and messages as read_solution.
[[nodiscard]] solution read_solution_in_process(const std::string& path, const read_limits& limits = {});

} // namespace ocpaudit
