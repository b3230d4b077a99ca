#include "check_helpers.hpp"
#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/core/units.hpp"

#include <fmt/format.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace ocpaudit {

using namespace detail;

namespace {

/// NOTE: for a control entering H linearly the law is bang-bang on the switching
/// function dH/du, and a node whose |dH/du| is below this fraction of max
/// |lambda_i| cannot be judged by it: there the sign of a direct method's
/// switching function is its covector-mapping error, not the minimum principle's
/// (the committed rate-limited reference measures 1.4e-8 to 1.6e-5 on its
/// singular arcs, and 2.5e-5 with the wrong sign one node after its bang
/// junction), and on a singular arc the control follows from the switching
/// function's time derivatives, which a pointwise law cannot see. 1e-4 is 4x
/// the wrong-signed value; the same file's bang arc measures 1.3e-4 to 1.8e-2
/// from its third node to its fourth-last, which are judged.
constexpr double undecided_switching = 1e-4;

/// max |dH/du_j| / max |lambda_i| at node @p i of @p ph.
double relative_switching(const model& m, const phase& ph, Eigen::Index i, row_buffer& x, row_buffer& u,
                          row_buffer& l)
{
    std::array<double, max_model_controls> grad{};
    const int nx = m.nx(), nu = m.nu();
    const auto li = l.of(*ph.costates, i, nx);
    m.hamiltonian_gradient_u(x.of(ph.states, i, nx), u.of(ph.controls, i, nu), li,
                             std::span<double>(grad.data(), static_cast<std::size_t>(nu)));
    double g = 0.0, scale = 0.0;
    for (int j = 0; j < nu; ++j) g = std::max(g, std::abs(grad[static_cast<std::size_t>(j)]));
    for (const double v : li) scale = std::max(scale, std::abs(v));
    return scale > 0.0 ? g / scale : std::numeric_limits<double>::infinity();
}

/// "deg" for an angle; for a control in rad/TU (a rate), "deg/TU": the detail's
/// unit. NOTE: the result keeps the registered unit "deg" (one unit per check,
/// check_registry.cpp); the detail says when the value is a rate.
std::string unit_of(const model& m)
{
    const auto& units = m.capabilities().control_units;
    if (units.empty() || units.front().rfind("rad", 0) != 0) return "deg";
    return "deg" + units.front().substr(3);
}

} // namespace

check_result check_steering_law(const solution& sol, const model& m, double threshold_deg)
{
    const char* name = "steering_law";
    const char* unit = "deg";
    const std::string value_unit = unit_of(m);
    if (int p = phase_without_costates(sol); p >= 0)
        return skipped(name, threshold_deg, unit, fmt::format("phase {} has no costates", p));
    const int nx = m.nx(), nu = m.nu();
    const bool linear = m.capabilities().control_enters_linearly;
    std::array<double, max_model_controls> law{};
    const std::span<double> law_view(law.data(), static_cast<std::size_t>(nu));
    extreme worst(true);
    double sum_sq = 0.0;
    int count = 0, undecided = 0;
    row_buffer x, u, l;
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        // NOTE: interior nodes only: at the ends transversality may zero the
        // costates that steer (a flyby's lambda_u(tf) = lambda_v(tf) = 0), where the law is undefined.
        for (Eigen::Index i = 1; i + 1 < ph.nodes(); ++i) {
            if (linear && relative_switching(m, ph, i, x, u, l) < undecided_switching) {
                ++undecided;
                continue;
            }
            const auto xi = x.of(ph.states, i, nx);
            m.optimal_control(xi, l.of(*ph.costates, i, nx), law_view);
            // NOTE: the model's own metric (the sail: the angle between the sail
            // normals, so edge-on at -pi/2 and +pi/2 is one sail; a cone and clock
            // pair: the angle between the directions, defined at a zero cone angle).
            const double diff = units::rad_to_deg(m.control_distance(xi, u.of(ph.controls, i, nu), law_view));
            sum_sq += diff * diff;
            ++count;
            worst.take(diff, static_cast<int>(p), static_cast<int>(i));
        }
    }
    const auto on_singular_arcs = [&] {
        return fmt::format("{} interior node(s) with |dH/du| < {:g} max |lambda| (singular arcs, or a switch the "
                           "costates cannot place): the bang-bang law cannot judge them",
                           undecided, undecided_switching);
    };
    if (count == 0) {
        if (undecided == 0) return skipped(name, threshold_deg, unit, "no interior nodes");
        return {name, check_status::inconclusive, std::numeric_limits<double>::quiet_NaN(), threshold_deg, unit, "",
                on_singular_arcs()};
    }
    check_status status = judge_at_most(worst.value, threshold_deg);
    std::string detail = fmt::format("RMS {:.4g} {} over {} interior nodes ({})", std::sqrt(sum_sq / count), value_unit,
                                     count, m.capabilities().control_metric);
    if (value_unit != unit) detail += fmt::format("; the value is in {}", value_unit);
    if (undecided > 0) {
        // NOTE: the judged nodes pass, but the others' control is not verified.
        if (status == check_status::pass) status = check_status::inconclusive;
        detail += "; " + on_singular_arcs();
    }
    return {name, status, worst.value, threshold_deg, unit, fmt::format("phase {}, node {}", worst.phase, worst.node),
            detail};
}

/// The registry entry (check_registry.cpp: CHECK(steering_law)).
check_definition steering_law_check()
{
    return reading_costates(node_check("steering_law", "deg",
                      "largest angle between the file's controls and the steering law at interior nodes",
                      member_threshold("steering_law", &audit_thresholds::steering_law_deg, "deg",
                                       "a direct method misses the law by its discretisation error; a few degrees "
                                       "must fail"),
                      [](const node_check_context& c) {
                          return check_steering_law(c.sol, c.m, c.settings.thresholds.steering_law_deg);
                      }));
}

} // namespace ocpaudit
