#include "check_helpers.hpp"
#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/propagator/propagate.hpp"

#include <fmt/format.h>

namespace ocpaudit {

using namespace detail;

check_result check_adjoint(const solution& sol, const model& m, const std::vector<interpolant_kind>& kinds,
                           const integrator& integ, double threshold, interpolant_cache& cache)
{
    const char* name = "adjoint";
    const char* unit = "relative to max |lambda_file|";
    if (int p = phase_without_costates(sol); p >= 0)
        return skipped(name, threshold, unit, fmt::format("phase {} has no costates", p));
    const int nx = m.nx();
    extreme worst(true);
    int worst_component = 0;
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        const interpolant_kind kind = kinds.at(p);
        const control_interpolant& controls = cache.get(ph, kind);
        const std::vector<double> bounds = restart_step_bounds(sol, p, integ.settings());
        const phase_propagation prop = propagate_with_adjoint(m, ph, controls, integ, bounds);
        if (!prop.success)
            return {name, check_status::inconclusive, nan, threshold, unit, fmt::format("phase {}", p),
                    fmt::format("the adjoint propagation failed ({}): {}", to_string(integ.settings().kind),
                                prop.message)};
        const Eigen::MatrixXd& lam = *ph.costates;
        const double scale = std::max(lam.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
        const Eigen::MatrixXd err = (prop.states.rightCols(nx) - lam).cwiseAbs() / scale;
        for (Eigen::Index i = 0; i < err.rows(); ++i)
            for (int k = 0; k < nx; ++k)
                if (worst.take(err(i, k), static_cast<int>(p), static_cast<int>(i))) worst_component = k;
    }
    return {name, judge_at_most(worst.value, threshold), worst.value, threshold, unit,
            fmt::format("phase {}, node {}, {}", worst.phase, worst.node,
                        m.costate_names().at(static_cast<std::size_t>(worst_component))),
            fmt::format("lambda' = -dH/dx from the first node's costates, {}/{} (each phase along the path its "
                        "feasibility witness flies)",
                        to_string(integ.settings().kind), to_string(kinds.at(static_cast<std::size_t>(worst.phase))))};
}

/// The registry entry (check_registry.cpp: CHECK(adjoint)).
check_definition adjoint_check()
{
    return reading_costates(node_check("adjoint", "relative to max |lambda_file|",
                      "costates propagated from the first node versus the file's, reference integrator",
                      member_threshold("adjoint", &audit_thresholds::adjoint, "relative",
                                       "the reference extremals give 1e-12 to 1e-9"),
                      [](const node_check_context& c) {
                          return check_adjoint(c.sol, c.m, c.flown, c.reference, c.settings.thresholds.adjoint, c.controls);
                      }));
}

} // namespace ocpaudit
