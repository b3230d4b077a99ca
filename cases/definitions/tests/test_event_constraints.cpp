// Event constraints evaluated on a hand-built three-node solution whose numbers
// are exact in binary, so every expected value below is exact, not approximate.

#include "ocpaudit/cases/check_event_constraints.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "test_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ocpaudit {
namespace {

using test::hand_case;
using test::three_node_solution;

std::string constraint(const std::string& name, const std::string& expr, const std::string& lower,
                       const std::string& upper, const std::string& on = "both")
{
    return fmt::format(R"({{"name": "{}", "expression": "{}", "lower": {}, "upper": {}, "on": "{}"}})", name, expr,
                       lower, upper, on);
}

std::string exact(double v) { return fmt::format("{:.17g}", v); }

const check_result& find(const std::vector<check_result>& results, const std::string& name)
{
    for (const auto& r : results)
        if (r.name == name) return r;
    throw std::runtime_error("no check " + name);
}

TEST(event_variables, each_name_reads_its_endpoint_value)
{
    // One constraint per variable, expression = the variable itself.
    const std::vector<std::pair<std::string, double>> expected{
        {"r_0", 1.0},   {"theta_0", 0.0}, {"u_0", 0.0},     {"v_0", 1.0},      {"t_0", 0.25},
        {"r_f", 1.5},   {"theta_f", 2.0}, {"u_f", -0.0625}, {"v_f", 0.75},     {"t_f", 2.5},
        {"beta", 0.17}, {"mu", 1.0},      {"k", 0.5},       {"a_earth", 1.0},  {"a_mars", 1.5},
        {"pi", 3.14159265358979323846}};
    std::string list;
    for (const auto& [name, value] : expected) {
        if (!list.empty()) list += ",";
        list += constraint("c_" + name, name, "0", "0");
    }
    const auto c = hand_case(list);
    const auto values = c.program->evaluate(c.program->variables().bind(three_node_solution()));
    ASSERT_EQ(values.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_EQ(values[i], expected[i].second) << expected[i].first;
}

TEST(event_variables, expressions_combine_variables_exactly)
{
    const auto c = hand_case(constraint("a", "r_f - a_mars", "0", "0") + "," +
                             constraint("b", "u_f * 16 + v_f", "0", "0") + "," +
                             constraint("c", "t_f - t_0", "0", "0") + "," +
                             constraint("d", "sqrt(mu / a_earth) * k", "0", "0"));
    const auto values = c.program->evaluate(c.program->variables().bind(three_node_solution()));
    EXPECT_EQ(values[0], 0.0) << "r_f = 1.5 = a_mars";
    EXPECT_EQ(values[1], -0.25) << "-0.0625 * 16 + 0.75";
    EXPECT_EQ(values[2], 2.25) << "2.5 - 0.25";
    EXPECT_EQ(values[3], 0.5) << "sqrt(1 / 1) * 0.5";
}

TEST(event_variables, propagated_state_replaces_final_states_only)
{
    const auto c = hand_case(constraint("a", "r_f", "0", "0") + "," + constraint("b", "r_0", "0", "0") + "," +
                             constraint("c", "t_f", "0", "0") + "," + constraint("d", "v_f", "0", "0"));
    const Eigen::Vector4d prop(1.75, 3.0, 0.5, 0.625);
    const auto values = c.program->evaluate(c.program->variables().bind(three_node_solution(), prop));
    EXPECT_EQ(values[0], 1.75);
    EXPECT_EQ(values[1], 1.0) << "the propagation starts from the first node";
    EXPECT_EQ(values[2], 2.5) << "the final time is the last node's";
    EXPECT_EQ(values[3], 0.625);
}

TEST(event_variables, a_solution_without_nodes_is_an_input_error_naming_it)
{
    const auto c = hand_case(constraint("a", "r_f", "0", "0"));
    auto sol = three_node_solution();
    sol.phases.clear();
    try {
        (void)check_event_constraints(c, sol, std::nullopt);
        FAIL() << "no input_error";
    } catch (const input_error& e) {
        EXPECT_NE(std::string(e.what()).find("hand.h5: /phases"), std::string::npos) << e.what();
    }
}

TEST(check_event_constraints, violation_is_distance_outside_the_bounds)
{
    // r_f = 1.5, r_0 = 1, tolerance 0.25 on nodes (hand case).
    const auto c = hand_case(constraint("inside", "r_f", "1", "2", "solution") + "," +
                             constraint("above", "r_f", "1", "1.25", "solution") + "," +
                             constraint("below", "r_0", "1.5", "2", "solution"));
    const auto results = check_event_constraints(c, three_node_solution(), std::nullopt);
    ASSERT_EQ(results.size(), 3u);
    EXPECT_EQ(find(results, "event:inside").value, 0.0);
    EXPECT_EQ(find(results, "event:inside").status, check_status::pass);
    EXPECT_EQ(find(results, "event:above").value, 0.25) << "1.5 - 1.25";
    EXPECT_EQ(find(results, "event:below").value, 0.5) << "1.5 - 1";
    EXPECT_EQ(find(results, "event:below").status, check_status::fail);
    EXPECT_EQ(find(results, "event:below").threshold, 0.25);
}

TEST(check_event_constraints, tolerance_edge_on_nodes_is_inclusive)
{
    // Violation exactly the tolerance 0.25 passes; one ulp more fails.
    const double just_below = std::nextafter(1.25, 0.0);
    const double just_above = std::nextafter(1.25, 2.0);
    const auto c = hand_case(constraint("upper_edge", "r_f", "1", "1.25", "solution") + "," +
                             constraint("upper_out", "r_f", "1", exact(just_below), "solution") + "," +
                             constraint("lower_edge", "r_0", "1.25", "2", "solution") + "," +
                             constraint("lower_out", "r_0", exact(just_above), "2", "solution"));
    const auto results = check_event_constraints(c, three_node_solution(), std::nullopt);
    EXPECT_EQ(find(results, "event:upper_edge").status, check_status::pass);
    EXPECT_EQ(find(results, "event:upper_out").status, check_status::fail);
    EXPECT_GT(find(results, "event:upper_out").value, 0.25);
    EXPECT_EQ(find(results, "event:lower_edge").status, check_status::pass);
    EXPECT_EQ(find(results, "event:lower_out").status, check_status::fail);
}

TEST(check_event_constraints, propagated_uses_its_own_tolerance)
{
    // Propagated tolerance 0.125 (hand case): r_f = 1.375 against 1.25 is exactly on the edge.
    const auto c = hand_case(constraint("r_f", "r_f", "1.25", "1.25", "propagated"));
    const auto sol = three_node_solution();
    const auto edge = check_event_constraints(c, sol, Eigen::Vector4d(1.375, 0, 0, 0));
    ASSERT_EQ(edge.size(), 1u);
    EXPECT_EQ(edge[0].name, "event:r_f:propagated");
    EXPECT_EQ(edge[0].value, 0.125);
    EXPECT_EQ(edge[0].threshold, 0.125);
    EXPECT_EQ(edge[0].status, check_status::pass);
    const auto out = check_event_constraints(c, sol, Eigen::Vector4d(std::nextafter(1.375, 2.0), 0, 0, 0));
    EXPECT_EQ(out[0].status, check_status::fail);
}

TEST(check_event_constraints, propagated_tolerance_is_carried_through_the_expression_gradient)
{
    // The propagated tolerance (0.125) is per state component; an expression's threshold is
    // it times |d expression / d x_f|_1. 16 r_f: 16 x 0.125 = 2, exact (the step is a power of
    // two within the binade); u_f + 2 v_f: 3 x 0.125; t_f (a node value) does not move with
    // the propagated state: threshold 0.
    const auto c = hand_case(constraint("scaled", "16 * r_f", "24", "24", "propagated") + "," +
                             constraint("mixed", "u_f + 2 * v_f", "1.4375", "1.4375", "propagated") + "," +
                             constraint("time", "t_f", "2.5", "2.5", "propagated"));
    const auto sol = three_node_solution();
    const auto edge = check_event_constraints(c, sol, Eigen::Vector4d(1.625, 2.0, -0.0625, 0.75));
    EXPECT_EQ(find(edge, "event:scaled:propagated").value, 2.0);
    EXPECT_EQ(find(edge, "event:scaled:propagated").threshold, 2.0);
    EXPECT_EQ(find(edge, "event:scaled:propagated").status, check_status::pass);
    EXPECT_EQ(find(edge, "event:mixed:propagated").threshold, 0.375);
    EXPECT_EQ(find(edge, "event:time:propagated").threshold, 0.0);
    EXPECT_EQ(find(edge, "event:time:propagated").status, check_status::pass);
    const auto over = check_event_constraints(c, sol, Eigen::Vector4d(std::nextafter(1.625, 2.0), 2.0, -0.0625, 0.75));
    EXPECT_EQ(find(over, "event:scaled:propagated").status, check_status::fail);
    // 0.375 in u_f + 2 v_f is one component's worth in each (0.125 + 2 x 0.125): on the edge.
    const auto both = check_event_constraints(c, sol, Eigen::Vector4d(1.5, 2.0, 0.0625, 0.875));
    EXPECT_EQ(find(both, "event:mixed:propagated").value, 0.375);
    EXPECT_EQ(find(both, "event:mixed:propagated").status, check_status::pass);
}

TEST(check_event_constraints, a_nonlinear_expression_gets_its_local_gradient)
{
    // r_f^2 at r_f = 2: gradient 4 (central differences exact for a quadratic up to rounding);
    // 1 / r_f at 2: 1/4, so the expression tightens the threshold below the tolerance.
    const auto c = hand_case(constraint("square", "r_f^2", "0", "4", "propagated") + "," +
                             constraint("inverse", "1 / r_f", "0.5", "1", "propagated"));
    const auto results = check_event_constraints(c, three_node_solution(), Eigen::Vector4d(2.0, 2.0, -0.0625, 0.75));
    EXPECT_NEAR(find(results, "event:square:propagated").threshold, 0.5, 1e-12);
    EXPECT_NEAR(find(results, "event:inverse:propagated").threshold, 0.125 / 4.0, 1e-12);
}

TEST(check_event_constraints, a_gradient_that_is_not_finite_leaves_the_tolerance_unmapped)
{
    // sqrt(r_f - 1.5) at r_f = 1.5: the lower difference is NaN.
    const auto c = hand_case(constraint("root", "sqrt(r_f - 1.5)", "0", "1", "propagated"));
    const auto results = check_event_constraints(c, three_node_solution(), Eigen::Vector4d(1.5, 2.0, -0.0625, 0.75));
    EXPECT_EQ(find(results, "event:root:propagated").threshold, 0.125);
    EXPECT_EQ(find(results, "event:root:propagated").status, check_status::pass);
    EXPECT_NE(find(results, "event:root:propagated").detail.find("unmapped"), std::string::npos);
}

TEST(check_event_constraints, targets_select_the_checks)
{
    const auto c = hand_case(constraint("s", "r_f", "1.5", "1.5", "solution") + "," +
                             constraint("p", "r_f", "1.5", "1.5", "propagated") + "," +
                             constraint("b", "r_f", "1.5", "1.5", "both"));
    const auto with = check_event_constraints(c, three_node_solution(), Eigen::Vector4d(1.5, 0, 0, 0));
    std::vector<std::string> names;
    for (const auto& r : with) names.push_back(r.name);
    EXPECT_EQ(names, (std::vector<std::string>{"event:s", "event:b", "event:p:propagated", "event:b:propagated"}));
    for (const auto& r : with) EXPECT_EQ(r.status, check_status::pass) << r.name;

    const auto without = check_event_constraints(c, three_node_solution(), std::nullopt);
    ASSERT_EQ(without.size(), 4u);
    EXPECT_EQ(find(without, "event:p:propagated").status, check_status::skipped);
    EXPECT_TRUE(std::isnan(find(without, "event:b:propagated").value));
    EXPECT_EQ(find(without, "event:b").status, check_status::pass);
}

TEST(check_event_constraints, propagated_final_state_is_what_is_judged)
{
    // The nodes meet r_f = 1.5; a propagation ending at 2 misses it by 0.5.
    const auto c = hand_case(constraint("r_f", "r_f", "\"a_mars\"", "\"a_mars\"", "both"));
    const auto results = check_event_constraints(c, three_node_solution(), Eigen::Vector4d(2.0, 0, 0, 0));
    EXPECT_EQ(find(results, "event:r_f").status, check_status::pass);
    EXPECT_EQ(find(results, "event:r_f:propagated").status, check_status::fail);
    EXPECT_EQ(find(results, "event:r_f:propagated").value, 0.5);
}

TEST(check_event_constraints, non_finite_value_is_inconclusive)
{
    const auto c = hand_case(constraint("root", "sqrt(u_f)", "0", "1", "solution") + "," +
                             constraint("pole", "1 / (r_0 - 1)", "0", "1", "solution"));
    const auto results = check_event_constraints(c, three_node_solution(), std::nullopt);
    EXPECT_EQ(find(results, "event:root").status, check_status::inconclusive) << "sqrt(-0.0625)";
    EXPECT_EQ(find(results, "event:pole").status, check_status::inconclusive) << "1 / 0";
}

TEST(check_event_constraints, detail_names_the_expression_value_and_bounds)
{
    const auto c = hand_case(constraint("gap", "r_f - a_earth", "0", "0.25", "solution"));
    const auto r = check_event_constraints(c, three_node_solution(), std::nullopt).at(0);
    EXPECT_NE(r.detail.find("'r_f - a_earth'"), std::string::npos) << r.detail;
    EXPECT_NE(r.detail.find("gap = 0.5"), std::string::npos) << r.detail;
    EXPECT_NE(r.detail.find("[0, 0.25]"), std::string::npos) << r.detail;
}

TEST(check_event_constraints, evaluation_repeats_on_new_values)
{
    // The program is parsed once at load; evaluating it again reads the new slots.
    const auto c = hand_case(constraint("r_f", "r_f * 2", "0", "0"));
    const auto& vars = c.program->variables();
    auto sol = three_node_solution();
    EXPECT_EQ(c.program->evaluate(vars.bind(sol))[0], 3.0);
    sol.phases[0].states(2, 0) = 4.0;
    EXPECT_EQ(c.program->evaluate(vars.bind(sol))[0], 8.0);
}

TEST(check_case_parameters, same_model_cost_and_parameters_pass)
{
    const auto c = hand_case(constraint("a", "r_f", "0", "0"));
    const auto r = check_case_parameters(c, three_node_solution());
    EXPECT_EQ(r.name, "case_parameters");
    EXPECT_EQ(r.status, check_status::pass) << r.detail;
    EXPECT_EQ(r.value, 0.0);
}

TEST(check_case_parameters, a_different_lightness_number_fails)
{
    const auto c = hand_case(constraint("a", "r_f", "0", "0"));
    auto sol = three_node_solution();
    sol.parameters["beta"] = 0.18;
    const auto r = check_case_parameters(c, sol);
    EXPECT_EQ(r.status, check_status::fail);
    EXPECT_NEAR(r.value, 0.01, 1e-15) << "|0.18 - 0.17| / max(1, 0.17)";
    EXPECT_NE(r.detail.find("beta = 0.17999999999999999"), std::string::npos) << r.detail;
}

TEST(check_case_parameters, one_rounding_of_a_parameter_passes)
{
    const auto c = hand_case(constraint("a", "r_f", "0", "0"));
    auto sol = three_node_solution();
    sol.parameters["beta"] = std::nextafter(0.17, 1.0);
    EXPECT_EQ(check_case_parameters(c, sol).status, check_status::pass);
}

TEST(check_case_parameters, another_model_cost_or_parameter_set_fails)
{
    const auto c = hand_case(constraint("a", "r_f", "0", "0"));
    auto other_model = three_node_solution();
    other_model.model = "kepler";
    EXPECT_EQ(check_case_parameters(c, other_model).status, check_status::fail);
    auto other_cost = three_node_solution();
    other_cost.cost = cost_kind::mayer;
    EXPECT_EQ(check_case_parameters(c, other_cost).status, check_status::fail);
    auto missing = three_node_solution();
    missing.parameters.erase("mu");
    EXPECT_EQ(check_case_parameters(c, missing).status, check_status::fail);
    auto extra = three_node_solution();
    extra.parameters["gamma"] = 1.0;
    EXPECT_EQ(check_case_parameters(c, extra).status, check_status::fail);
}

TEST(check_case, parameters_first_then_events)
{
    const auto c = hand_case(constraint("a", "r_f", "1.5", "1.5", "solution"));
    const auto results = check_case(c, three_node_solution(), std::nullopt);
    ASSERT_EQ(results.size(), 2u);
    EXPECT_EQ(results[0].name, "case_parameters");
    EXPECT_EQ(results[1].name, "event:a");
}

// A time in an event makes H(tf) = -nu . de/dtf (hamiltonian_zero is skipped then).
// The program asks muparser which variables each expression uses and which of them
// are times, so fixed values (constants, radii, mean motions) are not times.
TEST(event_program, depends_on_time_finds_time_variables_only)
{
    const auto uses_time = [](const std::string& e, const std::string& extra = "") {
        return hand_case(constraint("c", e, "0", "0"), extra).program->depends_on_time();
    };
    EXPECT_TRUE(uses_time("t_f"));
    EXPECT_TRUE(uses_time("cos(theta_f - n_earth * (t_f - t_0))"));
    EXPECT_TRUE(uses_time("t_0_p1 - t_f_p0", R"("phases": 2,)"));
    EXPECT_FALSE(uses_time("theta_f - theta_0"));
    EXPECT_FALSE(uses_time("r_f * (1 + k * cos(theta_f)) - a_mars"));
    EXPECT_FALSE(uses_time("k * a_earth + n_mars + pi"));
}

} // namespace
} // namespace ocpaudit
