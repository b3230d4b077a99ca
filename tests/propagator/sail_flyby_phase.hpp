#pragma once
// A self-consistent planar sail phase for tests and benchmarks: the state and
// costate equations integrated with the steering law (Stevens 2002, eq. 3)
// from x0 = (1, 0, 0, 1) and the Earth-Mars flyby-like costates lambda0 =
// (-7.82786330, 0, -1.36336641, -13.2510927) over t in [0, 2.849] (canonical
// units), sampled at LGL times.

#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/propagator/integrator.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace ocpaudit::testing {

// NOTE: the minimum time of the case is 2.84937922, where lambda_u and
// lambda_v vanish together (transversality) and the steering law is singular:
// lambda_u changes sign about 6e-9 before it and alpha swings from ~0 to 0.8
// within ~1e-8. Ending the phase 3.8e-4 earlier keeps the control smooth on
// the whole phase, so interpolation and integration errors are what show.
inline constexpr double flyby_tf = 2.849;
inline constexpr std::array<double, 8> flyby_start{1.0, 0.0, 0.0, 1.0, -7.82786330, 0.0, -1.36336641, -13.2510927};
// NOTE: the reference trajectory is integrated two orders tighter than the
// re-propagations it is compared with, so its own error does not show.
inline constexpr double flyby_rel_tol = 1e-13;
inline constexpr double flyby_abs_tol = 1e-14;

/// The phase at @p nodes LGL times: states, costates and the law's controls.
inline phase make_sail_flyby_phase(const model& m, int nodes = 40)
{
    const rhs_function rhs = [&m](double, std::span<const double> y, std::span<double> dydt) {
        std::array<double, 1> u{};
        m.optimal_control(y.first(4), y.subspan(4, 4), u);
        m.dynamics(y.first(4), u, dydt.first(4));
        m.costate_dynamics(y.first(4), u, y.subspan(4, 4), dydt.subspan(4, 4));
    };
    integrator_settings s;
    s.kind = integrator_kind::odeint_rkf78;
    s.rel_tol = flyby_rel_tol;
    s.abs_tol = flyby_abs_tol;
    const Eigen::VectorXd t = lgl_times(nodes, 0.0, flyby_tf);
    const integration_result r = make_integrator(s)->integrate(rhs, flyby_start, std::span(t.data(), t.size()));
    if (!r.success) throw std::runtime_error("sail flyby reference: " + r.message);
    phase ph;
    ph.name = "earth-mars-flyby";
    ph.time = t;
    ph.states = r.y.leftCols(4);
    ph.costates = Eigen::MatrixXd(r.y.rightCols(4));
    ph.controls.resize(nodes, 1);
    for (int i = 0; i < nodes; ++i) {
        const std::array<double, 4> x{r.y(i, 0), r.y(i, 1), r.y(i, 2), r.y(i, 3)};
        const std::array<double, 4> l{r.y(i, 4), r.y(i, 5), r.y(i, 6), r.y(i, 7)};
        std::array<double, 1> u{};
        m.optimal_control(x, l, u);
        ph.controls(i, 0) = u[0];
    }
    return ph;
}

} // namespace ocpaudit::testing
