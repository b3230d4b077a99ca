#include "ocpaudit/mission/corner_conditions.hpp"

#include "ocpaudit/checks/checks.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

namespace ocpaudit {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// NOTE: the catalogue's units; the scales are the header's and the details'.
constexpr const char* costate_unit = "relative";
constexpr const char* hamiltonian_unit = "relative";

std::span<const double> span_of(const Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }

check_result result(std::string name, check_status status, double value, double threshold, std::string unit,
                    std::string where, std::string detail)
{
    return {std::move(name), status, value, threshold, std::move(unit), std::move(where), std::move(detail)};
}

/// pass at or below @p threshold; above it fail, or inconclusive when no case says
/// whether the knot is constrained; a figure that is not finite is inconclusive.
check_result judged(std::string name, double value, double threshold, std::string unit, std::string where,
                    std::string detail, const mission_settings& settings)
{
    check_status status = check_status::pass;
    if (!std::isfinite(value)) {
        status = check_status::inconclusive;
        detail += "; the figure is not finite";
    } else if (value > threshold) {
        status = settings.event_knots ? check_status::fail : check_status::inconclusive;
        if (!settings.event_knots)
            detail += "; the jump may be an interior-point constraint the file does not declare; give --case";
    }
    return result(std::move(name), status, value, threshold, std::move(unit), std::move(where), std::move(detail));
}

} // namespace

std::vector<check_result> check_corner_conditions(const solution& sol, const model& m, std::size_t k,
                                                  const mission_settings& settings)
{
    if (k >= sol.knots.size() || k + 1 >= sol.phases.size() || sol.knots[k].kind != knot_kind::continuous)
        throw std::invalid_argument(
            fmt::format("check_corner_conditions: knot {} is not a continuous knot of a solution with {} knots", k,
                        sol.knots.size()));
    const auto costate_name = fmt::format("continuous:{}:costate", k);
    const auto hamiltonian_name = fmt::format("continuous:{}:hamiltonian", k);
    const auto& a = sol.phases[k];
    const auto& b = sol.phases[k + 1];
    const auto where = fmt::format("knot {}: phase {} node {} -> phase {} node 0", k, k, a.nodes() - 1, k + 1);
    const auto both_skipped = [&](const std::string& why) {
        return std::vector<check_result>{
            result(costate_name, check_status::skipped, nan, default_corner_costate_tolerance, costate_unit, where,
                   why),
            result(hamiltonian_name, check_status::skipped, nan, default_corner_hamiltonian_tolerance,
                   hamiltonian_unit, where, why)};
    };
    for (const std::size_t p : {k, k + 1})
        if (!sol.phases[p].costates) return both_skipped(fmt::format("phase {} has no costates", p));
    if (settings.event_knots) {
        if (const auto it = settings.event_knots->find(k); it != settings.event_knots->end())
            return both_skipped(fmt::format(
                "the case's events {} name knot {}: an interior-point constraint there lets the costates jump "
                "(and H, where it constrains a time)",
                it->second, k));
    }
    const Eigen::Index nx = m.nx(), nu = m.nu();
    for (const auto* ph : {&a, &b}) {
        if (ph->nodes() < 1 || ph->states.cols() != nx || ph->costates->cols() != nx || ph->controls.cols() != nu) {
            const auto why = fmt::format("phase {} does not have model '{}''s {} states, {} controls and costates",
                                         ph == &a ? k : k + 1, m.id(), nx, nu);
            return {result(costate_name, check_status::inconclusive, nan, default_corner_costate_tolerance,
                           costate_unit, where, why),
                    result(hamiltonian_name, check_status::inconclusive, nan, default_corner_hamiltonian_tolerance,
                           hamiltonian_unit, where, why)};
        }
    }
    const Eigen::Index last = a.nodes() - 1;
    const Eigen::VectorXd x_minus = a.states.row(last).transpose(), x_plus = b.states.row(0).transpose();
    const Eigen::VectorXd u_minus = a.controls.row(last).transpose(), u_plus = b.controls.row(0).transpose();
    const Eigen::VectorXd l_minus = a.costates->row(last).transpose(), l_plus = b.costates->row(0).transpose();

    std::vector<check_result> out;
    // NOTE: relative to the larger side's largest costate at the knot. A Mayer
    // problem's costates have any positive scale, so only a relative figure means
    // the same for every producer; the knot's own costates are the right scale
    // because lambda never vanishes on a nontrivial extremal (the adjoint equation
    // is linear: lambda = 0 at one time is lambda = 0 throughout), and minimum time
    // keeps |lambda . f| = 1. The infinity norm over components in canonical units,
    // the unit every other costate check uses.
    const Eigen::VectorXd jump = l_plus - l_minus;
    Eigen::Index worst = 0;
    const double largest_jump = jump.cwiseAbs().maxCoeff(&worst);
    const double scale = std::max({l_minus.cwiseAbs().maxCoeff(), l_plus.cwiseAbs().maxCoeff(),
                                   std::numeric_limits<double>::min()});
    const auto& names = m.costate_names();
    const auto index = static_cast<std::size_t>(worst);
    out.push_back(judged(costate_name, largest_jump / scale, default_corner_costate_tolerance, costate_unit, where,
                         fmt::format("largest jump in {} ({:.6g} of max |lambda| {:.6g}); lambda(k, last) = [{:.9g}], "
                                     "lambda(k+1, first) = [{:.9g}]",
                                     index < names.size() ? names[index] : std::to_string(worst), largest_jump, scale,
                                     fmt::join(l_minus, ", "), fmt::join(l_plus, ", ")),
                         settings));

    // NOTE: the scale of hamiltonian_spread, over both phases: the jump is the
    // spread H would have across these two nodes if the phases were one.
    const double F = running_cost(sol.cost);
    const double h_minus = m.hamiltonian(span_of(x_minus), span_of(u_minus), span_of(l_minus), F);
    const double h_plus = m.hamiltonian(span_of(x_plus), span_of(u_plus), span_of(l_plus), F);
    const double h_scale = std::max(hamiltonian_scale(a, m, F), hamiltonian_scale(b, m, F));
    std::string detail = fmt::format("H(k, last) = {:.17g}, H(k+1, first) = {:.17g}, scale {:.6g}; H = F + lambda . f "
                                     "from the model with each node's x, u, lambda",
                                     h_minus, h_plus, h_scale);
    if (a.hamiltonian || b.hamiltonian) detail += " (the file's hamiltonian dataset is not used)";
    out.push_back(judged(hamiltonian_name, std::abs(h_plus - h_minus) / h_scale, default_corner_hamiltonian_tolerance,
                         hamiltonian_unit, where, std::move(detail), settings));
    return out;
}

} // namespace ocpaudit
