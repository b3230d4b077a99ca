// Case files: a valid one is read completely; every malformed one is an
// input_error that names the file, the JSON pointer of the piece, what was
// found and what was expected.

#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/core/body.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace ocpaudit {
namespace {

using test::case_json;

const std::string one_constraint =
    R"({"name": "r_f", "expression": "r_f", "lower": "a_mars", "upper": "a_mars", "on": "both"})";

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("test text has no " + from);
    return text.replace(at, from.size(), to);
}

TEST(load_case, a_valid_case_is_read_completely)
{
    const auto c = parse_case(
        case_json(one_constraint + R"j(, {"name": "v_f", "expression": "v_f", "lower": "sqrt(mu / a_mars)",
                  "upper": 1, "on": "solution"})j",
                  R"( "thresholds": {"feasibility": 1e-4},)"),
        "hand.json", "/cases/hand");
    EXPECT_EQ(c.source, "hand.json");
    EXPECT_EQ(c.name, "hand");
    EXPECT_EQ(c.model, "sail2d-polar");
    EXPECT_EQ(c.parameters.at("beta"), 0.17);
    EXPECT_EQ(c.cost, cost_kind::minimum_time);
    ASSERT_EQ(c.bodies.size(), 2u);
    EXPECT_EQ(c.bodies[1].name, "mars");
    EXPECT_EQ(c.bodies[1].a, 1.5);
    EXPECT_EQ(c.constants.at("k"), 0.5);
    EXPECT_EQ(c.event_tolerance, 0.25);
    EXPECT_EQ(c.propagated_event_tolerance, 0.125);
    ASSERT_EQ(c.events.size(), 2u);
    EXPECT_EQ(c.events[0].lower, 1.5) << "bound 'a_mars'";
    EXPECT_EQ(c.events[0].on, event_target::both);
    EXPECT_EQ(c.events[1].lower, std::sqrt(1.0 / 1.5)) << "circular speed sqrt(mu / a)";
    EXPECT_EQ(c.events[1].upper, 1.0);
    EXPECT_EQ(c.events[1].on, event_target::solution);
    EXPECT_EQ(c.thresholds.at("feasibility"), 1e-4);
    ASSERT_EQ(c.solutions.size(), 1u);
    EXPECT_EQ(c.solutions[0].file, std::filesystem::path("/cases/hand/x.h5"));
    EXPECT_EQ(c.solutions[0].expected.verdict, "pass");
    ASSERT_NE(c.program, nullptr);
    EXPECT_EQ(c.program->constraints().size(), 2u);
}

TEST(load_case, a_built_in_body_takes_its_figures_from_the_body_table_unless_the_case_overrides_them)
{
    const auto table_mars = builtin_body_named("mars");
    const auto c = parse_case(replaced(case_json(one_constraint), R"({"name": "mars", "a": 1.5})",
                                       R"({"name": "mars", "radius_km": 3400.0})"),
                              "hand.json", "/cases/hand");
    ASSERT_EQ(c.bodies.size(), 2u);
    EXPECT_EQ(c.bodies[1].a, table_mars.a) << "a from core/body.hpp";
    const body& mars = c.mission.bodies.at("mars");
    EXPECT_EQ(mars.a, table_mars.a);
    EXPECT_EQ(mars.e, 0.0) << "circular coplanar unless the case declares \"orbit\": \"elliptic\"";
    EXPECT_EQ(mars.mu_km3_s2, table_mars.mu_km3_s2);
    EXPECT_EQ(mars.radius_km, 3400.0) << "the case's override";
    EXPECT_EQ(c.events[0].lower, table_mars.a) << "a_mars is the table's";
    // earth is given a = 1.0 by the case: an override equal to the table's.
    EXPECT_EQ(c.mission.bodies.at("earth").a, 1.0);
}

TEST(load_case, a_missing_bound_is_infinite_and_propagated_tolerance_defaults)
{
    auto text = case_json(R"({"name": "low", "expression": "r_f", "lower": 1})");
    text = replaced(text, R"(, "propagated_tolerance": 0.125)", "");
    const auto c = parse_case(text, "hand.json", "/");
    EXPECT_EQ(c.events[0].upper, std::numeric_limits<double>::infinity());
    EXPECT_EQ(c.events[0].on, event_target::both);
    EXPECT_EQ(c.propagated_event_tolerance, 0.25);
}

struct malformed {
    std::string label;
    std::string text;
    std::vector<std::string> message_parts;
};

