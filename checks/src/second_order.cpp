#include "check_helpers.hpp"
#include "ocpaudit/checks/checks.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace ocpaudit {

using namespace detail;

namespace {
/// NOTE: a control within this distance of a bound is treated as on it, where
/// d2H/du2 >= 0 is not required (the minimum may sit on the bound), rad.
constexpr double on_bound_margin = 1e-6;
} // namespace

check_result check_second_order(const solution& sol, const model& m, double threshold)
{
    const char* name = "second_order";
    const char* unit = "d2H/du2 relative to max |d2H/du2|";
    if (int p = phase_without_costates(sol); p >= 0)
        return skipped(name, threshold, unit, fmt::format("phase {} has no costates", p));
    const int nx = m.nx(), nu = m.nu();
    std::vector<double> lower(nu), upper(nu), hess(nu * nu);
    m.control_bounds(lower, upper);
    extreme worst(false);
    double largest = 0.0;
    int off_bound_nodes = 0, total_nodes = 0;
    row_buffer x, u, l;
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        for (Eigen::Index i = 0; i < ph.nodes(); ++i) {
            ++total_nodes;
            const auto ui = u.of(ph.controls, i, nu);
            bool interior = true;
            for (int k = 0; k < nu; ++k)
                interior = interior && ui[k] > lower[k] + on_bound_margin && ui[k] < upper[k] - on_bound_margin;
            if (!interior) continue;
            ++off_bound_nodes;
            m.hamiltonian_hessian_u(x.of(ph.states, i, nx), ui, l.of(*ph.costates, i, nx), hess);
            const Eigen::Map<const Eigen::MatrixXd> h(hess.data(), nu, nu);
            const double smallest = nu == 1 ? h(0, 0) : Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h).eigenvalues()(0);
            worst.take(smallest, static_cast<int>(p), static_cast<int>(i));
            largest = std::max(largest, h.cwiseAbs().maxCoeff());
        }
    }
    if (!worst.found())
        return skipped(name, threshold, unit, "every control is on a bound at every node");
    // NOTE: relative, because the costates of a Mayer problem have an arbitrary scale.
    const double value = worst.value / std::max(largest, std::numeric_limits<double>::min());
    return {name, judge_at_least(value, threshold), value, threshold, unit,
            fmt::format("phase {}, node {}", worst.phase, worst.node),
            fmt::format("Legendre-Clebsch at {} of {} nodes (controls off their bounds); min d2H/du2 = {:.6g}",
                        off_bound_nodes, total_nodes, worst.value)};
}

} // namespace ocpaudit
