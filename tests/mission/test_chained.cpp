// Chained propagation across knots and the encounter miss, on multi-phase
// solutions built here (test_chained_solutions.hpp): re-propagating an exact
// swingby solution through the knot reproduces its nodes with either jump
// mode; a control perturbed on the last node interval before the knot moves
// the arrival by the double integral of the perturbing acceleration, and the
// closest approach agrees with the straight-line geometry and a brute-force
// search; a stay knot restarts from the body's state.

#include "test_chained_solutions.hpp"

#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/mission/encounter_misses.hpp"
#include "ocpaudit/mission/knot_jumps.hpp"
#include "ocpaudit/propagator/chained_propagation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace ocpaudit;
using namespace ocpaudit::testing;

// NOTE: the re-propagation runs at the audit's default rel_tol 1e-11 /
// abs_tol 1e-12 over ~4.3 TU and two phases; its measured worst node error
// is 4.5e-13 DU (printed), the nodes' own error (rel_tol 1e-13) smaller
// still. The tolerance is the integrator's own rel_tol times |x| ~ 1, 1e-11
// DU (1.5 km): 20x the measured figure, 1e6x below a 1e-5 DU miss.
constexpr double reproduce_tol = 1e-11;
// NOTE: rounding only: the turn angle is recovered by atan2 from velocities
// built by rotating with it exactly (|V_inf| ~ 0.3, components ~ 1).
constexpr double rounding_tol = 1e-13;
// NOTE: the physical rules' Jacobians are central differences of the rules
// (knot_jumps.hpp: step 1e-7 relative, error eps / step ~ 1e-9; measured 2.6e-10
// here), which a first-order attribution of a ~1e-6 miss cannot resolve.
constexpr double rule_jacobian_tol = 1e-9;

integrator_settings audit_settings()
{
    integrator_settings s;
    s.kind = integrator_kind::odeint_rkf78;
    return s; // defaults: rel 1e-11, abs 1e-12, node to node
}

double worst_node_error(const solution& sol, const chained_result& r)
{
    double worst = 0.0;
    for (std::size_t k = 0; k < sol.phases.size(); ++k)
        worst = std::max(worst, (r.phases[k].states - sol.phases[k].states).cwiseAbs().maxCoeff());
    return worst;
}

TEST(chained, exact_swingby_is_reproduced_with_file_delta_v_and_with_the_physical_turn)
{
    const sail2d_polar kepler(0.0, 1.0);
    const solution sol = make_kepler_swingby_solution(kepler);
    // the knot is on Mars' orbit: oracle Kepler's equation against the tight integration
    EXPECT_NEAR(sol.phases[0].states(first_arc_nodes - 1, 0), mars_a, 1e-11);

    for (const jump_mode mode : {jump_mode::file_delta_v, jump_mode::physical_turn}) {
        chain_settings chain;
        chain.rule = make_knot_rule(mode, kepler, sol, default_mission_settings());
        const chained_result r = propagate_chained(kepler, sol, interpolant_kind::lagrange, audit_settings(), chain);
        ASSERT_TRUE(r.success) << r.message;
        ASSERT_EQ(r.knots.size(), 1u);
        const double worst = worst_node_error(sol, r);
        std::printf("[chained] %s: worst node error %.3e DU, %ld steps\n", to_string(mode), worst, r.stats.steps);
        EXPECT_LT(worst, reproduce_tol) << to_string(mode);
        const knot_crossing& kc = r.knots[0];
        EXPECT_TRUE(kc.applied);
        EXPECT_LT(kc.jump_error.cwiseAbs().maxCoeff(), rounding_tol) << to_string(mode);
        if (mode == jump_mode::physical_turn) {
            EXPECT_EQ(kc.rule, "physical turn");
            EXPECT_NEAR(kc.turn_angle, swingby_turn, rounding_tol);
            const Eigen::RowVectorXd x = sol.phases[0].states.row(first_arc_nodes - 1);
            EXPECT_NEAR(kc.v_inf, std::hypot(x(2), x(3) - std::sqrt(1.0 / mars_a)), reproduce_tol);
            // velocity block is the rotation by the turn angle
            EXPECT_NEAR(kc.jump_jacobian(2, 2), std::cos(swingby_turn), rule_jacobian_tol);
            EXPECT_NEAR(kc.jump_jacobian(3, 2), std::sin(swingby_turn), rule_jacobian_tol);
            EXPECT_NEAR(kc.jump_jacobian(2, 3), -std::sin(swingby_turn), rule_jacobian_tol);
            EXPECT_NEAR(kc.jump_jacobian(3, 3), std::cos(swingby_turn), rule_jacobian_tol);
            EXPECT_TRUE(kc.jump_jacobian.topLeftCorner(2, 2).isIdentity(rule_jacobian_tol)) << "position unchanged";
        } else {
            EXPECT_EQ(kc.rule, "file delta_v");
            EXPECT_TRUE(kc.jump_jacobian.isIdentity());
        }
    }
}

