#pragma once
/// @file
/// The outcome of one check: plain data, never thrown.

#include <string>
#include <vector>

namespace ocpaudit {

enum class check_status { pass, fail, inconclusive, skipped };

[[nodiscard]] const char* to_string(check_status status);

struct check_result {
    std::string name;          ///< e.g. "feasibility", "hamiltonian.spread"
    check_status status = check_status::skipped;
    double value = 0.0;        ///< the figure compared with the threshold (NaN when skipped)
    double threshold = 0.0;
    std::string unit;          ///< e.g. "DU", "deg", "" for dimensionless
    std::string where;         ///< e.g. "phase 0, node 7, state v, rkf78/lagrange"
    std::string detail;        ///< reason for skipped / inconclusive, or extra context
};

/// Orders statuses for combining: skipped < pass < inconclusive < fail.
[[nodiscard]] int severity(check_status status);

/// pass when every check passed or was skipped; fail when any failed; otherwise
/// inconclusive. (An input error is the verdict "error" and never reaches here.)
[[nodiscard]] check_status overall_verdict(const std::vector<check_result>& checks);

} // namespace ocpaudit
