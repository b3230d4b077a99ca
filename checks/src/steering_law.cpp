#include "check_helpers.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/core/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

namespace ocpaudit {

using namespace detail;

namespace {
/// NOTE: agreement of f, and of its one-sided slopes in the control, at a control's two
/// bounds for it to count as one period (as the optimizer's periodic controls): f to
/// rounding (the sail: f = 0 edge-on at both, ~1e-17), the slopes over a step of 1e-6 of
/// the period to 1e-4 (they differ by O(step f''), ~1e-7 for the sail; f = u^2 on
/// [-1, 1], equal at its bounds but not periodic, gives slopes -2 and +2).
constexpr double periodic_value_tolerance = 1e-12;
constexpr double periodic_slope_step = 1e-6;
constexpr double periodic_slope_tolerance = 1e-4;

/// Whether control @p k of @p m spans one period at (x, u): f and its one-sided slopes
/// in u_k agree at the two bounds (scratch @p at, @p f0 .. @p f3 of nu and nx entries).
bool periodic_at(const model& m, std::span<const double> x, std::span<const double> u, int k,
                 std::span<const double> lower, std::span<const double> upper, std::vector<double>& at,
                 std::vector<std::vector<double>>& f)
{
    const double period = upper[k] - lower[k];
    if (!std::isfinite(period) || !(period > 0.0)) return false;
    const double h = periodic_slope_step * period;
    const double points[4] = {lower[k], lower[k] + h, upper[k], upper[k] - h};
    std::copy(u.begin(), u.end(), at.begin());
    for (int q = 0; q < 4; ++q) {
        at[static_cast<std::size_t>(k)] = points[q];
        m.dynamics(x, at, f[static_cast<std::size_t>(q)]);
    }
    double scale = 1.0;
    for (const double v : f[0]) scale = std::max(scale, std::abs(v));
    for (std::size_t j = 0; j < f[0].size(); ++j) {
        if (std::abs(f[0][j] - f[2][j]) > periodic_value_tolerance * scale) return false;
        const double slope_lo = (f[1][j] - f[0][j]) / h, slope_hi = (f[2][j] - f[3][j]) / h;
        if (std::abs(slope_lo - slope_hi) > periodic_slope_tolerance * scale) return false;
    }
    return true;
}
} // namespace

check_result check_steering_law(const solution& sol, const model& m, double threshold_deg)
{
    const char* name = "steering_law";
    const char* unit = "deg";
    if (int p = phase_without_costates(sol); p >= 0)
        return skipped(name, threshold_deg, unit, fmt::format("phase {} has no costates", p));
    const int nx = m.nx(), nu = m.nu();
    std::vector<double> law(nu), lower(nu), upper(nu), at(nu);
    std::vector<std::vector<double>> f(4, std::vector<double>(static_cast<std::size_t>(nx)));
    m.control_bounds(lower, upper);
    extreme worst(true);
    double sum_sq = 0.0;
    int count = 0, worst_component = 0;
    row_buffer x, u, l;
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        // NOTE: interior nodes only: at the ends transversality may zero the
        // costates that steer (a flyby's lambda_u(tf) = lambda_v(tf) = 0), where the law is undefined.
        for (Eigen::Index i = 1; i + 1 < ph.nodes(); ++i) {
            m.optimal_control(x.of(ph.states, i, nx), l.of(*ph.costates, i, nx), law);
            const auto ui = u.of(ph.controls, i, nu);
            const auto xi = x.of(ph.states, i, nx);
            for (int k = 0; k < nu; ++k) {
                // A control whose bounds span one period (f the same at both, as the sail's
                // cone angle: edge-on at -pi/2 and +pi/2 is one sail) is compared on the
                // circle: -pi/2 + e and +pi/2 - e are 2e apart, not pi - 2e.
                double d = std::abs(ui[k] - law[k]);
                const double period = upper[k] - lower[k];
                if (d > 0.5 * period && periodic_at(m, xi, ui, k, lower, upper, at, f)) d = period - d;
                const double diff = units::rad_to_deg(d);
                sum_sq += diff * diff;
                ++count;
                if (worst.take(diff, static_cast<int>(p), static_cast<int>(i))) worst_component = k;
            }
        }
    }
    if (count == 0) return skipped(name, threshold_deg, unit, "no interior nodes");
    return {name, judge_at_most(worst.value, threshold_deg), worst.value, threshold_deg, unit,
            fmt::format("phase {}, node {}, control {}", worst.phase, worst.node,
                        m.control_names().at(static_cast<std::size_t>(worst_component))),
            fmt::format("RMS {:.4g} deg over {} interior node controls", std::sqrt(sum_sq / count), count)};
}

} // namespace ocpaudit