TEST(chained, missing_delta_v_uses_the_node_difference)
{
    const sail2d_polar kepler(0.0, 1.0);
    solution sol = make_kepler_swingby_solution(kepler);
    sol.knots[0].delta_v.reset();
    const chained_result r = propagate_chained(kepler, sol, interpolant_kind::linear, audit_settings(), {});
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_EQ(r.knots[0].rule, "node difference");
    EXPECT_LT(worst_node_error(sol, r), reproduce_tol);
}

TEST(chained, non_physical_swingby_shows_as_the_jump_error_of_the_physical_turn)
{
    // |V_inf+| = 1.001 |V_inf-|: the rotation keeps |V_inf-|, so the jump error
    // is -0.001 |V_inf-| along V_inf+ / |V_inf+| (exact algebra), position zero.
    const sail2d_polar kepler(0.0, 1.0);
    constexpr double scale = 1.001;
    const solution sol = make_kepler_swingby_solution(kepler, scale);
    chain_settings chain;
    chain.rule = make_knot_rule(jump_mode::physical_turn, kepler, sol, default_mission_settings());
    const chained_result r = propagate_chained(kepler, sol, interpolant_kind::lagrange, audit_settings(), chain);
    ASSERT_TRUE(r.success) << r.message;
    const Eigen::RowVectorXd x = sol.phases[0].states.row(first_arc_nodes - 1);
    const Eigen::RowVectorXd y = sol.phases[1].states.row(0);
    const double v_body = std::sqrt(1.0 / mars_a);
    const double v_inf_minus = std::hypot(x(2), x(3) - v_body);
    const Eigen::Vector2d v_inf_plus(y(2), y(3) - v_body);
    const Eigen::Vector2d expected = -(scale - 1.0) * v_inf_minus * v_inf_plus.normalized();
    const knot_crossing& kc = r.knots[0];
    EXPECT_NEAR(kc.turn_angle, swingby_turn, rounding_tol);
    EXPECT_NEAR(kc.jump_error(0), 0.0, rounding_tol);
    EXPECT_NEAR(kc.jump_error(1), 0.0, rounding_tol);
    EXPECT_NEAR(kc.jump_error(2), expected(0), rounding_tol);
    EXPECT_NEAR(kc.jump_error(3), expected(1), rounding_tol);
    // file_delta_v follows the file and reproduces it; the physical turn does not
    const chained_result by_file = propagate_chained(kepler, sol, interpolant_kind::lagrange, audit_settings(), {});
    EXPECT_LT(worst_node_error(sol, by_file), reproduce_tol);
    EXPECT_GT(worst_node_error(sol, r), 100.0 * reproduce_tol);
}

// ---- encounter miss --------------------------------------------------------

constexpr double sail_beta = 0.05;
constexpr int sail_nodes = 16;
constexpr double sail_t_knot = 3.0;
constexpr double alpha_kick = 0.02; // rad, added to the control of phase 0's last node