void PrintTo(const malformed& m, std::ostream* os) { *os << m.label; }

class load_case_malformed : public ::testing::TestWithParam<malformed> {};

TEST_P(load_case_malformed, names_the_file_and_the_piece)
{
    const auto& m = GetParam();
    try {
        (void)parse_case(m.text, "hand.json", "/cases/hand");
        FAIL() << "no input_error";
    } catch (const input_error& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("hand.json: ", 0), 0u) << what;
        for (const auto& part : m.message_parts) EXPECT_NE(what.find(part), std::string::npos) << part << " in: " << what;
    }
}

std::vector<malformed> malformed_cases()
{
    const auto good = case_json(one_constraint);
    return {
        {"missing_key", replaced(good, R"("cost": "minimum-time",)", ""), {"hand.json: /cost: found no such key"}},
        {"missing_nested_key", replaced(good, R"("expression": "r_f", )", ""),
         {"/events/constraints/0/expression: found no such key"}},
        {"wrong_type", replaced(good, R"("tolerance": 0.25)", R"("tolerance": "small")"),
         {"/events/tolerance: found a string (\"small\"), expected a number"}},
        {"body_not_object", replaced(good, R"({"name": "earth", "a": 1.0})", "1"),
         {"/bodies/0: found a number (1), expected an object"}},
        {"constants_not_object", replaced(good, R"("constants": {"k": 0.5},)", R"("constants": [0.5],)"),
         {"/constants: found a array ([0.5]), expected an object"}},
        {"unknown_key", replaced(good, R"("tolerance": 0.25)", R"("tolerence": 0.25, "tolerance": 0.25)"),
         {"/events/tolerence: found unknown key 'tolerence'"}},
        {"bad_expression", replaced(good, R"("expression": "r_f")", R"("expression": "r_f +* 2")"),
         {"/events/constraints/0/expression (constraint 'r_f'): found 'r_f +* 2' (muparser: ", "expected an expression over r_0"}},
        {"unknown_variable", replaced(good, R"("expression": "r_f")", R"("expression": "2 * r_ff")"),
         {"/events/constraints/0/expression (constraint 'r_f')", "unknown variable 'r_ff' at position 4"}},
        {"two_values", replaced(good, R"("expression": "r_f")", R"("expression": "r_f, u_f")"),
         {"/events/constraints/0/expression", "2 comma-separated values", "expected a single value"}},
        {"long_expression", replaced(good, R"("expression": "r_f")", "\"expression\": \"r_f" + std::string(2100, ' ') + "+ 0 * r_f" + std::string(2100, ' ') + "\""),
         {"/events/constraints/0/expression (constraint 'r_f'): found an expression of 4212 characters, expected at most 4096 characters"}},
        {"empty_expression", replaced(good, R"("expression": "r_f")", R"("expression": "")"),
         {"/events/constraints/0/expression", "muparser"}},
        {"bad_bound", replaced(good, R"("upper": "a_mars")", R"("upper": "a_venus")"),
         {"/events/constraints/0/upper: found 'a_venus' (muparser", "over pi, beta, mu, k, a_earth, n_earth, a_mars, n_mars"}},
        {"bound_not_number", replaced(good, R"("upper": "a_mars")", R"("upper": true)"),
         {"/events/constraints/0/upper: found a boolean (true)"}},
        {"bound_over_state", replaced(good, R"("upper": "a_mars")", R"("upper": "r_0")"),
         {"/events/constraints/0/upper: found 'r_0'"}},
        {"no_bound", replaced(good, R"(, "lower": "a_mars", "upper": "a_mars")", ""),
         {"/events/constraints/0: found neither 'lower' nor 'upper'"}},
        {"crossed_bounds", replaced(good, R"("upper": "a_mars")", R"("upper": 1)"),
         {"/events/constraints/0: found lower 1.5 > upper 1"}},
        {"bad_target", replaced(good, R"("on": "both")", R"("on": "nodes")"),
         {"/events/constraints/0/on: found 'nodes'"}},
        {"duplicate_constraint", replaced(good, one_constraint, one_constraint + "," + one_constraint),
         {"/events/constraints/1/name: found 'r_f' a second time"}},
        {"constant_shadows_state", replaced(good, R"("k": 0.5)", R"("r_0": 0.5)"),
         {"/constants/r_0: found the name 'r_0', already a variable"}},
        {"body_shadows_constant", replaced(good, R"("k": 0.5)", R"("a_mars": 0.5)"),
         {"/bodies/1/name: found the name 'a_mars', already a variable"}},
        {"non_positive_radius", replaced(good, R"("a": 1.5)", R"("a": -1.5)"),
         {"/bodies/1/a: found -1.5, expected a number > 0"}},
        {"unknown_body_without_a", replaced(good, R"({"name": "earth", "a": 1.0})", R"({"name": "venus"})"),
         {"/bodies/0/a: found no such member", "'venus', which is not a built-in body"}},
        {"unknown_model", replaced(good, R"("id": "sail2d-polar")", R"("id": "sail3d")"),
         {"/model: found a model make_model refuses", "sail3d"}},
        {"missing_parameter", replaced(good, R"(, "mu": 1.0)", ""), {"/model: found", "@mu"}},
        {"unknown_cost", replaced(good, R"("cost": "minimum-time")", R"("cost": "minimum-fuel")"),
         {"/cost: found 'minimum-fuel', expected 'minimum-time' or 'mayer'"}},
        {"unknown_threshold", case_json(one_constraint, R"( "thresholds": {"feasability": 1},)"),
         {"/thresholds/feasability: found the check 'feasability', expected one of"}},
        {"self_contradicting_expectation",
         replaced(good, R"({"verdict": "pass"})", R"({"verdict": "pass", "failing_checks": ["adjoint"]})"),
         {"/solutions/0/expected: found verdict 'pass' with failing or inconclusive checks"}},
        {"fail_without_checks", replaced(good, R"({"verdict": "pass"})", R"({"verdict": "fail"})"),
         {"/solutions/0/expected/failing_checks: found an empty list"}},
        {"unknown_verdict", replaced(good, R"({"verdict": "pass"})", R"({"verdict": "ok"})"),
         {"/solutions/0/expected/verdict: found 'ok'"}},
        {"no_solution", replaced(good, R"([{"file": "x.h5", "expected": {"verdict": "pass"}}])", "[]"),
         {"/solutions: found an empty array"}},
        {"bad_name", replaced(good, R"("name": "hand")", R"("name": "two words")"),
         {"/name: found 'two words'"}},
        {"invalid_json", replaced(good, R"("cost": "minimum-time",)", R"("cost": minimum-time,)"),
         {"hand.json: byte ", "invalid JSON"}},
        {"not_an_object", "[1, 2]", {"hand.json: /: found a array ([1,2]), expected an object"}},
    };
}

