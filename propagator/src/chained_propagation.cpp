#include "ocpaudit/propagator/chained_propagation.hpp"

#include "control_interpolants.hpp"
#include "integration_support.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/units.hpp"

#include <boost/math/tools/minima.hpp>
#include <fmt/format.h>

#include <algorithm>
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

bool is_planar_polar(const model& m)
{
    const auto& n = m.state_names();
    return n.size() >= 4 && n[0] == "r" && n[1] == "theta" && n[2] == "u" && n[3] == "v";
}

void require_planar_polar(const model& m, const char* what)
{
    if (!is_planar_polar(m))
        throw_input_error(std::string(what) + ": model " + m.id(), "a state without r, theta, u, v first",
                          "the planar polar state [r, theta, u, v]");
}

void check_solution(const model& m, const solution& sol, std::size_t n_controls)
{
    if (sol.phases.empty()) throw_input_error(sol.source + ": phases", "none", "at least one phase");
    if (sol.knots.size() + 1 != sol.phases.size())
        throw_input_error(sol.source + ": knots", fmt::format("{}", sol.knots.size()),
                          fmt::format("{} (phases - 1)", sol.phases.size() - 1));
    if (n_controls != sol.phases.size())
        throw_input_error(sol.source + ": control interpolants", fmt::format("{}", n_controls),
                          fmt::format("{} (one per phase)", sol.phases.size()));
    for (std::size_t k = 0; k < sol.phases.size(); ++k) {
        const phase& ph = sol.phases[k];
        if (ph.nodes() < 2 || ph.states.rows() != ph.nodes() || ph.states.cols() != m.nx())
            throw_input_error(fmt::format("{}: /phases/{}/states", sol.source, k),
                              fmt::format("{} x {} with {} times", ph.states.rows(), ph.states.cols(), ph.nodes()),
                              fmt::format("N x {} with N >= 2 times", m.nx()));
    }
    for (std::size_t k = 0; k < sol.knots.size(); ++k)
        if (sol.knots[k].delta_v && sol.knots[k].delta_v->size() != m.nx())
            throw_input_error(fmt::format("{}: /knots/{}/delta_v", sol.source, k),
                              fmt::format("{} entries", sol.knots[k].delta_v->size()),
                              fmt::format("{} (nx)", m.nx()));
}

rhs_function phase_rhs(const model& m, const control_interpolant& u)
{
    const auto nu = static_cast<std::size_t>(m.nu());
    return [&m, &u, nu](double t, std::span<const double> x, std::span<double> dxdt) {
        std::array<double, detail::max_stack_components> control; // the first nu entries are written
        const std::span<double> control_view(control.data(), nu);
        u.evaluate(t, x, control_view);
        m.dynamics(x, control_view, dxdt);
    };
}

double body_orbit_radius(const chain_settings& chain, const knot& kn, double knot_radius)
{
    const auto it = chain.body_orbit_radius.find(kn.body);
    return it != chain.body_orbit_radius.end() ? it->second : knot_radius;
}

/// The physical_turn rule applied to @p x_minus: x_plus and its Jacobian.
struct turn {
    Eigen::VectorXd x_plus;
    Eigen::MatrixXd jacobian;
};

turn rotate_v_inf(const Eigen::VectorXd& x_minus, double v_body, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    const double du = x_minus(2), dv = x_minus(3) - v_body;
    turn out{x_minus, Eigen::MatrixXd::Identity(x_minus.size(), x_minus.size())};
    out.x_plus(2) = c * du - s * dv;
    out.x_plus(3) = v_body + s * du + c * dv;
    out.jacobian(2, 2) = c, out.jacobian(2, 3) = -s;
    out.jacobian(3, 2) = s, out.jacobian(3, 3) = c;
    return out;
}