solution make_sail_solution(const model& sail)
{
    solution sol;
    sol.source = "sail-swingby (test)";
    sol.model = sail.id();
    sol.parameters = {{"beta", sail_beta}, {"mu", 1.0}};
    const Eigen::VectorXd t0 = lgl_times(sail_nodes, 0.0, sail_t_knot);
    const auto zero = [](double) { return 0.0; };
    sol.phases.push_back(make_phase("out", t0, tight_states(sail, t0, {1.0, 0.0, 0.05, 1.1}, zero)));
    const Eigen::RowVectorXd last = sol.phases[0].states.row(sail_nodes - 1);
    const Eigen::VectorXd t1 = lgl_times(sail_nodes, sail_t_knot, sail_t_knot + 1.5);
    sol.phases.push_back(make_phase("back", t1, tight_states(sail, t1, {last(0), last(1), last(2), last(3)}, zero)));
    knot kn;
    kn.kind = knot_kind::swingby;
    kn.body = "mars";
    sol.knots.push_back(kn);
    return sol;
}

struct encounter_run {
    chained_result chained;
    std::vector<encounter_miss> misses;
};

encounter_run run_encounter(const model& m, const solution& sol)
{
    const phase_interpolants u = make_phase_interpolants(interpolant_kind::linear, sol, m);
    const chain_settings chain;
    encounter_run run;
    run.chained = propagate_chained(m, sol, u.view, audit_settings(), chain);
    run.misses = encounter_misses(m, sol, u.view, audit_settings(), chain, run.chained, default_mission_settings());
    return run;
}

TEST(encounter_miss, unperturbed_solution_meets_its_knot)
{
    const sail2d_polar sail(sail_beta, 1.0);
    const solution sol = make_sail_solution(sail);
    const encounter_run run = run_encounter(sail, sol);
    ASSERT_TRUE(run.chained.success) << run.chained.message;
    ASSERT_EQ(run.misses.size(), 1u);
    ASSERT_TRUE(run.misses[0].success) << run.misses[0].message;
    std::printf("[encounter] unperturbed: miss %.3e DU, closest %.3e DU at t_k %+.3e TU\n", run.misses[0].distance_du,
                run.misses[0].closest_approach_du, run.misses[0].closest_approach_time - run.misses[0].knot_time);
    EXPECT_LT(run.misses[0].distance_du, reproduce_tol);
    EXPECT_LE(run.misses[0].closest_approach_du, run.misses[0].distance_du + 1e-15);
}

