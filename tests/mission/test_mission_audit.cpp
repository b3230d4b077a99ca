// The multi-phase audit on circular orbits, where every figure is closed form:
// the chained propagation of a coast, and the cyclic-error table (thesis Table 6
// form) whose lead angle z = theta - theta_earth(t) has an exact value.

#include "mission_solutions.hpp"

#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/checks/audit.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/mission/mission_audit.hpp"

#include <gtest/gtest.h>

namespace ocpaudit {
namespace {

constexpr double two_pi = 2.0 * units::pi;

/// A circular orbit of radius a over [0, tf] as two phases joined by a continuous knot.
solution two_phase_circle(double a, double tf)
{
    solution sol = test::empty_solution("two_phase_circle");
    sol.phases.push_back(test::circular_arc(a, 0.0, 0.0, 0.5 * tf, 14));
    sol.phases.push_back(test::circular_arc(a, std::pow(a, -1.5) * 0.5 * tf, 0.5 * tf, tf, 14));
    sol.knots.push_back(knot{knot_kind::continuous, "", std::nullopt});
    return sol;
}

mission_audit audit_of(const solution& sol, bool cyclic)
{
    const auto m = make_model(sol.model, sol.parameters);
    mission_settings settings = default_mission_settings();
    settings.cyclic = cyclic;
    return run_mission_audit(sol, *m, integrator_settings{}, interpolant_kind::lagrange, settings,
                             audit_thresholds{}.feasibility);
}

const cyclic_row& row(const mission_audit& a, const std::string& name)
{
    for (const auto& r : a.cyclic)
        if (r.name == name) return r;
    throw std::runtime_error("no row " + name);
}

TEST(mission_audit, one_earth_period_on_earths_orbit_is_an_exact_cycle)
{
    const mission_audit a = audit_of(two_phase_circle(1.0, two_pi), true);
    ASSERT_EQ(a.chained.size(), 2u);
    for (const auto& c : a.chained) {
        EXPECT_TRUE(c.result.success) << c.message;
        EXPECT_LT(c.final_error, 1e-9) << "a circle re-propagated at rtol 1e-11";
    }
    ASSERT_EQ(a.cyclic.size(), 4u);
    EXPECT_NEAR(row(a, "r").error, 0.0, 1e-9);
    EXPECT_NEAR(row(a, "z").initial, 0.0, 0.0) << "the lead angle starts at the launch body";
    EXPECT_NEAR(row(a, "z").final_propagated, 0.0, 1e-7) << "the spacecraft co-moves with Earth";
    EXPECT_NEAR(row(a, "V").initial, units::vu_km_s(), 1e-12) << "circular speed 1 VU = 29.78 km/s";
    EXPECT_NEAR(row(a, "y").initial, 90.0, 1e-12) << "a circular velocity is horizontal";
    EXPECT_TRUE(std::isnan(row(a, "z").percent));
    EXPECT_NEAR(row(a, "V").percent, 0.0, 1e-7);
}

TEST(mission_audit, a_slower_orbit_falls_behind_earth_by_the_mean_motion_difference)
{
    // a = 1.2 over one Earth year: z_f = (n_sc - n_earth) 2 pi = (1.2^-1.5 - 1) 2 pi, wrapped to (-180, 180].
    const double a = 1.2, expected = units::rad_to_deg(std::remainder((std::pow(a, -1.5) - 1.0) * two_pi, two_pi));
    const mission_audit m = audit_of(two_phase_circle(a, two_pi), true);
    EXPECT_NEAR(row(m, "z").final_solution, expected, 1e-9);
    EXPECT_NEAR(row(m, "z").final_propagated, expected, 1e-6);
    EXPECT_NEAR(row(m, "r").percent, 0.0, 1e-7) << "r, V and y are those of the same circle";
}

TEST(mission_audit, cyclic_table_only_when_the_mission_is_a_cycler)
{
    EXPECT_TRUE(audit_of(two_phase_circle(1.0, two_pi), false).cyclic.empty());
}

TEST(restart_mode, steps_near_a_knot_follow_the_local_node_spacing)
{
    // Phase 0 of the exact swingby ends at the knot: its last 3 node intervals
    // are bounded by a quarter of their spacing (knot_aware_max_steps), so the
    // restart propagation takes more steps there than unbounded, with the same result.
    const Eigen::Vector2d vinf(0.05, -0.06);
    const solution sol = test::two_arc_swingby(vinf, test::rotated(vinf, 0.4));
    const auto m = make_model(sol.model, sol.parameters);
    const auto integ = make_integrator({.kind = integrator_kind::odeint_rkf78});
    const auto controls = make_control_interpolant(interpolant_kind::lagrange, sol.phases[0], *m);
    const std::vector<double> bounds = restart_step_bounds(sol, 0, integ->settings());
    ASSERT_EQ(bounds.size(), static_cast<std::size_t>(sol.phases[0].nodes() - 1));
    EXPECT_EQ(bounds.front(), 0.0) << "the phase's start is no knot";
    const double last_spacing = sol.phases[0].time(sol.phases[0].nodes() - 1) - sol.phases[0].time(sol.phases[0].nodes() - 2);
    EXPECT_DOUBLE_EQ(bounds.back(), last_spacing / 4.0);
    const propagation_record plain = propagate_record(*m, sol.phases[0], 0, *controls, *integ);
    const propagation_record bounded = propagate_record(*m, sol.phases[0], 0, *controls, *integ, bounds);
    EXPECT_GT(bounded.stats.steps, plain.stats.steps);
    EXPECT_LT(bounded.max_error.maxCoeff(), 1e-10) << "exact conic arcs, rtol 1e-11";
    solution single = sol;
    single.phases.resize(1);
    single.knots.clear();
    EXPECT_TRUE(restart_step_bounds(single, 0, integ->settings()).empty()) << "a single phase has no knot";
}

TEST(mission_audit, case_file_cyclic_flag_is_a_boolean)
{
    const std::string head = R"({"name": "c", "description": "cyclic flag", "model": {"id": "sail2d-polar", "parameters": {"beta": 0, "mu": 1}},
        "cost": "minimum-time", "bodies": [{"name": "earth", "a": 1}],
        "events": {"tolerance": 1e-6, "constraints": [{"name": "r", "expression": "r_0", "lower": 1, "upper": 1}]},
        "solutions": [{"file": "x.h5", "expected": {"verdict": "pass"}}], "mission": {"cyclic": )";
    EXPECT_TRUE(parse_case(head + "true}}", "c.json", ".").mission.cyclic);
    try {
        (void)parse_case(head + "1}}", "c.json", ".");
        FAIL() << "a number is not a flag";
    } catch (const input_error& e) {
        EXPECT_NE(std::string(e.what()).find("/mission/cyclic"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace ocpaudit
