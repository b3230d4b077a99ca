// State-transition matrices: Phi(t_f, t_0) against fourth-order central
// differences of the flow, det Phi = r0 / r(t) (Liouville in these
// coordinates, below), and the attribution of a chained final miss to an
// injected knot jump error, to first order.

#include "test_chained_solutions.hpp"

#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/mission/encounter_misses.hpp"
#include "ocpaudit/mission/knot_jumps.hpp"
#include "ocpaudit/propagator/chained_propagation.hpp"
#include "ocpaudit/propagator/state_transition.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace ocpaudit;
using namespace ocpaudit::testing;

constexpr double tight_rel_tol = 1e-13;
constexpr double tight_abs_tol = 1e-14;
// NOTE: fourth-order central differences of the flow, h = 1e-3, as in
// test_propagate.cpp's adjoint test over the same half of an e = 0.3 orbit:
// truncation h^4/30 |x^(5)| and integration noise 1.5 err/h (err ~1e-13 to
// 1e-12 at rel_tol 1e-13) are both <~ 1e-9 relative to the largest |Phi_ij|
// (~10 here); measured 3.7e-9 (Kepler) and 1.0e-9 (sail), tolerance 1e-8.
constexpr double fd_step = 1e-3;
constexpr double fd_tol = 1e-8;
// NOTE: det Phi carries the STM's integration error (rel_tol 1e-13 on
// entries up to ~10 in products of four): measured 2.8e-14 (Kepler) and
// 1.1e-14 (sail); 1e-12 bounds rel_tol x |Phi| with margin.
constexpr double det_tol = 1e-12;

integrator_settings tight()
{
    integrator_settings s;
    s.kind = integrator_kind::odeint_rkf78;
    s.rel_tol = tight_rel_tol;
    s.abs_tol = tight_abs_tol;
    return s;
}

/// Half an e = 0.3 orbit from periapsis, with alpha(t) = 0.6 sin t - 0.2 at 16 LGL nodes.
phase half_orbit_phase()
{
    constexpr int nodes = 16;
    const double e = 0.3, rp = 1.0 - e;
    phase ph;
    ph.time = lgl_times(nodes, 0.0, std::numbers::pi);
    ph.states = Eigen::MatrixXd::Zero(nodes, 4);
    ph.states.col(0).setConstant(rp); // only row 0 is read; r > 0 keeps every node in the model's domain
    ph.states.row(0) << rp, 0.0, 0.0, std::sqrt((1.0 + e) / rp);
    ph.controls.resize(nodes, 1);
    for (int i = 0; i < nodes; ++i) ph.controls(i, 0) = 0.6 * std::sin(ph.time(i)) - 0.2;
    return ph;
}

class stm : public ::testing::TestWithParam<double> {};

TEST_P(stm, matches_central_differences_of_the_flow_and_det_is_r0_over_r)
{
    const double beta = GetParam();
    const sail2d_polar m(beta, 1.0);
    const phase ph = half_orbit_phase();
    const auto u = make_control_interpolant(interpolant_kind::lagrange, ph, m);
    const phase_transition tr = propagate_with_stm(m, ph, *u, tight());
    ASSERT_TRUE(tr.success) << tr.message;
    ASSERT_EQ(tr.stm.size(), static_cast<std::size_t>(ph.nodes()));
    const Eigen::MatrixXd& phi = tr.stm.back();

    Eigen::MatrixXd fd(4, 4);
    const Eigen::VectorXd x0 = ph.states.row(0).transpose();
    for (int j = 0; j < 4; ++j) {
        std::array<Eigen::VectorXd, 4> end; // x0 + c h e_j for c = 2, 1, -1, -2
        const std::array<double, 4> c{2.0, 1.0, -1.0, -2.0};
        for (int q = 0; q < 4; ++q) {
            Eigen::VectorXd x = x0;
            x(j) += c[q] * fd_step;
            const phase_transition run = propagate_with_stm(m, ph, *u, tight(), x);
            ASSERT_TRUE(run.success) << run.message;
            end[q] = run.states.row(ph.nodes() - 1).transpose();
        }
        fd.col(j) = (-end[0] + 8.0 * end[1] - 8.0 * end[2] + end[3]) / (12.0 * fd_step);
    }
    const double scale = phi.cwiseAbs().maxCoeff();
    const double worst = (phi - fd).cwiseAbs().maxCoeff() / scale;
    std::printf("[stm] beta %.2f: max |Phi| %.3f, worst |Phi - FD| / max|Phi| %.3e\n", beta, scale, worst);
    EXPECT_LT(worst, fd_tol);

    // NOTE: Liouville in these coordinates. tr(df/dx) = d(u)/dr + d(v/r)/dtheta
    // + d(u')/du + d(v')/dv = -u/r for any beta and any alpha(t) (the sail
    // terms do not depend on the velocity), so by Abel-Jacobi
    // d ln det Phi / dt = -r'/r and det Phi(t, t0) = r0 / r(t). Equivalently:
    // (r, theta, p_r = u, p_theta = r v) are canonical for beta = 0 and the
    // change of variables has determinant r. Not 1.
    double worst_det = 0.0;
    for (Eigen::Index i = 0; i < ph.nodes(); ++i) {
        const double expected = tr.states(0, 0) / tr.states(i, 0);
        worst_det = std::max(worst_det, std::abs(tr.stm[static_cast<std::size_t>(i)].determinant() - expected));
    }
    std::printf("[stm] beta %.2f: worst |det Phi - r0/r| over the nodes %.3e (r0/rf = %.4f)\n", beta, worst_det,
                tr.states(0, 0) / tr.states(ph.nodes() - 1, 0));
    EXPECT_LT(worst_det, det_tol);
}