TEST(encounter_miss, a_control_kick_before_the_knot_moves_the_encounter_consistently)
{
    const sail2d_polar sail(sail_beta, 1.0);
    solution sol = make_sail_solution(sail);
    sol.phases[0].controls(sail_nodes - 1, 0) += alpha_kick;
    const encounter_run run = run_encounter(sail, sol);
    ASSERT_TRUE(run.chained.success) << run.chained.message;
    const encounter_miss& miss = run.misses.at(0);
    ASSERT_TRUE(miss.success) << miss.message;

    const phase& ph = sol.phases[0];
    const double h = ph.time(sail_nodes - 1) - ph.time(sail_nodes - 2);
    const double r_k = ph.states(sail_nodes - 1, 0);
    // NOTE: with the linear interpolant the kick ramps alpha from 0 to
    // alpha_kick over the last interval only; at alpha = 0 the sail's
    // acceleration changes by beta/r^2 d(cos^2 sin)/dalpha = beta/r^2 per
    // radian, tangentially (d cos^3/dalpha = 0), so the arrival moves by
    // int_0^h (h - s) (beta/r^2) alpha_kick s/h ds = beta alpha_kick h^2 / (6 r^2).
    // Neglected: the gravity gradient over h (~h^2/r^3 ~ 1e-3 relative), the
    // frame's rotation over h (~(v h / r)^2 ~ 1e-3) and alpha_kick^2 terms
    // (1.5 alpha_kick^2 ~ 6e-4) and the Coriolis coupling of the tangential
    // into the radial motion over h (v h / r ~ 2 %, mostly across the miss, so
    // its effect on the length is smaller): measured 0.48 %, tolerance 1 %.
    const double predicted = sail_beta * alpha_kick * h * h / (6.0 * r_k * r_k);
    std::printf("[encounter] kicked: h %.4e TU, miss %.6e DU (first-order %.6e), %.1f km, %.2f Mars radii\n", h,
                miss.distance_du, predicted, miss.distance_km, miss.distance_body_radii.value_or(-1.0));
    EXPECT_NEAR(miss.distance_du, predicted, 0.01 * predicted);
    EXPECT_DOUBLE_EQ(miss.distance_km, miss.distance_du * units::du_km);
    ASSERT_TRUE(miss.distance_body_radii.has_value());
    EXPECT_DOUBLE_EQ(*miss.distance_body_radii, miss.distance_km / 3396.19);

    // Straight-line geometry: over the ~1e-7 TU the path needs to cover the
    // miss, it bends by |a| tau^2 / 2 ~ 1e-15 DU, so the closest approach is the
    // miss's component across the velocity, reached at t_k - (d . v) / |v|^2.
    const Eigen::VectorXd& x = run.chained.knots[0].state_before;
    const Eigen::Vector2d er(std::cos(x(1)), std::sin(x(1))), et(-std::sin(x(1)), std::cos(x(1)));
    const double theta_k = ph.states(sail_nodes - 1, 1);
    const Eigen::Vector2d target(r_k * std::cos(theta_k), r_k * std::sin(theta_k));
    const Eigen::Vector2d d = x(0) * er - target, v = x(2) * er + x(3) * et;
    const double along = d.dot(v) / v.squaredNorm();
    const double across = (d - along * v).norm();
    std::printf("[encounter] closest approach %.6e DU at t_k %+.6e TU; straight line %.6e DU at %+.6e TU\n",
                miss.closest_approach_du, miss.closest_approach_time - miss.knot_time, across, -along);
    // NOTE: the closest-approach figures carry the re-integration's noise
    // (rel_tol 1e-11 over one node interval; the unperturbed miss shows
    // ~2e-12 DU) and Brent's location error (sqrt(eps) of the 2.9e-3 TU
    // bracket: 4e-11 TU, i.e. (v dt)^2 / (2 d) ~ 1e-14 DU in distance).
    // Measured: 1e-14 DU and 9e-13 TU off the straight line.
    EXPECT_NEAR(miss.closest_approach_du, across, 1e-12);
    EXPECT_NEAR(miss.closest_approach_time - miss.knot_time, -along, 1e-10);
    EXPECT_LT(miss.closest_approach_du, miss.distance_du);
    EXPECT_GE(miss.closest_approach_time, miss.window_start);
    EXPECT_LE(miss.closest_approach_time, miss.window_end);
}

// ---- stay ------------------------------------------------------------------

TEST(chained, stay_knot_rides_with_the_body_over_the_gap)
{
    // Mars' own circular orbit, a stay of 0.7 TU, then the orbit again: the
    // body's angle advances by n gap with n = a^-1.5 (Kepler's third law).
    const sail2d_polar kepler(0.0, 1.0);
    const double v_body = std::sqrt(1.0 / mars_a), n_body = std::pow(mars_a, -1.5), gap = 0.7;
    solution sol;
    sol.source = "stay (test)";
    sol.model = kepler.id();
    const auto zero = [](double) { return 0.0; };
    const Eigen::VectorXd t0 = lgl_times(10, 0.0, 1.0);
    sol.phases.push_back(make_phase("at-mars-1", t0, tight_states(kepler, t0, {mars_a, 0.0, 0.0, v_body}, zero)));
    const double theta1 = sol.phases[0].states(9, 1) + n_body * gap;
    const Eigen::VectorXd t1 = lgl_times(10, 1.0 + gap, 2.0 + gap);
    sol.phases.push_back(make_phase("at-mars-2", t1, tight_states(kepler, t1, {mars_a, theta1, 0.0, v_body}, zero)));
    knot kn;
    kn.kind = knot_kind::stay;
    kn.body = "mars";
    sol.knots.push_back(kn);

    chain_settings chain;
    chain.rule = make_knot_rule(jump_mode::physical_turn, kepler, sol, default_mission_settings());
    const chained_result r = propagate_chained(kepler, sol, interpolant_kind::linear, audit_settings(), chain);
    ASSERT_TRUE(r.success) << r.message;
    const knot_crossing& kc = r.knots[0];
    EXPECT_EQ(kc.rule, "ride with body");
    EXPECT_DOUBLE_EQ(kc.time_gap, gap);
    EXPECT_LT(kc.jump_error.cwiseAbs().maxCoeff(), rounding_tol);
    EXPECT_TRUE(kc.jump_jacobian.isZero());
    EXPECT_LT(worst_node_error(sol, r), reproduce_tol);
    // the node difference (file_delta_v mode) spans the gap and reproduces it too
    const chained_result by_nodes = propagate_chained(kepler, sol, interpolant_kind::linear, audit_settings(), {});
    EXPECT_LT(worst_node_error(sol, by_nodes), reproduce_tol);
}

