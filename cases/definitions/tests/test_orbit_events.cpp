// Case events over the bodies' orbits (Stevens 2002, chapter IV, Table 9):
// bodies declared elliptic take the core table's elements; events call the
// orbit functions B_x(nu) ... B_anomaly(nu0, dt), read the sail's ecliptic
// Cartesian endpoints and the solution's named free scalars
// (/static_parameters). Oracles: core/orbit.hpp's functions themselves, the
// polar geometry x = r cos theta, and bad input refused naming the piece.

#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/core/body.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/orbit.hpp"
#include "test_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

namespace ocpaudit {
namespace {

using test::three_node_solution;

constexpr double deg = 3.14159265358979323846 / 180.0;

std::string constraint(const std::string& name, const std::string& expr)
{
    return fmt::format(R"({{"name": "{}", "expression": "{}", "lower": 0, "upper": 0, "on": "both"}})", name, expr);
}

/// A case with elliptic Mars (the table's elements) and circular Earth.
std::string orbit_case(const std::string& constraints, const std::string& mars = R"({"name": "mars", "orbit": "elliptic"})",
                       const std::string& extra = "")
{
    return R"({
  "name": "hand", "description": "hand-built",
  "model": {"id": "sail2d-polar", "parameters": {"beta": 0.17, "mu": 1.0}},
  "cost": "minimum-time",
  "bodies": [{"name": "earth"}, )" + mars + R"(],)" + extra + R"(
  "events": {"tolerance": 1e-6, "constraints": [)" + constraints + R"(]},
  "solutions": [{"file": "x.h5", "expected": {"verdict": "pass"}}]
})";
}

std::string error_of(const std::string& text)
{
    try {
        (void)parse_case(text, "hand.json", "/cases/hand");
    } catch (const input_error& e) {
        return e.what();
    }
    return "no input_error";
}

std::vector<double> evaluate(const case_definition& c, const solution& sol)
{
    return c.program->evaluate(c.program->variables().bind(sol));
}

TEST(orbit_events, an_elliptic_body_takes_the_table_elements_and_a_circular_one_none)
{
    const auto c = parse_case(orbit_case(constraint("c", "r_f")), "hand.json", "/cases/hand");
    const body& table = builtin_body_named("mars");
    const body& mars = c.mission.bodies.at("mars");
    EXPECT_EQ(mars.e, table.e);
    EXPECT_EQ(mars.inclination, table.inclination);
    EXPECT_EQ(mars.raan, table.raan);
    EXPECT_EQ(mars.arg_periapsis, table.arg_periapsis);
    const body& earth = c.mission.bodies.at("earth");
    EXPECT_EQ(earth.e, 0.0) << "circular unless declared elliptic";
    EXPECT_EQ(earth.inclination, 0.0);
    EXPECT_EQ(earth.arg_periapsis, 0.0);
}

TEST(orbit_events, element_members_override_the_table)
{
    const auto c = parse_case(
        orbit_case(constraint("c", "r_f"),
                   R"({"name": "mars", "orbit": "elliptic", "e": 0.0935, "inclination_deg": 0, "arg_periapsis_deg": 0, "raan_deg": 0})"),
        "hand.json", "/cases/hand");
    const body& mars = c.mission.bodies.at("mars");
    EXPECT_EQ(mars.e, 0.0935);
    EXPECT_EQ(mars.inclination, 0.0);
    EXPECT_EQ(mars.arg_periapsis, 0.0);
    const auto custom = parse_case(
        orbit_case(constraint("c", "r_f"), R"({"name": "mars", "orbit": "elliptic", "inclination_deg": 10})"),
        "hand.json", "/cases/hand");
    EXPECT_DOUBLE_EQ(custom.mission.bodies.at("mars").inclination, 10.0 * deg);
    EXPECT_EQ(custom.mission.bodies.at("mars").e, builtin_body_named("mars").e) << "the others stay the table's";
}

TEST(orbit_events, body_functions_are_the_orbit_state_and_keplers_equation)
{
    const double nu = 0.7;
    const auto c = parse_case(orbit_case(constraint("x", "mars_x(0.7)") + "," + constraint("y", "mars_y(0.7)") + "," +
                                         constraint("z", "mars_z(0.7)") + "," + constraint("vx", "mars_vx(0.7)") + "," +
                                         constraint("vy", "mars_vy(0.7)") + "," + constraint("vz", "mars_vz(0.7)") + "," +
                                         constraint("r", "mars_r(0.7)") + "," +
                                         constraint("later", "mars_anomaly(0.7, 2.5)") + "," +
                                         constraint("earth", "earth_x(pi / 3) - a_earth * cos(pi / 3)")),
                              "hand.json", "/cases/hand");
    const body& mars = c.mission.bodies.at("mars");
    const auto s = state_at_true_anomaly(mars, nu);
    const auto values = evaluate(c, three_node_solution());
    ASSERT_EQ(values.size(), 9u);
    for (int j = 0; j < 3; ++j) {
        EXPECT_EQ(values[j], s.position(j)) << j;
        EXPECT_EQ(values[3 + j], s.velocity(j)) << j;
    }
    EXPECT_EQ(values[6], s.position.norm());
    EXPECT_EQ(values[7], true_anomaly_after(mars, nu, 2.5));
    EXPECT_NEAR(values[8], 0.0, 1e-15) << "a circular coplanar body's anomaly is its longitude";
    EXPECT_GT(std::abs(values[2]), 1e-3) << "Mars's inclined orbit leaves the ecliptic at nu = 0.7";
}