INSTANTIATE_TEST_SUITE_P(pieces, load_case_malformed, ::testing::ValuesIn(malformed_cases()),
                         [](const auto& info) { return info.param.label; });

TEST(load_case, reads_a_file_and_resolves_solutions_beside_it)
{
    const auto dir = std::filesystem::temp_directory_path() / "ocpaudit_test_load_case";
    std::filesystem::create_directories(dir);
    const auto path = dir / "case.json";
    std::ofstream(path) << case_json(one_constraint);
    const auto c = load_case(path);
    EXPECT_EQ(c.source, path.string());
    EXPECT_EQ(c.solutions[0].file, dir / "x.h5");
    std::filesystem::remove_all(dir);
}

TEST(load_case, an_unreadable_file_is_an_input_error_naming_it)
{
    try {
        (void)load_case("/nonexistent/ocpaudit/case.json");
        FAIL() << "no input_error";
    } catch (const input_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/ocpaudit/case.json: found a file that cannot be opened"),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace ocpaudit

namespace ocpaudit {
namespace {

// NOTE: the inputs fuzz_case_loader found (fuzz/README.md): a number beyond a
// double's range made json::parse throw out_of_range, which no input_error
// caught, so load_case let an unrelated exception out.
TEST(load_case, a_number_beyond_a_double_is_invalid_json_not_an_escaped_exception)
{
    try {
        (void)parse_case(R"({"name": 1e999})", "hand.json", "/cases/hand");
        FAIL() << "expected an input_error";
    } catch (const input_error& e) {
        EXPECT_NE(std::string(e.what()).find("hand.json: found invalid JSON ("), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("number overflow"), std::string::npos) << e.what();
    }
}

TEST(load_case, every_kept_fuzz_input_is_an_input_error)
{
    const std::filesystem::path dir = std::filesystem::path(OCPAUDIT_CASES_DIR) / "definitions/tests/fuzz_regressions";
    int inputs = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        ++inputs;
        EXPECT_THROW((void)load_case(entry.path()), input_error) << entry.path();
    }
    EXPECT_EQ(inputs, 3);
}

} // namespace
} // namespace ocpaudit
