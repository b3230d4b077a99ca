#pragma once
// What a case run must produce, and the comparison with what ocpaudit produced.

#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ocpaudit::runner {

struct run_expectation {
    int exit_code = 0;
    std::set<std::string> failed;        ///< exactly the checks with status "fail"
    std::set<std::string> inconclusive;  ///< exactly the checks with status "inconclusive"
    std::set<std::string> passed;        ///< each must be present with status "pass"
};

/// Every difference between @p expected and the run, one line each; empty on a match.
/// @p report is the parsed --json report (std::nullopt when missing or unreadable,
/// with @p report_problem saying why).
[[nodiscard]] std::vector<std::string> compare(const run_expectation& expected, int exit_code,
                                               const std::optional<nlohmann::json>& report,
                                               const std::string& report_problem);

/// The checks of @p report as "name status value threshold unit" lines.
[[nodiscard]] std::vector<std::string> check_table(const nlohmann::json& report);

} // namespace ocpaudit::runner
