#include "check_helpers.hpp"
#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/checks/checks.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>
#include <span>
#include <vector>

namespace ocpaudit {

using namespace detail;

namespace {
/// NOTE: a control within this distance of a bound is treated as on it, where
/// d2H/du2 >= 0 is not required (the minimum may sit on the bound), rad.
constexpr double on_bound_margin = 1e-6;
/// NOTE: d2H/du2 is judged at the node's control and at u -+ this step along each
/// control, the largest of those smallest eigenvalues counting, rad. Where the
/// minimum of H is degenerate (d2H/du2 = 0 at u*: the sail at every edge-on crossing,
/// where the primer points at the Sun and H - H* ~ |alpha - alpha*|^3), a control
/// off u* by its discretisation error e reads d2H/du2 ~ d3H/du3 e, of either sign
/// (measured: -1.6e-6 relative at the edge-on knot of a double rendezvous whose
/// every other check passes). 1e-3 rad (0.06 deg) is a ninth of the steering law's
/// 0.5 deg tolerance; a maximum or saddle of H keeps d2H/du2 < 0 over a neighbourhood
/// of O(1) rad (the sail: a quarter period), so it is still caught.
constexpr double control_accuracy = 1e-3;
} // namespace

second_order_node second_order_at_node(const model& m, std::span<const double> x, std::span<const double> u,
                                       std::span<const double> lambda)
{
    const int nu = m.nu();
    std::array<double, max_model_controls> lower{}, upper{}, uk{};
    m.control_bounds(std::span<double>(lower.data(), static_cast<std::size_t>(nu)),
                     std::span<double>(upper.data(), static_cast<std::size_t>(nu)));
    second_order_node out;
    for (int k = 0; k < nu; ++k)
        out.interior = out.interior && u[k] > lower[k] + on_bound_margin && u[k] < upper[k] - on_bound_margin;
    if (!out.interior) return out;
    std::array<double, max_model_controls * max_model_controls> hess{};
    const std::span<double> hess_view(hess.data(), static_cast<std::size_t>(nu * nu));
    std::copy(u.begin(), u.end(), uk.begin());
    // The smallest eigenvalue of d2H/du2 at uk; at the node's own control also its
    // largest entry, the scale (the neighbouring evaluations only judge, never scale).
    const auto smallest_at = [&](std::span<const double> at, bool scale) {
        m.hamiltonian_hessian_u(x, at, lambda, hess_view);
        const Eigen::Map<const Eigen::MatrixXd> h(hess.data(), nu, nu);
        if (scale) out.largest_entry = h.cwiseAbs().maxCoeff();
        return nu == 1 ? h(0, 0) : Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h).eigenvalues()(0);
    };
    double best = smallest_at(u, true);
    for (int k = 0; k < nu; ++k)
        for (const double step : {-control_accuracy, control_accuracy}) {
            uk[static_cast<std::size_t>(k)] = u[k] + step;
            best = std::max(best, smallest_at(std::span<const double>(uk.data(), u.size()), false));
            uk[static_cast<std::size_t>(k)] = u[k];
        }
    out.smallest = best;
    return out;
}

check_result check_second_order(const solution& sol, const model& m, double threshold)
{
    const char* name = "second_order";
    const char* unit = "d2H/du2 relative to max |d2H/du2|";
    if (m.capabilities().control_enters_linearly)
        return skipped(name, threshold, unit,
                       fmt::format("model '{}': the control enters H linearly, so d2H/du2 = 0 and Legendre-Clebsch "
                                   "does not apply (the minimum is bang-bang or singular)",
                                   m.id()));
    if (int p = phase_without_costates(sol); p >= 0)
        return skipped(name, threshold, unit, fmt::format("phase {} has no costates", p));
    const int nx = m.nx(), nu = m.nu();
    extreme worst(false);
    double largest = 0.0;
    int off_bound_nodes = 0, total_nodes = 0;
    row_buffer x, u, l;
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        for (Eigen::Index i = 0; i < ph.nodes(); ++i) {
            ++total_nodes;
            const second_order_node node =
                second_order_at_node(m, x.of(ph.states, i, nx), u.of(ph.controls, i, nu), l.of(*ph.costates, i, nx));
            if (!node.interior) continue;
            ++off_bound_nodes;
            largest = std::max(largest, node.largest_entry);
            worst.take(node.smallest, static_cast<int>(p), static_cast<int>(i));
        }
    }
    if (!worst.found())
        return skipped(name, threshold, unit, "every control is on a bound at every node");
    // NOTE: relative, because the costates of a Mayer problem have an arbitrary scale.
    const double value = worst.value / std::max(largest, std::numeric_limits<double>::min());
    return {name, judge_at_least(value, threshold), value, threshold, unit,
            fmt::format("phase {}, node {}", worst.phase, worst.node),
            fmt::format("Legendre-Clebsch at {} of {} nodes (controls off their bounds, each judged at its best "
                        "within {} rad); min d2H/du2 = {:.6g}",
                        off_bound_nodes, total_nodes, control_accuracy, worst.value)};
}

/// The registry entry (check_registry.cpp: CHECK(second_order)).
check_definition second_order_check()
{
    return reading_costates(node_check("second_order", "d2H/du2 relative to max |d2H/du2|",
                      "smallest d2H/du2 eigenvalue at nodes with the controls off their bounds (Legendre-Clebsch)",
                      member_threshold("second_order", &audit_thresholds::second_order, "relative",
                                       "Legendre-Clebsch requires >= 0; -1e-8 absorbs rounding where H is flat"),
                      [](const node_check_context& c) {
                          return check_second_order(c.sol, c.m, c.settings.thresholds.second_order);
                      }));
}

} // namespace ocpaudit