TEST(chained, a_failed_phase_ends_the_chain_as_a_value)
{
    // Radial fall from rest at r = 1 reaches the Sun after pi / (2 sqrt 2) =
    // 1.11 TU (free-fall time, mu = 1): a phase to 1.2 TU cannot be integrated.
    const sail2d_polar kepler(0.0, 1.0);
    solution sol = make_kepler_swingby_solution(kepler);
    const Eigen::VectorXd t0 = lgl_times(first_arc_nodes, 0.0, 1.2);
    sol.phases[0].time = t0;
    sol.phases[0].states.row(0) << 1.0, 0.0, 0.0, 0.0;
    const Eigen::VectorXd t1 = lgl_times(second_arc_nodes, 1.2, 1.2 + second_arc_duration);
    sol.phases[1].time = t1;
    const phase_interpolants u = make_phase_interpolants(interpolant_kind::linear, sol, kepler);
    const chained_result r = propagate_chained(kepler, sol, u.view, audit_settings(), {});
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.message.find("phase 0"), std::string::npos) << r.message;
    EXPECT_FALSE(r.phases[0].success);
    EXPECT_TRUE(std::isfinite(r.phases[0].states(1, 0))); // rows before the failure are kept
    EXPECT_TRUE(std::isnan(r.phases[0].states(first_arc_nodes - 1, 0)));
    EXPECT_FALSE(r.phases[1].success);
    EXPECT_TRUE(r.phases[1].states.array().isNaN().all());
    EXPECT_FALSE(r.knots[0].applied);
    const std::vector<encounter_miss> misses =
        encounter_misses(kepler, sol, u.view, audit_settings(), {}, r, default_mission_settings());
    ASSERT_EQ(misses.size(), 1u);
    EXPECT_FALSE(misses[0].success);
    EXPECT_TRUE(std::isnan(misses[0].distance_du));
}

TEST(chained, knot_window_bounds_the_step_by_the_local_spacing)
{
    const sail2d_polar kepler(0.0, 1.0);
    const solution sol = make_kepler_swingby_solution(kepler);
    chain_settings chain;
    chain.knot_window = 2;
    chain.knot_step_fraction = 5.0;
    integrator_settings s = audit_settings();
    s.max_step = 0.05;
    const phase& ph = sol.phases[0];
    const std::vector<double> steps = knot_aware_max_steps(ph, false, true, s, chain);
    ASSERT_EQ(steps.size(), static_cast<std::size_t>(first_arc_nodes - 1));
    for (std::size_t i = 0; i + 2 < steps.size(); ++i) EXPECT_EQ(steps[i], 0.05) << i;
    for (std::size_t i = steps.size() - 2; i < steps.size(); ++i)
        EXPECT_DOUBLE_EQ(steps[i], std::min(0.05, (ph.time(i + 1) - ph.time(i)) / 5.0)) << i;
    // the bounded chain takes more steps and still reproduces the solution
    const chained_result bounded = propagate_chained(kepler, sol, interpolant_kind::lagrange, audit_settings(), chain);
    chain.knot_window = 0;
    const chained_result free = propagate_chained(kepler, sol, interpolant_kind::lagrange, audit_settings(), chain);
    ASSERT_TRUE(bounded.success && free.success);
    std::printf("[chained] steps with knot window 2 / 5: %ld, without: %ld\n", bounded.stats.steps, free.stats.steps);
    EXPECT_GT(bounded.stats.steps, free.stats.steps);
    EXPECT_LT(worst_node_error(sol, bounded), reproduce_tol);
}

} // namespace
