// Multi-phase case files: the per-phase variables <state>_0_p<k>, <state>_f_p<k>,
// t_0_p<k>, t_f_p<k>, the mean motions n_<body>, the optional /phases count and
// the optional /mission section. Solutions are hand-built with numbers exact in
// binary, so the expected values are exact.

#include "ocpaudit/cases/check_event_constraints.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "test_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ocpaudit {
namespace {

using test::case_json;
using test::hand_case;

std::string constraint(const std::string& name, const std::string& expr)
{
    return fmt::format(R"({{"name": "{}", "expression": "{}", "lower": 0, "upper": 0, "on": "both"}})", name, expr);
}

/// Three phases of two nodes: phase k holds times (k, k + 0.5) and states whose
/// entries are k + 0.125 * column (first node) and k + 0.5 + 0.125 * column (last).
solution three_phase_solution()
{
    solution sol = test::three_node_solution();
    sol.phases.clear();
    for (int k = 0; k < 3; ++k) {
        phase ph;
        ph.time = Eigen::Vector2d(k, k + 0.5);
        ph.states.resize(2, 4);
        for (int j = 0; j < 4; ++j) {
            ph.states(0, j) = k + 0.125 * j;
            ph.states(1, j) = k + 0.5 + 0.125 * j;
        }
        ph.controls = Eigen::MatrixXd::Zero(2, 1);
        sol.phases.push_back(ph);
    }
    sol.knots.assign(2, knot{knot_kind::continuous, "", std::nullopt});
    return sol;
}

/// case_json with Venus added to /bodies (a, mu and R of its own) and @p extra.
std::string replaced_bodies(const std::string& extra)
{
    auto text = case_json(constraint("a", "r_f"), extra);
    const std::string from = R"([{"name": "earth", "a": 1.0}, {"name": "mars", "a": 1.5}])";
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("case_json has no such /bodies");
    return text.replace(at, from.size(),
                        R"([{"name": "earth", "a": 1.0}, {"name": "mars", "a": 1.5},
                            {"name": "venus", "a": 0.723, "mu_km3_s2": 324859.0, "radius_km": 6051.8}])");
}

std::string with_phases(int n) { return fmt::format(R"( "phases": {},)", n); }

