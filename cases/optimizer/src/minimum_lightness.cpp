#include "ocpaudit/optimizer/minimum_lightness.hpp"

#include "ocpaudit/optimizer/ps_problems.hpp"

#include <limits>

namespace ocpaudit::optimizer {

lightness_result minimum_lightness_cycler(const ps_settings& settings, double beta_low, double beta_high,
                                          double beta_tolerance, const std::optional<fixed_mesh_settings>& mesh)
{
    lightness_result out;
    out.synodic_period = earth_mars_synodic_period();
    // NOTE: two starts per beta, the honest cold guess and the last feasible
    // solution, and the better converged one is kept: a single warm-started chain
    // wandered between local optima (T(beta) not monotone, 60 nodes 0.3029 or
    // 0.3078 depending on IPOPT's path).
    // One solve: the problem as solved, its solution and (with a mesh) the coarse
    // one-polynomial solution that warm-starts the next beta.
    struct solved {
        ps_problem problem;
        ps_result result, coarse;
    };
    const auto solve_once = [&](const ps_problem& problem, const ps_result* warm) {
        if (!mesh) {
            auto r = solve_pseudospectral(problem, settings, warm);
            return solved{problem, r, r};
        }
        auto m = solve_on_fixed_mesh(problem, settings, *mesh, warm);
        return solved{std::move(m.problem), std::move(m.result), std::move(m.coarse)};
    };
    const auto solve = [&](double beta, const ps_result* warm) {
        const auto problem = double_rendezvous_total_time(beta);
        auto r = solve_once(problem, nullptr);
        if (warm != nullptr) {
            auto w = solve_once(problem, warm);
            if (w.result.converged && (!r.result.converged || w.result.objective < r.result.objective))
                r = std::move(w);
        }
        lightness_step s{beta, r.result.converged ? r.result.objective : std::numeric_limits<double>::quiet_NaN(),
                         r.result.converged, r.result.iterations};
        out.steps.push_back(s);
        return r;
    };
    auto high = solve(beta_high, nullptr);
    if (!high.result.converged || high.result.objective > out.synodic_period) return out;
    const auto low = solve(beta_low, &high.coarse);
    if (!low.result.converged || low.result.objective <= out.synodic_period) return out;
    double lo = beta_low, hi = beta_high;
    while (hi - lo > beta_tolerance) {
        const double mid = 0.5 * (lo + hi);
        auto r = solve(mid, &high.coarse);
        if (!r.result.converged) return out;
        if (r.result.objective <= out.synodic_period) {
            hi = mid;
            high = std::move(r);
        } else {
            lo = mid;
        }
    }
    out.converged = true;
    out.beta = hi;
    out.problem = std::move(high.problem);
    out.solution = std::move(high.result);
    return out;
}

} // namespace ocpaudit::optimizer