TEST(orbit_events, the_sails_ecliptic_endpoints_follow_the_models_geometry)
{
    // three_node_solution: final r = 1.5, theta = 2, u = -0.0625, v = 0.75.
    const auto c = parse_case(orbit_case(constraint("x", "x_f") + "," + constraint("y", "y_f") + "," +
                                         constraint("z", "z_f") + "," + constraint("vx", "vx_f") + "," +
                                         constraint("vy", "vy_f") + "," + constraint("x0", "x_0_p0")),
                              "hand.json", "/cases/hand");
    const auto values = evaluate(c, three_node_solution());
    const double r = 1.5, theta = 2.0, u = -0.0625, v = 0.75;
    EXPECT_NEAR(values[0], r * std::cos(theta), 1e-15);
    EXPECT_NEAR(values[1], r * std::sin(theta), 1e-15);
    EXPECT_EQ(values[2], 0.0);
    EXPECT_NEAR(values[3], u * std::cos(theta) - v * std::sin(theta), 1e-15);
    EXPECT_NEAR(values[4], u * std::sin(theta) + v * std::cos(theta), 1e-15);
    EXPECT_NEAR(values[5], 1.0, 1e-15) << "the first node (r = 1, theta = 0)";
}

TEST(orbit_events, static_parameters_are_read_from_the_solution_by_name)
{
    const auto c = parse_case(orbit_case(constraint("meet", "x_f - mars_x(nu_mars)") + "," + constraint("n", "nu_mars"),
                                         R"({"name": "mars", "orbit": "elliptic"})",
                                         R"( "static_parameters": ["nu_mars"],)"),
                              "hand.json", "/cases/hand");
    EXPECT_EQ(c.static_parameters, std::vector<std::string>{"nu_mars"});
    auto sol = three_node_solution();
    sol.static_parameters["nu_mars"] = 1.25;
    const auto values = evaluate(c, sol);
    EXPECT_EQ(values[1], 1.25);
    EXPECT_NEAR(values[0], 1.5 * std::cos(2.0) - state_at_true_anomaly(c.mission.bodies.at("mars"), 1.25).position.x(),
                1e-15);
    sol.static_parameters.clear();
    try {
        (void)c.program->variables().bind(sol);
        FAIL() << "no input_error";
    } catch (const input_error& e) {
        EXPECT_STREQ(e.what(), "hand.h5: /static_parameters/@nu_mars: found no such attribute, expected the free "
                               "scalar 'nu_mars' the case's events use");
    }
}

TEST(orbit_events, bad_orbits_and_names_are_refused_naming_the_piece)
{
    const auto ok = constraint("c", "r_f");
    EXPECT_NE(error_of(orbit_case(ok, R"({"name": "mars", "e": 0.1})")).find(
                  "hand.json: /bodies/1/e: found an orbital element of a circular orbit"),
              std::string::npos);
    EXPECT_NE(error_of(orbit_case(ok, R"({"name": "mars", "orbit": "hyperbolic"})"))
                  .find("/bodies/1/orbit: found 'hyperbolic', expected 'circular' or 'elliptic'"),
              std::string::npos);
    EXPECT_NE(error_of(orbit_case(ok, R"({"name": "mars", "orbit": "elliptic", "e": 1.0})"))
                  .find("/bodies/1/e: found 1"),
              std::string::npos);
    EXPECT_NE(error_of(orbit_case(ok, R"({"name": "vesta", "a": 2.36, "orbit": "elliptic", "e": 0.09})"))
                  .find("/bodies/1/inclination_deg: found no such member"),
              std::string::npos);
    EXPECT_NE(error_of(orbit_case(ok, R"({"name": "mars", "orbit": "elliptic"})", R"( "static_parameters": ["r_f"],)"))
                  .find("/static_parameters/0: found the name 'r_f', already a variable"),
              std::string::npos);
    EXPECT_NE(error_of(orbit_case(ok, R"({"name": "mars", "orbit": "elliptic"})", R"( "constants": {"mars_x": 1},)"))
                  .find("/bodies/1/name: found the body 'mars', whose function 'mars_x' is a variable's name"),
              std::string::npos);
    EXPECT_NE(error_of(orbit_case(constraint("c", "jupiter_x(1)"))).find("/events/constraints/0/expression"),
              std::string::npos);
}

} // namespace
} // namespace ocpaudit
