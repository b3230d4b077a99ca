#pragma once
/// @file
/// Every check an audit can report, in report order: the node checks of the
/// registry (checks/check_registry.hpp), then the mission's knot and launch
/// checks (their default tolerances are mission_settings.hpp's constants), then
/// a case's. README.md's "Checks and thresholds" table lists each of them with
/// the default here (tests/audit checks that the two agree).

#include "ocpaudit/checks/check_registry.hpp"

#include <string_view>
#include <vector>

namespace ocpaudit {

/// The whole catalogue: node checks, mission checks, case checks.
[[nodiscard]] const std::vector<check_definition>& registered_checks();

/// The mission's checks (produced by run_mission_audit), by name pattern.
[[nodiscard]] const std::vector<check_definition>& mission_check_definitions();
/// A case's checks (produced by check_case), by name pattern.
[[nodiscard]] const std::vector<check_definition>& case_check_definitions();

/// Whether the result name @p name is an instance of the pattern @p pattern:
/// `<k>` matches a knot index (digits), `<kind>` a knot kind (letters), `<name>`
/// a constraint name (anything but ':'); other characters match themselves.
[[nodiscard]] bool matches_check_name(std::string_view pattern, std::string_view name);

/// The definition of the result named @p name, or nullptr.
[[nodiscard]] const check_definition* find_check_definition(std::string_view name);

} // namespace ocpaudit
