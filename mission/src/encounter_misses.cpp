#include "ocpaudit/mission/encounter_misses.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/units.hpp"

#include <Eigen/Geometry>
#include <boost/math/tools/minima.hpp>
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace ocpaudit {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// NOTE: samples of the closest-approach window that bracket the minimum for
// Brent. The distance to a point along a near-Keplerian arc over two node
// intervals has one minimum; 64 samples bracket it even when the path is
// strongly curved, and cost one integration.
constexpr int closest_approach_samples = 64;
// NOTE: Brent's method locates a minimum to about sqrt(eps) of the window
// (boost's own ceiling: half the mantissa bits); the squared distance is
// flat there, so its value is exact to rounding.
constexpr int brent_bits = std::numeric_limits<double>::digits / 2;
constexpr std::uintmax_t brent_max_iterations = 200;

/// The Cartesian position of one state row of @p m.
template <class Row>
Eigen::Vector3d position_of(const model& m, const Row& row)
{
    return cartesian_of(m, Eigen::VectorXd(row.transpose())).position;
}

} // namespace

std::vector<encounter_miss> encounter_misses(const model& m, const solution& sol,
                                             std::span<const control_interpolant* const> controls,
                                             const integrator_settings& settings, const chain_settings& chain,
                                             const chained_result& chained, const mission_settings& settings_of_mission)
{
    if (!m.capabilities().geometry)
        throw std::logic_error(fmt::format("encounter_misses: model '{}' declares no geometry", m.id()));
    if (controls.size() != sol.phases.size() || sol.knots.size() + 1 != sol.phases.size())
        throw_input_error(sol.source + ": control interpolants",
                          fmt::format("{} for {} phases and {} knots", controls.size(), sol.phases.size(),
                                      sol.knots.size()),
                          "one per phase, phases - 1 knots");
    if (chained.phases.size() != sol.phases.size() || chained.knots.size() != sol.knots.size())
        throw_input_error(sol.source + ": chained propagation",
                          fmt::format("{} phases, {} knots", chained.phases.size(), chained.knots.size()),
                          fmt::format("{} phases, {} knots (the solution's)", sol.phases.size(), sol.knots.size()));
    const Eigen::Index nx = m.nx();
    std::vector<encounter_miss> out;
    for (std::size_t k = 0; k < sol.knots.size(); ++k) {
        const phase& ph = sol.phases[k];
        const Eigen::Index n = ph.nodes();
        encounter_miss miss;
        miss.knot = k;
        miss.body = sol.knots[k].body;
        miss.knot_time = ph.tf();
        const body* known = find_body(settings_of_mission, miss.body);
        const auto in_radii = [&](double km) -> std::optional<double> {
            if (!known || !std::isfinite(known->radius_km)) return std::nullopt;
            return km / known->radius_km;
        };
        const Eigen::Vector3d target = position_of(m, ph.states.row(n - 1));
        const phase_propagation& prop = chained.phases[k];
        if (!prop.success || !chained.knots[k].applied) {
            miss.message = "phase not propagated: " + prop.message;
            miss.distance_du = miss.distance_km = miss.closest_approach_time = miss.closest_approach_du =
                miss.closest_approach_km = nan;
            out.push_back(std::move(miss));
            continue;
        }
        const Eigen::VectorXd& arrived = chained.knots[k].state_before;
        miss.distance_du = (cartesian_of(m, arrived).position - target).norm();
        miss.distance_km = miss.distance_du * units::du_km;
        miss.distance_body_radii = in_radii(miss.distance_km);

        miss.window_start = ph.time(n - 2);
        miss.window_end = ph.tf() + (ph.tf() - ph.time(n - 2));
        integrator_settings s = settings;
        s.max_step = knot_aware_max_steps(ph, false, true, settings, chain).back();
        s.node_to_node = true;
        const auto integ = make_integrator(s);
        const rhs_function rhs = control_rhs(m, *controls[k]);
        std::vector<double> samples(closest_approach_samples + 1);
        for (int i = 0; i <= closest_approach_samples; ++i)
            samples[static_cast<std::size_t>(i)] =
                miss.window_start + (miss.window_end - miss.window_start) * i / closest_approach_samples;
        samples[closest_approach_samples / 2] = ph.tf();
        samples.back() = miss.window_end;
        std::vector<double> x0(static_cast<std::size_t>(nx));
        for (Eigen::Index j = 0; j < nx; ++j) x0[static_cast<std::size_t>(j)] = prop.states(n - 2, j);
        const integration_result dense = integ->integrate(rhs, x0, samples);
        if (!dense.success) {
            miss.message = "closest-approach re-integration: " + dense.message;
            miss.closest_approach_time = miss.closest_approach_du = miss.closest_approach_km = nan;
            out.push_back(std::move(miss));
            continue;
        }
        const auto d2_of_row = [&](const Eigen::MatrixXd& y, Eigen::Index row) {
            return (position_of(m, y.row(row)) - target).squaredNorm();
        };
        Eigen::Index best = 0;
        for (Eigen::Index i = 1; i < dense.y.rows(); ++i)
            if (d2_of_row(dense.y, i) < d2_of_row(dense.y, best)) best = i;
        const Eigen::Index lo = std::max<Eigen::Index>(best - 1, 0);
        const Eigen::Index hi = std::min<Eigen::Index>(best + 1, dense.y.rows() - 1);
        std::vector<double> x_lo(static_cast<std::size_t>(nx));
        for (Eigen::Index j = 0; j < nx; ++j) x_lo[static_cast<std::size_t>(j)] = dense.y(lo, j);
        const double t_lo = samples[static_cast<std::size_t>(lo)];
        std::string failure;
        const auto d2_at = [&](double t) {
            if (!(t > t_lo)) return d2_of_row(dense.y, lo);
            const std::array<double, 2> times{t_lo, t};
            const integration_result r = integ->integrate(rhs, x_lo, times);
            if (!r.success) {
                failure = r.message;
                return std::numeric_limits<double>::infinity();
            }
            return d2_of_row(r.y, 1);
        };
        // NOTE: Brent's tolerance is relative to the abscissa plus an absolute
        // floor of the same size, so it works on s in [0, 1] across the
        // bracket: the location is then exact to sqrt(eps) of the bracket
        // (~1e-10 TU), not of the time itself (~1e-8 TU at t ~ 3).
        const double span = samples[static_cast<std::size_t>(hi)] - t_lo;
        std::uintmax_t iterations = brent_max_iterations;
        const auto [s_ca, d2_ca] = boost::math::tools::brent_find_minima(
            [&](double s) { return d2_at(t_lo + s * span); }, 0.0, 1.0, brent_bits, iterations);
        const double t_ca = t_lo + s_ca * span;
        if (!failure.empty()) {
            miss.message = "closest-approach search: " + failure;
            miss.closest_approach_time = miss.closest_approach_du = miss.closest_approach_km = nan;
            out.push_back(std::move(miss));
            continue;
        }
        const double d2_sample = d2_of_row(dense.y, best);
        miss.closest_approach_time = d2_ca <= d2_sample ? t_ca : samples[static_cast<std::size_t>(best)];
        miss.closest_approach_du = std::sqrt(std::min(d2_ca, d2_sample));
        miss.closest_approach_km = miss.closest_approach_du * units::du_km;
        miss.closest_approach_body_radii = in_radii(miss.closest_approach_km);
        miss.success = true;
        out.push_back(std::move(miss));
    }
    return out;
}

} // namespace ocpaudit
