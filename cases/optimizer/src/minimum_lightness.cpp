#include "ocpaudit/optimizer/minimum_lightness.hpp"

#include "ocpaudit/optimizer/ps_problems.hpp"

#include <limits>

namespace ocpaudit::optimizer {

lightness_result minimum_lightness_cycler(const ps_settings& settings, double beta_low, double beta_high,
                                          double beta_tolerance)
{
    lightness_result out;
    out.synodic_period = earth_mars_synodic_period();
    // NOTE: two starts per beta, the honest cold guess and the last feasible
    // solution, and the better converged one is kept: a single warm-started chain
    // wandered between local optima (T(beta) not monotone, 60 nodes 0.3029 or
    // 0.3078 depending on IPOPT's path).
    const auto solve = [&](double beta, const ps_result* warm) {
        const auto problem = double_rendezvous_total_time(beta);
        auto r = solve_pseudospectral(problem, settings, nullptr);
        if (warm != nullptr) {
            auto w = solve_pseudospectral(problem, settings, warm);
            if (w.converged && (!r.converged || w.objective < r.objective)) r = std::move(w);
        }
        lightness_step s{beta, r.converged ? r.objective : std::numeric_limits<double>::quiet_NaN(), r.converged,
                         r.iterations};
        out.steps.push_back(s);
        return r;
    };
    auto high = solve(beta_high, nullptr);
    if (!high.converged || high.objective > out.synodic_period) return out;
    const auto low = solve(beta_low, &high);
    if (!low.converged || low.objective <= out.synodic_period) return out;
    double lo = beta_low, hi = beta_high;
    while (hi - lo > beta_tolerance) {
        const double mid = 0.5 * (lo + hi);
        auto r = solve(mid, &high);
        if (!r.converged) return out;
        if (r.objective <= out.synodic_period) {
            hi = mid;
            high = std::move(r);
        } else {
            lo = mid;
        }
    }
    out.converged = true;
    out.beta = hi;
    out.solution = std::move(high);
    return out;
}

} // namespace ocpaudit::optimizer