knot_crossing cross_knot(const model& m, const solution& sol, std::size_t k, const Eigen::VectorXd& before,
                         const chain_settings& chain)
{
    const knot& kn = sol.knots[k];
    const phase& from = sol.phases[k];
    const phase& to = sol.phases[k + 1];
    const Eigen::VectorXd sol_last = from.states.row(from.nodes() - 1).transpose();
    const Eigen::VectorXd sol_next = to.states.row(0).transpose();
    const Eigen::Index nx = m.nx();

    knot_crossing out;
    out.kind = kn.kind;
    out.body = kn.body;
    out.state_before = before;
    out.time_gap = to.t0() - from.tf();
    out.applied = true;

    const bool physical = chain.jump == jump_mode::physical_turn;
    if (physical && kn.kind == knot_kind::swingby) {
        const double a = body_orbit_radius(chain, kn, sol_last(0));
        const double v_body = std::sqrt(chain.central_mu / a);
        // NOTE: the solution's own turn: the signed angle from its V_inf- to its
        // V_inf+, both relative to the body's velocity (0, v_body) in the local
        // polar frame (zero sphere of influence: the frame at the spacecraft).
        const double um = sol_last(2), vm = sol_last(3) - v_body;
        const double up = sol_next(2), vp = sol_next(3) - v_body;
        out.turn_angle = std::atan2(um * vp - vm * up, um * up + vm * vp);
        const turn prop = rotate_v_inf(before, v_body, out.turn_angle);
        const turn own = rotate_v_inf(sol_last, v_body, out.turn_angle);
        out.rule = "physical turn";
        out.state_after = prop.x_plus;
        out.jump_jacobian = prop.jacobian;
        out.jump_error = own.x_plus - sol_next;
        out.v_inf = std::hypot(before(2), before(3) - v_body);
        return out;
    }
    if (physical && kn.kind == knot_kind::stay) {
        const double a = body_orbit_radius(chain, kn, sol_last(0));
        const double n_body = std::sqrt(chain.central_mu / (a * a * a));
        Eigen::VectorXd body = before;
        body(0) = a;
        body(1) = sol_last(1) + n_body * out.time_gap;
        body(2) = 0.0;
        body(3) = std::sqrt(chain.central_mu / a);
        out.rule = "ride with body";
        out.state_after = body;
        out.jump_jacobian = Eigen::MatrixXd::Zero(nx, nx);
        for (Eigen::Index j = 4; j < nx; ++j) out.jump_jacobian(j, j) = 1.0; // components beyond the body's
        Eigen::VectorXd own = body;
        own.tail(nx - 4) = sol_last.tail(nx - 4);
        out.jump_error = own - sol_next;
        return out;
    }
    const Eigen::VectorXd delta = kn.delta_v ? *kn.delta_v : Eigen::VectorXd(sol_next - sol_last);
    out.rule = kn.delta_v ? "file delta_v" : "node difference";
    out.state_after = before + delta;
    out.jump_jacobian = Eigen::MatrixXd::Identity(nx, nx);
    out.jump_error = sol_last + delta - sol_next;
    return out;
}

knot_crossing unapplied_crossing(const knot& kn)
{
    knot_crossing out;
    out.kind = kn.kind;
    out.body = kn.body;
    out.rule = "not applied: phase failed";
    return out;
}

Eigen::Vector2d cartesian(double r, double theta) { return {r * std::cos(theta), r * std::sin(theta)}; }

} // namespace

const char* to_string(jump_mode mode)
{
    switch (mode) {
    case jump_mode::file_delta_v: return "file-delta-v";
    case jump_mode::physical_turn: return "physical-turn";
    }
    return "?";
}

std::optional<jump_mode> jump_mode_from_string(const std::string& text)
{
    for (const jump_mode m : {jump_mode::file_delta_v, jump_mode::physical_turn})
        if (text == to_string(m)) return m;
    return std::nullopt;
}

std::map<std::string, double> default_body_orbit_radii() { return {{"earth", 1.0}, {"mars", 1.524}}; }

std::map<std::string, double> default_body_radii_km() { return {{"earth", 6378.14}, {"mars", 3396.19}}; }

