// Multi-phase case files: per-phase event variables, the cyclic and phasing
// conditions as event constraints (check_case), and the /mission section as
// the settings of the mission checks. Cases are parsed from JSON text.

#include "mission_solutions.hpp"
#include "ocpaudit/cases/check_event_constraints.hpp"
#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/mission/mission_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace ocpaudit {
namespace {

using test::planar_sail;

const check_result& find(const std::vector<check_result>& results, const std::string& name)
{
    for (const auto& r : results)
        if (r.name == name) return r;
    throw std::runtime_error("no check " + name);
}

/// A two-phase Earth-orbit case: the cyclic condition cos(theta_f - theta_0) = 1,
/// Earth phasing theta_f - theta_0 = n_earth (t_f - t_0), and per-phase links.
std::string cycler_case(const std::string& mission = "")
{
    return R"json({
  "name": "cycler",
  "description": "two-phase test case",
  "model": {"id": "sail2d-polar", "parameters": {"beta": 0.0, "mu": 1.0}},
  "cost": "minimum-time",
  "phases": 2,
  "bodies": [{"name": "earth"}, {"name": "mars"}],)json" +
           mission + R"json(
  "events": {"tolerance": 1e-6, "constraints": [
    {"name": "cyclic", "expression": "cos(theta_f - theta_0)", "lower": 1, "upper": 1, "on": "solution"},
    {"name": "phasing", "expression": "theta_f - theta_0 - n_earth * (t_f - t_0)", "lower": 0, "upper": 0,
     "on": "solution"},
    {"name": "knot_time", "expression": "t_0_p1 - t_f_p0", "lower": 0, "upper": 0, "on": "solution"},
    {"name": "knot_r", "expression": "r_0_p1 - r_f_p0", "lower": 0, "upper": 0, "on": "solution"}
  ]},
  "solutions": [{"file": "x.h5", "expected": {"verdict": "pass"}}]
})json";
}

/// Earth's circular orbit r = 1 (theta = t, n_earth = 1), phases [0, T/2], [T/2, T].
solution earth_orbit(double total)
{
    auto sol = test::empty_solution("earth_orbit");
    sol.phases.push_back(test::circular_arc(1.0, 0.0, 0.0, total / 2.0, 7));
    sol.phases.push_back(test::circular_arc(1.0, total / 2.0, total / 2.0, total, 7));
    sol.knots.push_back(knot{knot_kind::continuous, "", std::nullopt});
    return sol;
}

TEST(mission_case, closed_orbit_meets_the_cyclic_condition)
{
    // One period, 2 pi TU: theta_f - theta_0 = 2 pi, cos = 1 to rounding.
    const auto c = parse_case(cycler_case(), "cycler.json", "/cases/cycler");
    const auto results = check_case(c, earth_orbit(2.0 * units::pi), std::nullopt);
    for (const auto& r : results) EXPECT_EQ(r.status, check_status::pass) << r.name << ": " << r.detail;
    EXPECT_EQ(find(results, "event:knot_time").value, 0.0);
}

TEST(mission_case, broken_cyclic_condition_fails_its_event)
{
    // 0.1 TU short of a period: the lead angle is 2 pi - 0.1, so the violation is
    // 1 - cos(0.1) = 4.9958e-3. Phasing with Earth and the knots still hold.
    const auto c = parse_case(cycler_case(), "cycler.json", "/cases/cycler");
    const auto results = check_case(c, earth_orbit(2.0 * units::pi - 0.1), std::nullopt);
    EXPECT_EQ(find(results, "event:cyclic").status, check_status::fail);
    EXPECT_NEAR(find(results, "event:cyclic").value, 1.0 - std::cos(0.1), 1e-15);
    EXPECT_EQ(find(results, "event:phasing").status, check_status::pass);
    EXPECT_EQ(find(results, "event:knot_time").status, check_status::pass);
    EXPECT_EQ(find(results, "case_parameters").status, check_status::pass);
    // NOTE: the cosine is quadratic in the lead-angle error e (1 - cos e = e^2 / 2),
    // so at tolerance 1e-6 it misses errors below 1.4e-3 rad; a sine or a
    // wrapped difference is the sharper constraint.
    const auto small = check_case(c, earth_orbit(2.0 * units::pi - 1e-3), std::nullopt);
    EXPECT_EQ(find(small, "event:cyclic").status, check_status::pass);
}

TEST(mission_case, off_phase_with_earth_fails_phasing)
{
    // The spacecraft 1e-3 rad ahead at the end: phasing fails by 1e-3.
    const auto c = parse_case(cycler_case(), "cycler.json", "/cases/cycler");
    auto sol = earth_orbit(2.0 * units::pi);
    sol.phases[1].states(sol.phases[1].nodes() - 1, 1) += 1e-3;
    const auto results = check_case(c, sol, std::nullopt);
    EXPECT_EQ(find(results, "event:phasing").status, check_status::fail);
    EXPECT_NEAR(find(results, "event:phasing").value, 1e-3, 1e-12);
}

TEST(mission_case, phase_count_differs_from_the_case)
{
    const auto c = parse_case(cycler_case(), "cycler.json", "/cases/cycler");
    auto sol = earth_orbit(2.0 * units::pi);
    sol.phases.pop_back();
    sol.knots.clear();
    const auto results = check_case(c, sol, std::nullopt);
    EXPECT_EQ(find(results, "case_parameters").status, check_status::fail);
    EXPECT_NE(find(results, "case_parameters").detail.find("1 phases, the case has 2"), std::string::npos);
    // t_0_p1 does not exist in a one-phase solution: NaN, so inconclusive.
    EXPECT_EQ(find(results, "event:knot_time").status, check_status::inconclusive);
}

TEST(mission_case, mission_section_sets_the_periapsis_limits)
{
    const auto c = parse_case(cycler_case(R"(
  "mission": {"periapsis": {"mars": {"rp_min": 1.5, "rp_max": 3.0}}, "launch_delta_v_max_km_s": 4.0,
              "note": "test limits"},)"),
                              "cycler.json", "/cases/cycler");
    ASSERT_TRUE(c.has_mission_section);
    // The same exact swingby as test_mission_checks: r_p = 1.27 Mars radii < 1.5.
    const double v = 2.53 / std::sqrt(42828.37 / 3396.19);
    const double delta = 2.0 * std::asin(1.0 / (v * v * 1.27 + 1.0));
    const Eigen::Vector2d vinf_minus = 2.53 / units::vu_km_s() * Eigen::Vector2d(0.6, -0.8);
    const auto sol = test::two_arc_swingby(vinf_minus, test::rotated(vinf_minus, delta));
    const auto results = check_mission(sol, planar_sail(), c.mission);
    EXPECT_EQ(find(results, "swingby:0:periapsis").status, check_status::fail);
    EXPECT_EQ(find(results, "swingby:0:periapsis").threshold, 1.5);
    EXPECT_EQ(find(results, "swingby:0:vinf").status, check_status::pass);
    // The launch check runs because the section sets a limit.
    EXPECT_EQ(find(results, "launch_delta_v").name, "launch_delta_v");
}

} // namespace
} // namespace ocpaudit
