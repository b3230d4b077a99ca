#include "ocpaudit/optimizer/minimum_lightness.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/optimizer/ps_problems.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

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
    out.problem = double_rendezvous_total_time(hi);
    return out;
}

namespace {
/// Thrown out of the root finder's function when a solve fails (caught below).
struct failed_solve : std::runtime_error {
    failed_solve() : std::runtime_error("a mesh solve failed") {}
};
} // namespace

lightness_result minimum_lightness_on_mesh(const ps_settings& settings, const fixed_mesh_settings& mesh,
                                           double beta_low, double beta_high, double beta_tolerance,
                                           int max_evaluations)
{
    if (!(beta_low > 0.0 && beta_low < beta_high))
        throw_input_error("beta range", fmt::format("[{}, {}]", beta_low, beta_high), "0 < low < high");
    lightness_result out;
    out.synodic_period = earth_mars_synodic_period();
    double best = std::numeric_limits<double>::infinity();
    const auto excess = [&](double beta) {
        auto m = solve_on_fixed_mesh(double_rendezvous_total_time(beta), settings, mesh);
        const bool ok = m.result.converged && !m.result.phases.empty();
        out.steps.push_back({beta, ok ? m.result.objective : std::numeric_limits<double>::quiet_NaN(), ok,
                             m.result.iterations});
        if (!ok) throw failed_solve();
        const double f = m.result.objective - out.synodic_period;
        if (std::abs(f) < best) {
            best = std::abs(f);
            out.beta = beta;
            out.solution = std::move(m.result);
            out.problem = std::move(m.problem);
        }
        return f;
    };
    try {
        const double f_low = excess(beta_low), f_high = excess(beta_high);
        if (!(f_low > 0.0) || !(f_high <= 0.0)) return out;
        auto iterations = static_cast<std::uintmax_t>(std::max(0, max_evaluations - 2));
        const auto narrow = [&](double a, double b) { return std::abs(b - a) <= beta_tolerance; };
        const auto [a, b] =
            boost::math::tools::toms748_solve(excess, beta_low, beta_high, f_low, f_high, narrow, iterations);
        out.converged = narrow(a, b);
    } catch (const failed_solve&) {
        out.converged = false;
    }
    return out;
}

} // namespace ocpaudit::optimizer
