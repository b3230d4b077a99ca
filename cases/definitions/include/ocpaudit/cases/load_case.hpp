#pragma once
/// @file
/// Reading a case file (JSON).

#include "ocpaudit/cases/case_definition.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit {

/// Reads, validates and compiles the case file @p path.
/// @throws input_error "<path>: <JSON pointer>: found ..., expected ..." for an
///         unreadable file, invalid JSON, a missing, unknown or mistyped key, an
///         unknown model or parameter, a bad expression or unknown variable.
[[nodiscard]] case_definition load_case(const std::filesystem::path& path);

/// As load_case, from JSON text; @p source names it in messages and
/// @p base_dir resolves the solution files.
[[nodiscard]] case_definition parse_case(std::string_view text, const std::string& source,
                                         const std::filesystem::path& base_dir);

/// Check names a case may give a threshold for (threshold_names() of the checks).
[[nodiscard]] const std::vector<std::string>& known_threshold_names();

} // namespace ocpaudit
