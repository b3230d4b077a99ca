#pragma once
// Multi-phase solutions with exactly known knots, built from Keplerian arcs
// (sail2d-polar with beta = 0: the sail is off, so the arcs are conics).

#include "ocpaudit/core/body.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/core/units.hpp"

#include <Eigen/Core>
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace ocpaudit::test {

using polar_state = std::array<double, 4>; // r, theta, u, v

/// The model of these solutions: the planar sail with the sail off (Kepler).
inline const model& planar_sail()
{
    static const sail2d_polar m(0.0, 1.0);
    return m;
}

/// Two-body motion in polar coordinates, mu = 1 (thesis eq. 2 with beta = 0).
inline void kepler_rhs(const polar_state& x, polar_state& dx, double /*t*/)
{
    const double r = x[0], u = x[2], v = x[3];
    dx[0] = u;
    dx[1] = v / r;
    dx[2] = v * v / r - 1.0 / (r * r);
    dx[3] = -u * v / r;
}

/// NOTE: 1e-13 relative: far below every knot tolerance (1e-6), so the arcs
/// are Keplerian to well beyond what the tests resolve.
inline constexpr double arc_tolerance = 1e-13;

// NOTE: g++ 12 reports Boost.Odeint's std::array stepper buffers as maybe
// uninitialised when the stepper is copied; they are written before use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
/// A Keplerian phase through @p knot_state at time @p t_knot, lasting @p duration
/// before it (@p ends_at_knot) or after it, sampled at n LGL nodes. The knot
/// node is @p knot_state bit for bit (the integration starts there).
inline phase kepler_arc(const polar_state& knot_state, double t_knot, double duration, bool ends_at_knot, int n)
{
    namespace odeint = boost::numeric::odeint;
    phase ph;
    ph.time = ends_at_knot ? lgl_times(n, t_knot - duration, t_knot) : lgl_times(n, t_knot, t_knot + duration);
    std::vector<double> times(ph.time.data(), ph.time.data() + n);
    if (ends_at_knot) std::reverse(times.begin(), times.end());
    std::vector<polar_state> out;
    polar_state x = knot_state;
    odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<polar_state>> stepper(
        odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(arc_tolerance,
                                                                                                 arc_tolerance));
    const double dt = ends_at_knot ? -1e-3 : 1e-3;
    odeint::integrate_times(stepper, kepler_rhs, x, times.begin(), times.end(), dt,
                            [&](const polar_state& s, double) { out.push_back(s); });
    if (ends_at_knot) std::reverse(out.begin(), out.end());
    ph.states.resize(n, 4);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 4; ++j) ph.states(i, j) = out[i][j];
    ph.controls = Eigen::MatrixXd::Zero(n, 1);
    return ph;
}
#pragma GCC diagnostic pop

inline solution empty_solution(const char* source)
{
    solution sol;
    sol.source = source;
    sol.model = "sail2d-polar";
    sol.cost = cost_kind::minimum_time;
    sol.parameters = {{"beta", 0.0}, {"mu", 1.0}};
    return sol;
}

/// Mars of the tests: the core table's (thesis Table 1: a = 1.524 DU).
inline const double a_mars = builtin_body_named("mars").a;
/// The knot's angle, rad; any value (the problem is rotation invariant).
inline constexpr double knot_theta = 2.0;
/// Phase durations, TU: 4 TU = 7.64 months (about an Earth-Mars leg), 5 TU after.
inline constexpr double t_knot = 4.0;
inline constexpr double departure_duration = 5.0;
inline constexpr int arc_nodes = 12;

/// Two Keplerian arcs meeting at r = a_mars, theta = knot_theta, t = t_knot,
/// arriving with V_inf- and leaving with V_inf+ relative to Mars' circular
/// velocity (0, sqrt(1 / a_mars)); knot 0 is a swingby at @p body.
inline solution two_arc_swingby(const Eigen::Vector2d& vinf_minus, const Eigen::Vector2d& vinf_plus,
                                const char* body = "mars", double theta_jump = 0.0)
{
    const double vb = std::sqrt(1.0 / a_mars);
    const polar_state minus{a_mars, knot_theta, vinf_minus(0), vb + vinf_minus(1)};
    const polar_state plus{a_mars, knot_theta + theta_jump, vinf_plus(0), vb + vinf_plus(1)};
    auto sol = empty_solution("two_arc_swingby");
    sol.phases.push_back(kepler_arc(minus, t_knot, t_knot, true, arc_nodes));
    sol.phases.push_back(kepler_arc(plus, t_knot, departure_duration, false, arc_nodes));
    sol.knots.push_back(knot{knot_kind::swingby, body, std::nullopt});
    return sol;
}

inline Eigen::Vector2d rotated(const Eigen::Vector2d& v, double angle)
{
    return {std::cos(angle) * v(0) - std::sin(angle) * v(1), std::sin(angle) * v(0) + std::cos(angle) * v(1)};
}

/// A circular orbit of radius a (speed sqrt(1/a), angular rate a^-3/2), n nodes over [t0, t1].
inline phase circular_arc(double a, double theta0_at_t0, double t0, double t1, int n)
{
    phase ph;
    ph.time = lgl_times(n, t0, t1);
    ph.states.resize(n, 4);
    const double v = 1.0 / std::sqrt(a), w = v / a;
    for (int i = 0; i < n; ++i) ph.states.row(i) << a, theta0_at_t0 + w * (ph.time(i) - t0), 0.0, v;
    ph.controls = Eigen::MatrixXd::Zero(n, 1);
    return ph;
}

} // namespace ocpaudit::test
