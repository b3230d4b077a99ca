#pragma once
// Small pieces shared by the node checks (internal to ocpaudit_checks).

#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/checks/check_result.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace ocpaudit::detail {

inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// Row i of a row-per-node matrix as a span (Eigen is column-major, so copy).
/// NOTE: sized for the largest model make_model accepts (model.hpp).
struct row_buffer {
    double data[std::max(max_model_states, max_model_controls)];
    std::span<const double> of(const Eigen::MatrixXd& m, Eigen::Index i, Eigen::Index cols)
    {
        for (Eigen::Index j = 0; j < cols; ++j) data[j] = m(i, j);
        return {data, static_cast<std::size_t>(cols)};
    }
};

inline check_result skipped(std::string name, double threshold, std::string unit, std::string reason)
{
    return {std::move(name), check_status::skipped, nan, threshold, std::move(unit), "", std::move(reason)};
}

/// First phase without costates, or -1.
inline int phase_without_costates(const solution& sol)
{
    for (std::size_t p = 0; p < sol.phases.size(); ++p)
        if (!sol.phases[p].costates) return static_cast<int>(p);
    return -1;
}

/// Running extreme over phases and nodes, remembering where it occurred.
struct extreme {
    double value;
    int phase = -1;
    int node = -1;
    bool largest;
    explicit extreme(bool want_largest)
        : value(want_largest ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity()),
          largest(want_largest)
    {
    }
    /// @return true when (v, p, n) became the extreme.
    bool take(double v, int p, int n)
    {
        // NOTE: a NaN figure always wins, so it cannot hide behind a finite one.
        if (std::isnan(value) || !(std::isnan(v) || (largest ? v > value : v < value))) return false;
        value = v;
        phase = p;
        node = n;
        return true;
    }
    [[nodiscard]] bool found() const { return node >= 0; }
};

/// pass when value <= threshold (or >= for a lower bound); NaN fails.
inline check_status judge_at_most(double value, double threshold)
{
    return value <= threshold ? check_status::pass : check_status::fail;
}
inline check_status judge_at_least(double value, double threshold)
{
    return value >= threshold ? check_status::pass : check_status::fail;
}

// The pieces of a check's registry definition (check_registry.hpp): each check's
// file defines its `<name>_check()` with these.
inline constexpr const char* canonical = "canonical (DU, rad, DU/TU)";
inline constexpr const char* h_scale = "relative to max(|F|, max |lambda.f|)";

/// A threshold kept in audit_thresholds: its default is the member's initialiser
/// (audit_settings.hpp holds the measurements behind each).
inline threshold_definition member_threshold(std::string name, double audit_thresholds::*member, std::string unit,
                                      std::string reason)
{
    return {std::move(name), audit_thresholds{}.*member, std::move(unit), std::move(reason), member};
}

/// A node check whose own threshold is @p own; @p more are further thresholds it reads.
inline check_definition node_check(std::string name, std::string unit, std::string reason, threshold_definition own,
                            node_check_function run, std::vector<threshold_definition> more = {})
{
    check_definition d{std::move(name), std::move(unit), std::move(reason), own.default_value, {std::move(own)}, run};
    for (auto& t : more) d.thresholds.push_back(std::move(t));
    return d;
}

/// @p d marked as reading the costates (check_definition::reads_costates).
inline check_definition reading_costates(check_definition d)
{
    d.reads_costates = true;
    return d;
}


} // namespace ocpaudit::detail
