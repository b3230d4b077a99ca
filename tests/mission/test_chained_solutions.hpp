#pragma once
// Multi-phase solutions built in the tests, with nodes from a tight
// integration of the model (two orders below the re-propagations checked):
//  - two Keplerian arcs (beta = 0) joined at r = 1.524 AU by an exact
//    zero-sphere swingby of Mars: V_inf- = v - (0, sqrt(1/1.524)) rotated by
//    a chosen angle;
//  - a sail (beta > 0, alpha = 0) pair of phases joined by a swingby knot;
//  - a ride on Mars' circular orbit with a stay knot and a time gap.

#include "ocpaudit/core/body.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/propagator/integrator.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ocpaudit::testing {

inline const double mars_a = builtin_body_named("mars").a; // DU, the knot radius (thesis Table 1)
inline constexpr double node_rel_tol = 1e-13;     // the nodes' own integration
inline constexpr double node_abs_tol = 1e-14;

/// Perihelion speed at r = 1 of the first arc: p = 1.15^2, e = p - 1 = 0.3225,
/// aphelion p / (1 - e) = 1.952 > 1.524, so the arc crosses Mars' orbit outbound.
inline constexpr double arc_v0 = 1.15;

/// Time from perihelion to r = 1.524 on the arc (Kepler's equation, mu = 1).
inline double time_to_mars_orbit()
{
    const double p = arc_v0 * arc_v0, e = p - 1.0, a = p / (1.0 - e * e);
    const double f = std::acos((p / mars_a - 1.0) / e);
    const double ecc = 2.0 * std::atan(std::sqrt((1.0 - e) / (1.0 + e)) * std::tan(0.5 * f));
    return (ecc - e * std::sin(ecc)) * std::pow(a, 1.5);
}

/// The states of x' = f(x, u(t)) with the phase's controls (held as given at
/// each time by @p alpha) at @p times, integrated tightly from @p x0.
template <class Control>
Eigen::MatrixXd tight_states(const model& m, const Eigen::VectorXd& times, const std::array<double, 4>& x0,
                             Control alpha)
{
    const rhs_function rhs = [&m, &alpha](double t, std::span<const double> x, std::span<double> dxdt) {
        const std::array<double, 1> u{alpha(t)};
        m.dynamics(x, u, dxdt);
    };
    integrator_settings s;
    s.kind = integrator_kind::odeint_rkf78;
    s.rel_tol = node_rel_tol;
    s.abs_tol = node_abs_tol;
    const integration_result r = make_integrator(s)->integrate(rhs, x0, std::span(times.data(), times.size()));
    if (!r.success) throw std::runtime_error("tight node integration: " + r.message);
    return r.y;
}

inline phase make_phase(const std::string& name, const Eigen::VectorXd& times, Eigen::MatrixXd states,
                        double alpha = 0.0)
{
    phase ph;
    ph.name = name;
    ph.time = times;
    ph.states = std::move(states);
    ph.controls = Eigen::MatrixXd::Constant(times.size(), 1, alpha);
    return ph;
}

/// x with its velocity relative to (0, v_body) rotated by @p angle.
inline std::array<double, 4> turned(const Eigen::RowVectorXd& x, double v_body, double angle, double scale = 1.0)
{
    const double du = x(2), dv = x(3) - v_body, c = std::cos(angle), s = std::sin(angle);
    return {x(0), x(1), scale * (c * du - s * dv), v_body + scale * (s * du + c * dv)};
}

inline constexpr double swingby_turn = 0.4;     // rad, the chosen turn angle
inline constexpr double second_arc_duration = 2.5; // TU
inline constexpr int first_arc_nodes = 20;
inline constexpr int second_arc_nodes = 24;

/// Two Keplerian arcs (beta = 0 model) and an exact Mars swingby between them.
/// @p v_inf_scale != 1 makes the swingby non-physical (|V_inf+| = scale |V_inf-|).
inline solution make_kepler_swingby_solution(const model& kepler, double v_inf_scale = 1.0)
{
    solution sol;
    sol.source = "kepler-swingby (test)";
    sol.model = kepler.id();
    sol.parameters = {{"beta", 0.0}, {"mu", 1.0}};
    const double t_knot = time_to_mars_orbit();
    const Eigen::VectorXd t0 = lgl_times(first_arc_nodes, 0.0, t_knot);
    sol.phases.push_back(make_phase("earth-mars", t0, tight_states(kepler, t0, {1.0, 0.0, 0.0, arc_v0},
                                                                     [](double) { return 0.0; })));
    const Eigen::RowVectorXd last = sol.phases[0].states.row(first_arc_nodes - 1);
    const std::array<double, 4> after = turned(last, std::sqrt(1.0 / mars_a), swingby_turn, v_inf_scale);
    const Eigen::VectorXd t1 = lgl_times(second_arc_nodes, t_knot, t_knot + second_arc_duration);
    sol.phases.push_back(make_phase("mars-out", t1, tight_states(kepler, t1, after, [](double) { return 0.0; })));
    knot kn;
    kn.kind = knot_kind::swingby;
    kn.body = "mars";
    kn.delta_v = Eigen::VectorXd(sol.phases[1].states.row(0) - last);
    sol.knots.push_back(kn);
    return sol;
}

} // namespace ocpaudit::testing