TEST(multi_phase_variables, each_per_phase_name_reads_its_node)
{
    const std::vector<std::string> states{"r", "theta", "u", "v"};
    std::vector<std::pair<std::string, double>> expected;
    for (int k = 0; k < 3; ++k) {
        for (int j = 0; j < 4; ++j) {
            expected.emplace_back(fmt::format("{}_0_p{}", states[j], k), k + 0.125 * j);
            expected.emplace_back(fmt::format("{}_f_p{}", states[j], k), k + 0.5 + 0.125 * j);
        }
        expected.emplace_back(fmt::format("t_0_p{}", k), k);
        expected.emplace_back(fmt::format("t_f_p{}", k), k + 0.5);
    }
    // The whole solution's ends stay the first node of phase 0 and the last of phase 2.
    expected.emplace_back("r_0", 0.0);
    expected.emplace_back("v_f", 2.5 + 0.375);
    expected.emplace_back("t_f", 2.5);
    std::string list;
    for (const auto& [name, value] : expected) list += (list.empty() ? "" : ",") + constraint("c_" + name, name);
    const auto c = hand_case(list, with_phases(3));
    ASSERT_EQ(c.phases, 3);
    const auto values = c.program->evaluate(c.program->variables().bind(three_phase_solution()));
    ASSERT_EQ(values.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(values[i], expected[i].second) << expected[i].first;
}

TEST(multi_phase_variables, per_phase_final_values_never_read_the_propagated_state)
{
    const auto c = hand_case(constraint("a", "r_f_p2") + "," + constraint("b", "r_f"), with_phases(3));
    const Eigen::VectorXd propagated = Eigen::Vector4d(9.0, 9.0, 9.0, 9.0);
    const auto values = c.program->evaluate(c.program->variables().bind(three_phase_solution(), propagated));
    EXPECT_EQ(values[0], 2.5) << "r_f_p2: the node";
    EXPECT_EQ(values[1], 9.0) << "r_f: the propagated final state";
}

TEST(multi_phase_variables, undeclared_phase_count_defines_phase_0_only)
{
    const auto c = hand_case(constraint("a", "r_f_p0 - r_f"));
    EXPECT_FALSE(c.phases.has_value());
    const auto values = c.program->evaluate(c.program->variables().bind(test::three_node_solution()));
    EXPECT_EQ(values[0], 0.0) << "one phase: its last node is the solution's";
    try {
        (void)hand_case(constraint("a", "r_f_p1"));
        FAIL() << "r_f_p1 without /phases";
    } catch (const input_error& e) {
        EXPECT_NE(std::string(e.what()).find("unknown variable 'r_f_p1'"), std::string::npos) << e.what();
    }
}

TEST(multi_phase_variables, a_missing_phase_is_inconclusive_and_fails_case_parameters)
{
    const auto c = hand_case(constraint("a", "t_0_p2 - t_f_p1"), with_phases(3));
    const auto results = check_case(c, test::three_node_solution(), std::nullopt);
    ASSERT_EQ(results.size(), 3U);
    EXPECT_EQ(results[0].name, "case_parameters");
    EXPECT_EQ(results[0].status, check_status::fail);
    EXPECT_NE(results[0].detail.find("1 phases, the case has 3"), std::string::npos) << results[0].detail;
    EXPECT_EQ(results[1].status, check_status::inconclusive);
    EXPECT_EQ(check_case(c, three_phase_solution(), std::nullopt)[0].status, check_status::pass);
}

/// Each (extra, pointer): hand_case with @c extra spliced in is refused, naming the pointer.
void expect_refused_at(const std::vector<std::pair<std::string, std::string>>& bad)
{
    for (const auto& [extra, pointer] : bad) {
        try {
            (void)hand_case(constraint("a", "r_f"), extra);
            ADD_FAILURE() << "accepted " << extra;
        } catch (const input_error& e) {
            EXPECT_NE(std::string(e.what()).find("hand.json: " + pointer + ":"), std::string::npos)
                << extra << " -> " << e.what();
        }
    }
}

/// three_phase_solution with phase names: "out.0", "out.1" (one leg in two segments),
/// then "outbound" (not of leg "out": the prefix needs the dot).
solution named_phase_solution()
{
    auto sol = three_phase_solution();
    sol.phases[0].name = "out.0";
    sol.phases[1].name = "out.1";
    sol.phases[2].name = "outbound";
    return sol;
}

TEST(leg_variables, a_leg_is_its_named_phases_whatever_the_mesh)
{
    const auto c = hand_case(constraint("a", "r_0_out") + "," + constraint("b", "v_f_out") + "," +
                                 constraint("c", "t_f_out") + "," + constraint("d", "t_0_outbound") + "," +
                                 constraint("e", "theta_f_outbound"),
                             R"( "legs": ["out", "outbound"],)");
    EXPECT_EQ(c.legs, (std::vector<std::string>{"out", "outbound"}));
    const auto values = c.program->evaluate(c.program->variables().bind(named_phase_solution()));
    EXPECT_EQ(values[0], 0.0) << "r_0_out: phase 0's first node";
    EXPECT_EQ(values[1], 1.5 + 0.375) << "v_f_out: phase 1's last node";
    EXPECT_EQ(values[2], 1.5) << "t_f_out: phase 1's end";
    EXPECT_EQ(values[3], 2.0) << "t_0_outbound: phase 2's start";
    EXPECT_EQ(values[4], 2.5 + 0.125) << "theta_f_outbound";
    // One unsegmented phase named after the leg serves as well.
    auto one = named_phase_solution();
    one.phases.resize(1);
    one.phases[0].name = "out";
    EXPECT_EQ(c.program->evaluate(c.program->variables().bind(one))[1], 0.5 + 0.375);
}

TEST(leg_variables, leg_values_never_read_the_propagated_state)
{
    const auto c = hand_case(constraint("a", "r_f_outbound") + "," + constraint("b", "r_f"), R"( "legs": ["outbound"],)");
    const Eigen::VectorXd propagated = Eigen::Vector4d(9.0, 9.0, 9.0, 9.0);
    const auto values = c.program->evaluate(c.program->variables().bind(named_phase_solution(), propagated));
    EXPECT_EQ(values[0], 2.5) << "r_f_outbound: the node";
    EXPECT_EQ(values[1], 9.0);
}

TEST(leg_variables, a_leg_no_phase_is_named_after_is_inconclusive)
{
    // Unnamed phases (the name is optional in the format), or another leg's names.
    const auto c = hand_case(constraint("a", "r_f_back - 1"), R"( "legs": ["back"],)");
    for (const auto& sol : {three_phase_solution(), named_phase_solution()}) {
        const auto results = check_event_constraints(c, sol, std::nullopt);
        EXPECT_EQ(results[0].name, "event:a");
        EXPECT_EQ(results[0].status, check_status::inconclusive);
    }
}

TEST(leg_variables, malformed_legs_are_refused_with_the_pointer)
{
    const std::vector<std::pair<std::string, std::string>> bad{
        {R"("legs": "out",)", "/legs"},
        {R"("legs": ["out", "out"],)", "/legs/1"},
        {R"("legs": ["2nd"],)", "/legs/0"},
        {R"("legs": ["p0"],)", "/legs/0"},
        {R"("legs": [3],)", "/legs/0"},
    };
    expect_refused_at(bad);
}

TEST(multi_phase_variables, mean_motions_of_the_bodies)
{
    // n = sqrt(mu / a^3) with mu = 1: Earth (a = 1) 1 rad/TU, Mars (a = 1.5) 1.5^-1.5.
    const auto c = hand_case(constraint("e", "n_earth") + "," + constraint("m", "n_mars"));
    const auto values = c.program->evaluate(c.program->variables().bind(test::three_node_solution()));
    EXPECT_EQ(values[0], 1.0);
    EXPECT_EQ(values[1], std::sqrt(1.0 / (1.5 * 1.5 * 1.5)));
}

TEST(multi_phase_variables, a_cyclic_lead_angle_condition_is_expressible)
{
    // theta_0 = 0, theta_f = 2 in the three-node solution: cos(2) is not 1.
    const auto c = hand_case(
        R"json({"name": "cyclic", "expression": "cos(theta_f - theta_0)", "lower": 1, "upper": 1, "on": "solution"})json");
    const auto results = check_event_constraints(c, test::three_node_solution(), std::nullopt);
    ASSERT_EQ(results.size(), 1U);
    EXPECT_EQ(results[0].status, check_status::fail);
    EXPECT_EQ(results[0].value, 1.0 - std::cos(2.0));
}

TEST(mission_section, absent_section_gives_the_defaults_and_the_case_bodies)
{
    const auto c = hand_case(constraint("a", "r_f"));
    EXPECT_FALSE(c.has_mission_section);
    // Mars of the case has a = 1.5; mu and R come from the built-in Mars.
    const auto* mars = find_body(c.mission, "mars");
    ASSERT_NE(mars, nullptr);
    EXPECT_EQ(mars->a, 1.5);
    EXPECT_EQ(mars->mu_km3_s2, 42828.37);
    EXPECT_EQ(mars->radius_km, 3396.19);
    EXPECT_EQ(limits_for(c.mission, "mars").rp_min, 1.0);
    EXPECT_FALSE(c.mission.launch_delta_v_max_km_s.has_value());
    EXPECT_EQ(c.mission.vinf_tolerance, default_vinf_tolerance);
}

TEST(mission_section, is_read_completely)
{
    const auto text = replaced_bodies(R"(
  "mission": {"periapsis": {"mars": {"rp_min": 1.1, "rp_max": 20}, "earth": {"rp_min": 1.05}},
              "launch_delta_v_max_km_s": 4.5, "launch_body": "earth",
              "tolerances": {"position": 1e-5, "time": 2e-6, "state": 3e-6, "vinf": 4e-6},
              "note": "why"},)");
    const auto c = parse_case(text, "hand.json", "/cases/hand");
    EXPECT_TRUE(c.has_mission_section);
    EXPECT_EQ(limits_for(c.mission, "mars").rp_min, 1.1);
    EXPECT_EQ(limits_for(c.mission, "mars").rp_max, 20.0);
    EXPECT_EQ(limits_for(c.mission, "earth").rp_min, 1.05);
    EXPECT_TRUE(std::isinf(limits_for(c.mission, "earth").rp_max));
    EXPECT_EQ(c.mission.launch_delta_v_max_km_s, 4.5);
    EXPECT_EQ(c.mission.position_tolerance, 1e-5);
    EXPECT_EQ(c.mission.time_tolerance, 2e-6);
    EXPECT_EQ(c.mission.state_tolerance, 3e-6);
    EXPECT_EQ(c.mission.vinf_tolerance, 4e-6);
    EXPECT_EQ(c.mission.note, "why");
    // Venus of /bodies: its own a, mu and R; no built-in to fall back on.
    const auto* venus = find_body(c.mission, "venus");
    ASSERT_NE(venus, nullptr);
    EXPECT_EQ(venus->a, 0.723);
    EXPECT_EQ(venus->mu_km3_s2, 324859.0);
    EXPECT_EQ(venus->radius_km, 6051.8);
}

TEST(mission_section, malformed_sections_are_refused_with_the_pointer)
{
    const std::vector<std::pair<std::string, std::string>> bad{
        {R"("mission": {"periapsis": {"pluto": {"rp_min": 1}}},)", "/mission/periapsis/pluto"},
        {R"("mission": {"periapsis": {"mars": {"rp_min": 3, "rp_max": 2}}},)", "/mission/periapsis/mars"},
        {R"("mission": {"periapsis": {"mars": {"rp_low": 3}}},)", "/mission/periapsis/mars/rp_low"},
        {R"("mission": {"launch_delta_v_max_km_s": -1},)", "/mission/launch_delta_v_max_km_s"},
        {R"("mission": {"launch_body": "pluto"},)", "/mission/launch_body"},
        {R"("mission": {"tolerances": {"speed": 1}},)", "/mission/tolerances/speed"},
        {R"("mission": {"delta_v": 1},)", "/mission/delta_v"},
        {R"("mission": 3,)", "/mission"},
        {R"("phases": 0,)", "/phases"},
        {R"("phases": 1.5,)", "/phases"},
    };
    expect_refused_at(bad);
}

} // namespace
} // namespace ocpaudit