std::vector<double> knot_aware_max_steps(const phase& ph, bool knot_before, bool knot_after,
                                         const integrator_settings& settings, const chain_settings& chain)
{
    if (chain.knot_window < 0)
        throw std::invalid_argument(
            fmt::format("chain_settings.knot_window: found {}, expected >= 0 (0: no bound)", chain.knot_window));
    if (!(chain.knot_step_fraction > 0.0) || !std::isfinite(chain.knot_step_fraction))
        throw std::invalid_argument(fmt::format(
            "chain_settings.knot_step_fraction: found {}, expected a finite value > 0", chain.knot_step_fraction));
    const Eigen::Index intervals = std::max<Eigen::Index>(ph.nodes() - 1, 0);
    std::vector<double> out(static_cast<std::size_t>(intervals), settings.max_step);
    for (Eigen::Index i = 0; i < intervals; ++i) {
        const bool near = (knot_before && i < chain.knot_window) || (knot_after && i >= intervals - chain.knot_window);
        if (!near) continue;
        const double bound = (ph.time(i + 1) - ph.time(i)) / chain.knot_step_fraction;
        double& h = out[static_cast<std::size_t>(i)];
        h = h > 0.0 ? std::min(h, bound) : bound;
    }
    return out;
}

integration_result integrate_with_step_bounds(const rhs_function& rhs, std::span<const double> y0,
                                              std::span<const double> times, std::span<const double> max_steps,
                                              const integrator_settings& settings)
{
    if (times.size() < 2) return make_integrator(settings)->integrate(rhs, y0, times);
    integration_result out = detail::start_result(y0, times.size());
    if (max_steps.size() + 1 != times.size()) {
        detail::fail(out, 1, fmt::format("{} step bounds for {} output times, expected {}", max_steps.size(),
                                         times.size(), times.size() - 1));
        return out;
    }
    out.success = true;
    std::vector<double> start(y0.begin(), y0.end());
    std::size_t i = 0;
    while (i + 1 < times.size()) {
        std::size_t j = i + 1; // segment: intervals i .. j-1 share one bound
        while (j + 1 < times.size() && max_steps[j] == max_steps[i]) ++j;
        integrator_settings s = settings;
        s.max_step = max_steps[i];
        const integration_result seg = make_integrator(s)->integrate(rhs, start, times.subspan(i, j - i + 1));
        out.stats.steps += seg.stats.steps;
        out.stats.rhs_calls += seg.stats.rhs_calls;
        for (std::size_t row = 1; row < j - i + 1; ++row)
            out.y.row(static_cast<Eigen::Index>(i + row)) = seg.y.row(static_cast<Eigen::Index>(row));
        if (!seg.success) {
            // the segment's rows up to its failure stay; the rows after it are NaN
            detail::fail(out, j + 1,
                         fmt::format("nodes {} to {} (t = {:.17g} to {:.17g}): {}", i, j, times[i], times[j],
                                     seg.message));
            return out;
        }
        for (std::size_t c = 0; c < start.size(); ++c)
            start[c] = out.y(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(c));
        i = j;
    }
    return out;
}

