#pragma once
// Test solutions with exactly known properties, built by integrating the
// Pontryagin system (states and costates with the steering law) at tight tolerance.

#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/propagator/integrator.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace ocpaudit::testing {

/// Initial costates and final time of the minimum-time Earth-Mars flyby,
/// beta = 0.17 (thesis III.D.1.a; ../shared/samples/flyby_sample.h5): H = 1 + lambda.f = 0.
inline constexpr std::array<double, 4> flyby_lambda0{-7.82786330, 0.0, -1.36336641, -13.2510927};
inline constexpr double flyby_tf = 2.84937922;

/// The flyby extremal sampled at n LGL nodes: states, steering-law controls,
/// costates and H. With lambda0 given to 9 digits, |H| ~ 1e-8 at the nodes.
inline solution flyby_extremal(int n)
{
    const sail2d_polar m(0.17, 1.0);
    solution sol;
    sol.source = "flyby_extremal";
    sol.model = sail2d_polar::model_id;
    sol.cost = cost_kind::minimum_time;
    sol.producer = "tests: indirect extremal";
    sol.parameters = {{"beta", 0.17}, {"mu", 1.0}};
    phase ph;
    ph.time = lgl_times(n, 0.0, flyby_tf);
    const auto integ = make_integrator({.kind = integrator_kind::odeint_rkf78, .rel_tol = 1e-13, .abs_tol = 1e-14});
    auto rhs = [&](double, std::span<const double> y, std::span<double> dy) {
        double u[1];
        m.optimal_control(y.subspan(0, 4), y.subspan(4, 4), u);
        m.dynamics(y.subspan(0, 4), u, dy.subspan(0, 4));
        m.costate_dynamics(y.subspan(0, 4), u, y.subspan(4, 4), dy.subspan(4, 4));
    };
    const std::array<double, 8> y0{1.0, 0.0, 0.0, 1.0, flyby_lambda0[0], flyby_lambda0[1], flyby_lambda0[2],
                                   flyby_lambda0[3]};
    const auto res = integ->integrate(rhs, y0, std::span<const double>(ph.time.data(), static_cast<std::size_t>(n)));
    if (!res.success) throw std::runtime_error("flyby_extremal: " + res.message);
    ph.states = res.y.leftCols(4);
    ph.costates = res.y.rightCols(4);
    ph.controls.resize(n, 1);
    ph.hamiltonian = Eigen::VectorXd(n);
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector4d x = ph.states.row(i).transpose(), l = ph.costates->row(i).transpose();
        double u[1];
        m.optimal_control(std::span<const double>(x.data(), 4), std::span<const double>(l.data(), 4), u);
        ph.controls(i, 0) = u[0];
        (*ph.hamiltonian)(i) = m.hamiltonian(std::span<const double>(x.data(), 4), u,
                                             std::span<const double>(l.data(), 4), 1.0);
    }
    sol.phases.push_back(std::move(ph));
    return sol;
}

/// A circular Keplerian orbit (beta = 0: the sail is off) of radius a over
/// [0, tf] at n LGL nodes, with no costates. Its node states are exact.
inline solution kepler_circular(int n, double a, double tf)
{
    solution sol;
    sol.source = "kepler_circular";
    sol.model = sail2d_polar::model_id;
    sol.cost = cost_kind::mayer;
    sol.parameters = {{"beta", 0.0}, {"mu", 1.0}};
    phase ph;
    ph.time = lgl_times(n, 0.0, tf);
    ph.states.resize(n, 4);
    const double v = 1.0 / std::sqrt(a), w = v / a;
    for (int i = 0; i < n; ++i) ph.states.row(i) << a, w * ph.time(i), 0.0, v;
    ph.controls = Eigen::MatrixXd::Constant(n, 1, 0.3);
    sol.phases.push_back(std::move(ph));
    return sol;
}

} // namespace ocpaudit::testing