INSTANTIATE_TEST_SUITE_P(kepler_and_sail, stm, ::testing::Values(0.0, 0.17));

// ---- attribution -------------------------------------------------------------

// NOTE: the injected jump error, 1e-6 VU (30 m/s) on the radial velocity.
// Second-order terms are ~|d2x/dx0^2| eps^2 / (|Phi| eps) ~ 1e-5 relative at
// most for these arcs (Phi ~ 10, curvature of the flow ~ 1e2), and the
// phases' own errors (~1e-13) sit in both the prediction and the actual
// miss. Measured residual / |actual|: 4.4e-7 (injected 1e-6) and 1.1e-6
// (non-physical swingby, 7.7e-6 miss); tolerance 1e-5.
constexpr double injected = 1e-6;
constexpr double attribution_tol = 1e-5;

TEST(miss_attribution, predicts_an_injected_jump_error_to_first_order)
{
    const sail2d_polar kepler(0.0, 1.0);
    solution sol = make_kepler_swingby_solution(kepler);
    (*sol.knots[0].delta_v)(2) += injected;
    std::vector<std::unique_ptr<control_interpolant>> owned;
    std::vector<const control_interpolant*> view;
    for (const phase& ph : sol.phases) {
        owned.push_back(make_control_interpolant(interpolant_kind::lagrange, ph, kepler));
        view.push_back(owned.back().get());
    }
    const integrator_settings s; // audit defaults
    const chain_settings chain;
    const chained_result chained = propagate_chained(kepler, sol, view, s, chain);
    ASSERT_TRUE(chained.success) << chained.message;
    EXPECT_NEAR(chained.knots[0].jump_error(2), injected, 1e-15);
    const miss_attribution a = attribute_final_miss(kepler, sol, view, s, chain, chained);
    ASSERT_TRUE(a.success) << a.message;
    ASSERT_EQ(a.knot_contributions.size(), 1u);
    ASSERT_EQ(a.phase_contributions.size(), 2u);
    const double actual = a.actual.norm();
    const double residual = (a.predicted - a.actual).norm();
    std::printf("[attribution] |actual| %.6e, |predicted| %.6e, |knot part| %.6e, |phase parts| %.2e %.2e, "
                "residual %.2e\n",
                actual, a.predicted.norm(), a.knot_contributions[0].norm(), a.phase_contributions[0].norm(),
                a.phase_contributions[1].norm(), residual);
    // the knot contribution is Phi_1(t_f, t_k) times the injected error: column u of the STM
    EXPECT_LT((a.knot_contributions[0] - injected * a.phase_stm[1].col(2)).norm(), 1e-15 + 1e-12 * actual);
    // not trivially passed: the injected error shows at the end (measured 2.6x
    // its size), 1e6 above the phases' own re-propagation errors
    EXPECT_GT(actual, injected);
    EXPECT_LT(residual, attribution_tol * actual);
    // the phases' own errors are the re-propagation's, far below the injected effect
    EXPECT_LT(a.phase_contributions[0].norm() + a.phase_contributions[1].norm(), 1e-3 * actual);
}

TEST(miss_attribution, a_non_physical_swingby_is_attributed_to_its_knot)
{
    // physical_turn: the 1e-5 |V_inf| excess of the solution's V_inf+ is the
    // knot's jump error; the chain's miss is its image through Phi_1.
    const sail2d_polar kepler(0.0, 1.0);
    const solution sol = make_kepler_swingby_solution(kepler, 1.0 + 1e-5);
    std::vector<std::unique_ptr<control_interpolant>> owned;
    std::vector<const control_interpolant*> view;
    for (const phase& ph : sol.phases) {
        owned.push_back(make_control_interpolant(interpolant_kind::lagrange, ph, kepler));
        view.push_back(owned.back().get());
    }
    const integrator_settings s;
    chain_settings chain;
    chain.rule = make_knot_rule(jump_mode::physical_turn, kepler, sol, default_mission_settings());
    const chained_result chained = propagate_chained(kepler, sol, view, s, chain);
    ASSERT_TRUE(chained.success) << chained.message;
    const miss_attribution a = attribute_final_miss(kepler, sol, view, s, chain, chained);
    ASSERT_TRUE(a.success) << a.message;
    std::printf("[attribution] non-physical swingby: |actual| %.6e, residual %.2e\n", a.actual.norm(),
                (a.predicted - a.actual).norm());
    EXPECT_LT((a.predicted - a.actual).norm(), attribution_tol * a.actual.norm());
}

} // namespace
