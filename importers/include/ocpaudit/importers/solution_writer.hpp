#pragma once
/// @file
/// Writes a solution in format version 1 (variable-length UTF-8 string
/// attributes, as h5py writes). Component names come from the model.

#include "ocpaudit/core/solution.hpp"

#include <string>

namespace ocpaudit {

/// @throws input_error for an unknown model or inconsistent shapes;
///         std::runtime_error when HDF5 cannot write @p path.
void write_solution(const std::string& path, const solution& sol);

} // namespace ocpaudit
