// Knot and swingby checks on multi-phase solutions made of Keplerian arcs
// (mission_solutions.hpp). The swingby is exact by construction: the departing
// V_inf is the arriving one rotated by a chosen turn angle delta, so |V_inf| is
// preserved and delta and r_p have exact expected values. Every corruption
// changes one thing and must fail exactly the check that looks at it.

#include "mission_solutions.hpp"
#include "ocpaudit/mission/mission_checks.hpp"
#include "ocpaudit/mission/swingby.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace ocpaudit {
namespace {

using test::a_mars;
using test::planar_sail;
using test::rotated;
using test::two_arc_swingby;

const double vu = units::vu_km_s();
/// Thesis Table 5's Mars V_inf, 2.53 km/s, in VU.
const double vinf_mars = 2.53 / vu;
/// Arriving outward (u > 0) and slower than Mars (v < v_mars): V_inf- direction (0.6, -0.8).
const Eigen::Vector2d vinf_minus = vinf_mars * Eigen::Vector2d(0.6, -0.8);
/// Mars' surface circular speed sqrt(mu / R), km/s (mu = 42828.37 km^3/s^2, R = 3396.19 km).
const double mars_surface_speed = std::sqrt(42828.37 / 3396.19);

/// The turn angle that gives periapsis @p rp (Mars radii) at 2.53 km/s: thesis eq. 18 solved for delta.
double turn_for(double rp)
{
    const double v = 2.53 / mars_surface_speed;
    return 2.0 * std::asin(1.0 / (v * v * rp + 1.0));
}

const check_result& find(const std::vector<check_result>& results, const std::string& name)
{
    for (const auto& r : results)
        if (r.name == name) return r;
    throw std::runtime_error("no check " + name);
}

std::set<std::string> with_status(const std::vector<check_result>& results, check_status status)
{
    std::set<std::string> out;
    for (const auto& r : results)
        if (r.status == status) out.insert(r.name);
    return out;
}

const std::set<std::string> swingby_names{"swingby:0:position", "swingby:0:time", "swingby:0:radius",
                                          "swingby:0:vinf", "swingby:0:periapsis"};

TEST(mission_checks, keplerian_arcs_are_keplerian)
{
    // Energy v^2 / 2 - 1 / r and angular momentum r v are constants of the arcs.
    const auto sol = two_arc_swingby(vinf_minus, rotated(vinf_minus, turn_for(1.27)));
    for (const auto& ph : sol.phases) {
        const auto energy = [&](Eigen::Index i) {
            const auto x = ph.states.row(i);
            return 0.5 * (x(2) * x(2) + x(3) * x(3)) - 1.0 / x(0);
        };
        const Eigen::Index last = ph.nodes() - 1;
        EXPECT_NEAR(energy(0), energy(last), 1e-11);
        EXPECT_NEAR(ph.states(0, 0) * ph.states(0, 3), ph.states(last, 0) * ph.states(last, 3), 1e-11);
    }
}

TEST(mission_checks, exact_swingby_passes_with_its_turn_angle_and_periapsis)
{
    const double delta = turn_for(1.27);
    const auto sol = two_arc_swingby(vinf_minus, rotated(vinf_minus, delta));
    const auto results = check_mission(sol, planar_sail(), default_mission_settings());
    ASSERT_EQ(results.size(), 5U) << "no launch limit: the five swingby checks only";
    EXPECT_EQ(with_status(results, check_status::pass), swingby_names);
    // Both sides are the same point, bit for bit, on Mars' orbit.
    EXPECT_EQ(find(results, "swingby:0:position").value, 0.0);
    EXPECT_EQ(find(results, "swingby:0:time").value, 0.0);
    EXPECT_EQ(find(results, "swingby:0:radius").value, 0.0);
    // A rotation keeps |V_inf| to rounding of a 0.085 VU vector.
    EXPECT_LT(find(results, "swingby:0:vinf").value, 1e-16);
    // r_p back to 1.27 through the vectors: the relative error of acos and the
    // rotation (1e-13) amplified by dr_p/ddelta (about 2 r_p), so 1e-11.
    EXPECT_NEAR(find(results, "swingby:0:periapsis").value, 1.27, 1e-11);

    const auto table = encounter_table(sol, planar_sail(), default_mission_settings());
    ASSERT_EQ(table.size(), 1U);
    EXPECT_EQ(table[0].body, "mars");
    EXPECT_EQ(table[0].knot, 0U);
    EXPECT_NEAR(table[0].vinf_km_s, 2.53, 1e-12);
    EXPECT_NEAR(table[0].vinf_minus_km_s, 2.53, 1e-12);
    EXPECT_NEAR(table[0].vinf_plus_km_s, 2.53, 1e-12);
    EXPECT_NEAR(table[0].periapsis_body_radii, 1.27, 1e-11);
    EXPECT_NEAR(table[0].turn_angle_deg, delta * 180.0 / units::pi, 1e-10);
    // Phase 0 lasts 4 TU: 4 / (2 pi) years = 12 * 4 / (2 pi) = 7.639 months.
    EXPECT_NEAR(table[0].time_to_body_months, 24.0 / units::pi, 1e-12);
    EXPECT_TRUE(table[0].detail.empty());
}

TEST(mission_checks, encounter_time_spans_the_segments_of_a_leg)
{
    // The 4 TU arrival arc split at t = 1.5 by a continuous knot: the leg still lasts
    // 4 TU (7.639 months), not its last segment's 2.5.
    auto sol = two_arc_swingby(vinf_minus, rotated(vinf_minus, turn_for(1.27)));
    const auto row = [](const phase& ph, Eigen::Index i) {
        return test::polar_state{ph.states(i, 0), ph.states(i, 1), ph.states(i, 2), ph.states(i, 3)};
    };
    const auto late = test::kepler_arc(row(sol.phases[0], sol.phases[0].nodes() - 1), test::t_knot, 2.5, true,
                                       test::arc_nodes);
    const auto early = test::kepler_arc(row(late, 0), 1.5, 1.5, true, test::arc_nodes);
    sol.phases = {early, late, sol.phases[1]};
    sol.knots.insert(sol.knots.begin(), knot{knot_kind::continuous, "", std::nullopt});
    const auto table = encounter_table(sol, planar_sail(), default_mission_settings());
    ASSERT_EQ(table.size(), 1U);
    EXPECT_EQ(table[0].knot, 1U);
    EXPECT_NEAR(table[0].time_to_body_months, 24.0 / units::pi, 1e-12);
    EXPECT_NEAR(table[0].vinf_km_s, 2.53, 1e-12);
}

TEST(mission_checks, a_recorded_delta_v_must_be_the_jump_of_the_knot_nodes)
{
    // docs/solution-format.md: delta_v = x(k+1, first) - x(k, last). An exact
    // swingby recording its own velocity jump passes swingby:0:delta_v; one that
    // records another jump (0.014 VU off in v, the size of the example)
    // fails it and nothing else, since the nodes themselves are a valid swingby.
    auto sol = two_arc_swingby(vinf_minus, rotated(vinf_minus, turn_for(1.27)));
    const Eigen::VectorXd jump =
        (sol.phases[1].states.row(0) - sol.phases[0].states.row(sol.phases[0].nodes() - 1)).transpose();
    sol.knots[0].delta_v = jump;
    auto results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(find(results, "swingby:0:delta_v").status, check_status::pass);
    EXPECT_EQ(find(results, "swingby:0:delta_v").value, 0.0);
    Eigen::VectorXd wrong = jump;
    wrong(3) += 1.4e-2;
    sol.knots[0].delta_v = wrong;
    results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(with_status(results, check_status::fail), (std::set<std::string>{"swingby:0:delta_v"}));
    const auto& r = find(results, "swingby:0:delta_v");
    EXPECT_NEAR(r.value, 1.4e-2, 1e-15);
    EXPECT_NE(r.detail.find("worst component v (VU)"), std::string::npos) << r.detail;
    // Without a delta_v there is nothing to contradict: no such check.
    sol.knots[0].delta_v.reset();
    for (const auto& c : check_mission(sol, planar_sail(), default_mission_settings()))
        EXPECT_NE(c.name, "swingby:0:delta_v");
}

TEST(mission_checks, unequal_vinf_fails_vinf_only)
{
    // |V_inf+| = 1.001 |V_inf-|: a powered swingby of 2.5 m/s (8.5e-5 VU).
    const auto sol = two_arc_swingby(vinf_minus, 1.001 * rotated(vinf_minus, turn_for(1.27)));
    const auto results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(with_status(results, check_status::fail), std::set<std::string>{"swingby:0:vinf"});
    EXPECT_NEAR(find(results, "swingby:0:vinf").value, 0.001 * vinf_mars, 1e-15);
}

TEST(mission_checks, turn_beyond_the_surface_fails_periapsis_only)
{
    // A turn that needs r_p = 0.5 Mars radii: inside the planet (default rp_min = 1).
    const auto sol = two_arc_swingby(vinf_minus, rotated(vinf_minus, turn_for(0.5)));
    const auto results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(with_status(results, check_status::fail), std::set<std::string>{"swingby:0:periapsis"});
    const auto& p = find(results, "swingby:0:periapsis");
    EXPECT_NEAR(p.value, 0.5, 1e-11);
    EXPECT_EQ(p.threshold, 1.0);
    EXPECT_EQ(p.unit, "body radii");
}

TEST(mission_checks, periapsis_against_mission_limits)
{
    auto settings = default_mission_settings();
    settings.periapsis["mars"] = periapsis_limits{1.5, 3.0};
    const auto status_for = [&](double rp) {
        const auto results = check_mission(two_arc_swingby(vinf_minus, rotated(vinf_minus, turn_for(rp))), planar_sail(), settings);
        EXPECT_EQ(with_status(results, check_status::fail).size(),
                  find(results, "swingby:0:periapsis").status == check_status::fail ? 1U : 0U);
        return find(results, "swingby:0:periapsis");
    };
    EXPECT_EQ(status_for(1.27).status, check_status::fail);
    EXPECT_EQ(status_for(1.27).threshold, 1.5);
    EXPECT_EQ(status_for(2.0).status, check_status::pass);
    EXPECT_EQ(status_for(5.0).status, check_status::fail);
    EXPECT_EQ(status_for(5.0).threshold, 3.0);
}

TEST(mission_checks, position_jump_fails_position_only)
{
    // Phase 1 rotated by 1e-4 rad (still a Keplerian arc: the problem is
    // rotation invariant): the chord 2 a sin(0.5e-4) = 1.524e-4 DU = 22 800 km.
    const double jump = 1e-4;
    const auto sol = two_arc_swingby(vinf_minus, rotated(vinf_minus, turn_for(1.27)), "mars", jump);
    const auto results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(with_status(results, check_status::fail), std::set<std::string>{"swingby:0:position"});
    EXPECT_NEAR(find(results, "swingby:0:position").value, 2.0 * a_mars * std::sin(jump / 2.0), 1e-15);
}

TEST(mission_checks, knot_sides_given_as_states_carry_the_suffix)
{
    // The unequal-V_inf swingby again, its two sides handed over as vectors (as
    // a chained propagation would): the same figures, names with ":propagated".
    const auto sol = two_arc_swingby(vinf_minus, 1.001 * rotated(vinf_minus, turn_for(1.27)));
    const Eigen::VectorXd minus = sol.phases[0].states.row(sol.phases[0].nodes() - 1).transpose();
    const Eigen::VectorXd plus = sol.phases[1].states.row(0).transpose();
    const auto results = check_knot_sides(planar_sail(), sol.knots[0], 0, minus, sol.phases[0].tf(), plus, sol.phases[1].t0(),
                                          default_mission_settings(), ":propagated");
    const auto reference = check_knot(sol, planar_sail(), 0, default_mission_settings());
    ASSERT_EQ(results.size(), reference.size());
    for (std::size_t i = 0; i < results.size(); ++i) {
        EXPECT_EQ(results[i].name, reference[i].name + ":propagated");
        EXPECT_EQ(results[i].status, reference[i].status) << results[i].name;
        EXPECT_EQ(results[i].value, reference[i].value) << results[i].name;
    }
    EXPECT_EQ(with_status(results, check_status::fail), std::set<std::string>{"swingby:0:vinf:propagated"});
    const auto short_state = check_knot_sides(planar_sail(), sol.knots[0], 0, minus.head(2), 0.0, plus, 0.0,
                                              default_mission_settings(), ":propagated");
    ASSERT_EQ(short_state.size(), 1U);
    EXPECT_EQ(short_state[0].status, check_status::inconclusive);
}

TEST(mission_checks, unknown_or_missing_body_is_inconclusive_with_the_reason)
{
    for (const char* body : {"venus", ""}) {
        const auto sol = two_arc_swingby(vinf_minus, rotated(vinf_minus, turn_for(1.27)), body);
        std::vector<check_result> results;
        ASSERT_NO_THROW(results = check_mission(sol, planar_sail(), default_mission_settings()));
        EXPECT_EQ(with_status(results, check_status::pass),
                  (std::set<std::string>{"swingby:0:position", "swingby:0:time"}));
        EXPECT_EQ(with_status(results, check_status::inconclusive),
                  (std::set<std::string>{"swingby:0:radius", "swingby:0:vinf", "swingby:0:periapsis"}));
        const auto& detail = find(results, "swingby:0:vinf").detail;
        EXPECT_NE(detail.find(*body ? "'venus' is not a body" : "names no @body"), std::string::npos) << detail;
        const auto table = encounter_table(sol, planar_sail(), default_mission_settings());
        ASSERT_EQ(table.size(), 1U);
        EXPECT_TRUE(std::isnan(table[0].periapsis_body_radii));
        EXPECT_FALSE(table[0].detail.empty());
    }
}

TEST(mission_checks, body_without_gravity_cannot_host_a_swingby)
{
    auto settings = default_mission_settings();
    settings.bodies["mars"].mu_km3_s2 = std::nan("");
    const auto results = check_mission(two_arc_swingby(vinf_minus, rotated(vinf_minus, turn_for(1.27))), planar_sail(), settings);
    EXPECT_EQ(find(results, "swingby:0:periapsis").status, check_status::inconclusive);
    EXPECT_NE(find(results, "swingby:0:periapsis").detail.find("no gravitational parameter"), std::string::npos);
}

/// Earth's circular orbit (r = 1, v = 1, theta = t) in two phases joined at t = pi.
solution circular_two_phase(knot_kind kind)
{
    auto sol = test::empty_solution("circular_two_phase");
    sol.phases.push_back(test::circular_arc(1.0, 0.0, 0.0, units::pi, 9));
    sol.phases.push_back(test::circular_arc(1.0, units::pi, units::pi, 2.0 * units::pi, 9));
    sol.knots.push_back(knot{kind, kind == knot_kind::stay ? "earth" : "", std::nullopt});
    return sol;
}

TEST(mission_checks, continuous_knot_requires_state_and_time)
{
    auto sol = circular_two_phase(knot_kind::continuous);
    auto results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(with_status(results, check_status::pass),
              (std::set<std::string>{"continuous:0:state", "continuous:0:time"}));
    // lgl_times puts both phases' end nodes at exactly pi; theta = pi on both sides.
    EXPECT_EQ(find(results, "continuous:0:state").value, 0.0);

    sol.phases[1].states(0, 3) += 1e-5; // 30 cm/s in v
    results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(with_status(results, check_status::fail), std::set<std::string>{"continuous:0:state"});
    EXPECT_NEAR(find(results, "continuous:0:state").value, 1e-5, 1e-16);

    sol = circular_two_phase(knot_kind::continuous);
    sol.phases[1].time(0) -= 1e-4;
    results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(with_status(results, check_status::fail), std::set<std::string>{"continuous:0:time"});
}

TEST(mission_checks, impulse_delta_v_must_be_the_jump)
{
    auto sol = two_arc_swingby(vinf_minus, 1.5 * rotated(vinf_minus, 0.3));
    sol.knots[0] = knot{knot_kind::impulse, "", std::nullopt};
    auto results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(find(results, "impulse:0:delta_v").status, check_status::skipped);
    EXPECT_EQ(with_status(results, check_status::pass),
              (std::set<std::string>{"impulse:0:position", "impulse:0:time"}));

    const Eigen::VectorXd jump = sol.phases[1].states.row(0) - sol.phases[0].states.row(sol.phases[0].nodes() - 1);
    sol.knots[0].delta_v = jump;
    results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(find(results, "impulse:0:delta_v").status, check_status::pass);
    EXPECT_EQ(find(results, "impulse:0:delta_v").value, 0.0);

    (*sol.knots[0].delta_v)(3) += 1e-4;
    results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(with_status(results, check_status::fail), std::set<std::string>{"impulse:0:delta_v"});
    EXPECT_NEAR(find(results, "impulse:0:delta_v").value, 1e-4, 1e-16);

    sol.knots[0].delta_v = Eigen::VectorXd::Zero(3);
    EXPECT_EQ(find(check_mission(sol, planar_sail(), default_mission_settings()), "impulse:0:delta_v").status, check_status::fail);
}

TEST(mission_checks, stay_requires_the_body_at_both_ends)
{
    // At Mars (a = 1.524) from t = 0 to 2, then again from t = 3 to 5: a stay of 1 TU.
    auto sol = test::empty_solution("stay");
    sol.phases.push_back(test::circular_arc(a_mars, 0.0, 0.0, 2.0, 5));
    sol.phases.push_back(test::circular_arc(a_mars, 1.0, 3.0, 5.0, 5));
    sol.knots.push_back(knot{knot_kind::stay, "mars", std::nullopt});
    auto results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(with_status(results, check_status::pass),
              (std::set<std::string>{"stay:0:arrival", "stay:0:departure", "stay:0:time"}));

    sol.phases[1].states(0, 0) = 1.53;
    results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(with_status(results, check_status::fail), std::set<std::string>{"stay:0:departure"});
    EXPECT_NEAR(find(results, "stay:0:departure").value, 0.006, 1e-15);

    sol.phases[1].states(0, 0) = a_mars;
    sol.phases[1].time(0) = 1.5; // starts before phase 0 ends at 2
    results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(with_status(results, check_status::fail), std::set<std::string>{"stay:0:time"});
    EXPECT_EQ(find(results, "stay:0:time").value, 0.5);

    sol.knots[0].body = "phobos";
    results = check_mission(sol, planar_sail(), default_mission_settings());
    EXPECT_EQ(find(results, "stay:0:arrival").status, check_status::inconclusive);
}

TEST(mission_checks, launch_delta_v_against_its_limit)
{
    // Leaves r = 1 with (u, v) = (0.05, 1.1): excess |(0.05, 0.1)| = sqrt(0.0125) VU = 3.33 km/s.
    auto sol = test::empty_solution("launch");
    sol.phases.push_back(test::kepler_arc({1.0, 0.0, 0.05, 1.1}, 0.0, 2.0, false, 6));
    const double expected_km_s = std::sqrt(0.0125) * vu;
    auto settings = default_mission_settings();
    EXPECT_TRUE(check_mission(sol, planar_sail(), settings).empty()) << "one phase and no limit: nothing to check";
    EXPECT_EQ(check_launch_delta_v(sol, planar_sail(), settings).status, check_status::skipped);

    settings.launch_delta_v_max_km_s = 4.0;
    auto results = check_mission(sol, planar_sail(), settings);
    ASSERT_EQ(results.size(), 1U);
    EXPECT_EQ(results[0].name, "launch_delta_v");
    EXPECT_EQ(results[0].status, check_status::pass);
    EXPECT_NEAR(results[0].value, expected_km_s, 1e-12);
    EXPECT_EQ(results[0].unit, "km/s");

    settings.launch_delta_v_max_km_s = 3.0;
    EXPECT_EQ(check_launch_delta_v(sol, planar_sail(), settings).status, check_status::fail);
    settings.launch_body = "venus";
    EXPECT_EQ(check_launch_delta_v(sol, planar_sail(), settings).status, check_status::inconclusive);
}

TEST(mission_checks, too_few_state_columns_is_inconclusive_except_for_continuous_knots)
{
    auto sol = circular_two_phase(knot_kind::stay);
    for (auto& ph : sol.phases) ph.states = ph.states.leftCols(3).eval();
    const auto results = check_mission(sol, planar_sail(), default_mission_settings());
    ASSERT_EQ(results.size(), 1U);
    EXPECT_EQ(results[0].name, "stay:0");
    EXPECT_EQ(results[0].status, check_status::inconclusive);
    EXPECT_NE(results[0].detail.find("3 state columns"), std::string::npos);
    EXPECT_THROW((void)check_knot(sol, planar_sail(), 1, default_mission_settings()), std::out_of_range);
    // A continuous knot compares whole states of any model.
    sol.knots[0] = knot{knot_kind::continuous, "", std::nullopt};
    EXPECT_EQ(with_status(check_mission(sol, planar_sail(), default_mission_settings()), check_status::pass),
              (std::set<std::string>{"continuous:0:state", "continuous:0:time"}));
}

} // namespace
} // namespace ocpaudit