chained_result propagate_chained(const model& m, const solution& sol,
                                 std::span<const control_interpolant* const> controls,
                                 const integrator_settings& settings, const chain_settings& chain)
{
    check_solution(m, sol, controls.size());
    if (chain.jump == jump_mode::physical_turn) require_planar_polar(m, "physical_turn jumps");
    const std::size_t n_phases = sol.phases.size();
    const Eigen::Index nx = m.nx();

    chained_result out;
    out.success = true;
    Eigen::VectorXd start = sol.phases[0].states.row(0).transpose();
    for (std::size_t k = 0; k < n_phases; ++k) {
        const phase& ph = sol.phases[k];
        phase_propagation prop;
        if (!out.success) {
            prop.message = "not propagated: an earlier phase failed";
            prop.states = Eigen::MatrixXd::Constant(ph.nodes(), nx, nan);
            out.phases.push_back(std::move(prop));
            if (k + 1 < n_phases) out.knots.push_back(unapplied_crossing(sol.knots[k]));
            continue;
        }
        const std::vector<double> steps = knot_aware_max_steps(ph, k > 0, k + 1 < n_phases, settings, chain);
        const rhs_function rhs = phase_rhs(m, *controls[k]);
        const std::vector<double> y0(start.data(), start.data() + nx);
        integration_result r = integrate_with_step_bounds(rhs, y0, std::span(ph.time.data(), ph.time.size()), steps,
                                                          settings);
        prop.success = r.success;
        prop.message = std::move(r.message);
        prop.states = std::move(r.y);
        prop.stats = r.stats;
        out.stats.steps += r.stats.steps;
        out.stats.rhs_calls += r.stats.rhs_calls;
        if (!prop.success) {
            out.success = false;
            out.message = fmt::format("phase {}: {}", k, prop.message);
        }
        if (k + 1 < n_phases) {
            if (prop.success) {
                out.knots.push_back(cross_knot(m, sol, k, prop.states.row(ph.nodes() - 1).transpose(), chain));
                start = out.knots.back().state_after;
            } else {
                out.knots.push_back(unapplied_crossing(sol.knots[k]));
            }
        }
        out.phases.push_back(std::move(prop));
    }
    return out;
}

chained_result propagate_chained(const model& m, const solution& sol, interpolant_kind kind,
                                 const integrator_settings& settings, const chain_settings& chain)
{
    const phase_interpolants u = make_phase_interpolants(kind, sol, m);
    return propagate_chained(m, sol, u.view, settings, chain);
}

phase_interpolants make_phase_interpolants(interpolant_kind kind, const solution& sol, const model& m)
{
    phase_interpolants out;
    for (const phase& ph : sol.phases) {
        out.owned.push_back(make_control_interpolant(kind, ph, m));
        out.view.push_back(out.owned.back().get());
    }
    return out;
}

std::vector<encounter_miss> encounter_misses(const model& m, const solution& sol,
                                             std::span<const control_interpolant* const> controls,
                                             const integrator_settings& settings, const chain_settings& chain,
                                             const chained_result& chained,
                                             const std::map<std::string, double>& body_radius_km)
{
    check_solution(m, sol, controls.size());
    require_planar_polar(m, "encounter misses");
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
        const auto radius = body_radius_km.find(miss.body);
        const auto in_radii = [&](double km) -> std::optional<double> {
            if (radius == body_radius_km.end()) return std::nullopt;
            return km / radius->second;
        };
        const Eigen::Vector2d target = cartesian(ph.states(n - 1, 0), ph.states(n - 1, 1));
        const phase_propagation& prop = chained.phases[k];
        if (!prop.success || !chained.knots[k].applied) {
            miss.message = "phase not propagated: " + prop.message;
            miss.distance_du = miss.distance_km = miss.closest_approach_time = miss.closest_approach_du =
                miss.closest_approach_km = nan;
            out.push_back(std::move(miss));
            continue;
        }
        const Eigen::VectorXd& arrived = chained.knots[k].state_before;
        miss.distance_du = (cartesian(arrived(0), arrived(1)) - target).norm();
        miss.distance_km = miss.distance_du * units::du_km;
        miss.distance_body_radii = in_radii(miss.distance_km);

        miss.window_start = ph.time(n - 2);
        miss.window_end = ph.tf() + (ph.tf() - ph.time(n - 2));
        integrator_settings s = settings;
        s.max_step = knot_aware_max_steps(ph, false, true, settings, chain).back();
        s.node_to_node = true;
        const auto integ = make_integrator(s);
        const rhs_function rhs = phase_rhs(m, *controls[k]);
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
            return (cartesian(y(row, 0), y(row, 1)) - target).squaredNorm();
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
