// validate_solution, one test per rule of docs/solution-format.md that concerns
// what the data means, on in-memory solutions (no HDF5): a valid two-phase
// solution of every registered model with exactly one defect, whose message
// must start with the file and name the piece, what was found and what was
// expected. The HDF5 reader's own rules (types, ranks, links, limits) are
// tested with files in tests/importers.

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/core/validate_solution.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace ocpaudit {

void PrintTo(const model_description& d, std::ostream* os)
{
    *os << d.id;
}

namespace {

const std::string source = "flyby.h5";
const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

/// The model a test solution is built for, with its sizes and names.
struct model_under_test {
    model_description description;
    std::unique_ptr<model> m;
    explicit model_under_test(model_description d)
        : description(std::move(d)), m(make_model(description.id, description.example))
    {
    }
    [[nodiscard]] Eigen::Index nx() const { return m->nx(); }
    [[nodiscard]] Eigen::Index nu() const { return m->nu(); }
};

std::string joined(const std::vector<std::string>& names)
{
    std::string out;
    for (const auto& name : names) out += (out.empty() ? "" : ",") + name;
    return out;
}

std::string as_text(const std::string& s)
{
    return s;
}

std::string as_text(Eigen::Index i)
{
    return std::to_string(i);
}

/// @p pattern with each "{}" replaced by the next argument and "{k}" by argument k.
template <class... Args>
std::string text(const std::string& pattern, const Args&... args)
{
    const std::vector<std::string> values{as_text(args)...};
    std::string out;
    std::size_t next = 0;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        const auto close = pattern.find('}', i);
        if (pattern[i] != '{' || close == std::string::npos) {
            out += pattern[i];
            continue;
        }
        const auto index = close == i + 1 ? next++ : std::stoul(pattern.substr(i + 1, close - i - 1));
        out += values.at(index);
        i = close;
    }
    return out;
}

phase valid_phase(const model_under_test& t, Eigen::Index n, double t0, double t1)
{
    phase p;
    p.time = Eigen::VectorXd::LinSpaced(n, t0, t1);
    p.states = Eigen::MatrixXd::Constant(n, t.nx(), 0.5);
    p.controls = Eigen::MatrixXd::Constant(n, t.nu(), 0.1);
    p.costates = Eigen::MatrixXd::Constant(n, t.nx(), -1.0);
    p.hamiltonian = Eigen::VectorXd::Zero(n);
    p.control_multipliers = Eigen::MatrixXd::Zero(n, t.nu());
    p.names.states = t.m->state_names();
    p.names.controls = t.m->control_names();
    p.names.costates = t.m->costate_names();
    p.names.control_multipliers = t.m->control_names();
    return p;
}

/// Phase 0 of 5 nodes, phase 1 of 4 (different node counts), one knot with delta_v.
solution valid_solution(const model_under_test& t)
{
    solution sol;
    sol.source = source;
    sol.model = t.description.id;
    sol.cost = cost_kind::mayer;
    sol.parameters = t.description.example;
    sol.phases.push_back(valid_phase(t, 5, 0.0, 1.0));
    sol.phases.push_back(valid_phase(t, 4, 1.0, 2.0));
    knot k;
    k.kind = knot_kind::swingby;
    k.delta_v = Eigen::VectorXd::Zero(t.nx());
    sol.knots.push_back(k);
    return sol;
}

struct defect {
    const char* name;
    std::function<void(solution&, const model_under_test&)> edit;
    /// Substrings the message must hold, given the model; the first is its start after "flyby.h5: ".
    std::function<std::vector<std::string>(const model_under_test&)> pieces;
};

void PrintTo(const defect& d, std::ostream* os)
{
    *os << d.name;
}

using pieces_t = std::vector<std::string>;
using t_t = const model_under_test&;

std::vector<defect> defects()
{
    return {
        // Header.
        {"format_version_2", [](solution& s, t_t) { s.format_version = 2; },
         [](t_t) { return pieces_t{"/@format_version: found 2 (unsupported format version)", "expected 1"}; }},
        {"model_unknown", [](solution& s, t_t) { s.model = "no-such-model"; },
         [](t_t t) { return pieces_t{"/@model: found 'no-such-model'", t.description.id}; }},
        {"parameter_missing", [](solution& s, t_t t) { s.parameters.erase(t.description.parameters.front()); },
         [](t_t t) { return pieces_t{"/parameters/@" + t.description.parameters.front() + ": found no such attribute"}; }},
        {"parameter_unknown", [](solution& s, t_t) { s.parameters["no_such_parameter"] = 1.0; },
         [](t_t) { return pieces_t{"/parameters/@no_such_parameter: found an unknown parameter"}; }},
        {"parameter_not_finite", [](solution& s, t_t t) { s.parameters[t.description.parameters.front()] = nan; },
         [](t_t t) { return pieces_t{"/parameters/@" + t.description.parameters.front() + ": found nan", "a finite number"}; }},
        // Phases.
        {"no_phases", [](solution& s, t_t) { s.phases.clear(); s.knots.clear(); },
         [](t_t) { return pieces_t{"/phases: found no phases", "at least one phase"}; }},
        {"one_node", [](solution& s, t_t t) { s.phases[1] = valid_phase(t, 1, 1.0, 1.0); },
         [](t_t) { return pieces_t{"/phases/1/time: found 1 node(s), expected at least 2 nodes"}; }},
        {"time_not_finite", [](solution& s, t_t) { s.phases[1].time(2) = inf; },
         [](t_t) { return pieces_t{"/phases/1/time[2]: found inf, expected a finite number"}; }},
        {"time_decreasing", [](solution& s, t_t) { s.phases[0].time(3) = 0.25; },
         [](t_t) { return pieces_t{"/phases/0/time[3]: found 0.25 after 0.5, expected strictly increasing times"}; }},
        {"time_repeated", [](solution& s, t_t) { s.phases[0].time(3) = 0.5; },
         [](t_t) { return pieces_t{"/phases/0/time[3]: found 0.5 after 0.5"}; }},
        // Shapes: (N, nx), (N, nu), (N).
        {"states_rows", [](solution& s, t_t t) { s.phases[1].states = Eigen::MatrixXd::Zero(3, t.nx()); },
         [](t_t t) { return pieces_t{text("/phases/1/states: found (3,{0}), expected (4,{0})", t.nx()),
                                     "one row per time and one column per state of " + t.description.id}; }},
        {"states_columns", [](solution& s, t_t t) { s.phases[0].states = Eigen::MatrixXd::Zero(5, t.nx() + 1); },
         [](t_t t) { return pieces_t{text("/phases/0/states: found (5,{}), expected (5,{})", t.nx() + 1, t.nx())}; }},
        {"controls_shape", [](solution& s, t_t t) { s.phases[1].controls = Eigen::MatrixXd::Zero(4, t.nu() + 1); },
         [](t_t t) { return pieces_t{text("/phases/1/controls: found (4,{}), expected (4,{})", t.nu() + 1, t.nu()),
                                     "one column per control"}; }},
        {"costates_shape", [](solution& s, t_t t) { s.phases[0].costates = Eigen::MatrixXd::Zero(4, t.nx()); },
         [](t_t t) { return pieces_t{text("/phases/0/costates: found (4,{0}), expected (5,{0})", t.nx()),
                                     "one column per costate"}; }},
        {"hamiltonian_length", [](solution& s, t_t) { s.phases[0].hamiltonian = Eigen::VectorXd::Zero(6); },
         [](t_t) { return pieces_t{"/phases/0/hamiltonian: found (6), expected (5), one value per time"}; }},
        {"multipliers_shape", [](solution& s, t_t t) { s.phases[1].control_multipliers = Eigen::MatrixXd::Zero(4, t.nu() + 2); },
         [](t_t t) { return pieces_t{text("/phases/1/control_multipliers: found (4,{}), expected (4,{})", t.nu() + 2, t.nu())}; }},
        // Finite node data (node and column named).
        {"states_nan", [](solution& s, t_t t) { s.phases[1].states(2, t.nx() - 1) = nan; },
         [](t_t t) { return pieces_t{text("/phases/1/states[2,{}]: found nan, expected a finite number", t.nx() - 1)}; }},
        {"controls_inf", [](solution& s, t_t) { s.phases[0].controls(4, 0) = -inf; },
         [](t_t) { return pieces_t{"/phases/0/controls[4,0]: found -inf, expected a finite number"}; }},
        {"costates_nan", [](solution& s, t_t) { (*s.phases[0].costates)(0, 0) = nan; },
         [](t_t) { return pieces_t{"/phases/0/costates[0,0]: found nan"}; }},
        {"hamiltonian_nan", [](solution& s, t_t) { (*s.phases[1].hamiltonian)(3) = nan; },
         [](t_t) { return pieces_t{"/phases/1/hamiltonian[3]: found nan"}; }},
        {"multipliers_inf", [](solution& s, t_t) { (*s.phases[1].control_multipliers)(1, 0) = inf; },
         [](t_t) { return pieces_t{"/phases/1/control_multipliers[1,0]: found inf"}; }},
        {"first_bad_value_in_node_order", [](solution& s, t_t t) { s.phases[0].states(3, 0) = nan; s.phases[0].states(1, t.nx() - 1) = nan; },
         [](t_t t) { return pieces_t{text("/phases/0/states[1,{}]: found nan", t.nx() - 1)}; }},
        // Names: required on states, controls, costates; on control_multipliers only if present.
        {"states_names_missing", [](solution& s, t_t) { s.phases[1].names.states.reset(); },
         [](t_t t) { return pieces_t{"/phases/1/states/@names: found no such attribute",
                                     text("expected '{}' (model {}, in this order)", joined(t.m->state_names()), t.description.id)}; }},
        {"states_names_reordered",
         [](solution& s, t_t) { auto& n = *s.phases[0].names.states; std::swap(n.front(), n.back()); },
         [](t_t t) {
             auto swapped = t.m->state_names();
             std::swap(swapped.front(), swapped.back());
             return pieces_t{text("/phases/0/states/@names: found '{}', expected '{}'", joined(swapped),
                                         joined(t.m->state_names()))};
         }},
        {"states_names_short", [](solution& s, t_t) { s.phases[0].names.states->pop_back(); },
         [](t_t) { return pieces_t{"/phases/0/states/@names: found '"}; }},
        {"controls_names_missing", [](solution& s, t_t) { s.phases[0].names.controls.reset(); },
         [](t_t) { return pieces_t{"/phases/0/controls/@names: found no such attribute"}; }},
        {"controls_names_wrong", [](solution& s, t_t) { s.phases[0].names.controls = std::vector<std::string>{"throttle"}; },
         [](t_t t) { return pieces_t{"/phases/0/controls/@names: found 'throttle'", "'" + joined(t.m->control_names()) + "'"}; }},
        {"costates_names_missing", [](solution& s, t_t) { s.phases[1].names.costates.reset(); },
         [](t_t) { return pieces_t{"/phases/1/costates/@names: found no such attribute"}; }},
        {"costates_names_are_state_names", [](solution& s, t_t t) { s.phases[1].names.costates = t.m->state_names(); },
         [](t_t t) { return pieces_t{"/phases/1/costates/@names: found '" + joined(t.m->state_names()) + "'",
                                     "'" + joined(t.m->costate_names()) + "'"}; }},
        {"multipliers_names_wrong", [](solution& s, t_t) { s.phases[0].names.control_multipliers = std::vector<std::string>{"mu"}; },
         [](t_t) { return pieces_t{"/phases/0/control_multipliers/@names: found 'mu'"}; }},
        // Knots: P - 1 of them, delta_v of nx finite entries.
        {"knot_missing", [](solution& s, t_t) { s.knots.clear(); },
         [](t_t) { return pieces_t{"/knots: found nothing, expected 1 knot group(s), one per junction of 2 phase(s)"}; }},
        {"knot_extra", [](solution& s, t_t) { s.knots.push_back(knot{}); },
         [](t_t) { return pieces_t{"/knots: found 2 member(s), expected 1 knot group(s)"}; }},
        {"knot_in_single_phase", [](solution& s, t_t) { s.phases.pop_back(); },
         [](t_t) { return pieces_t{"/knots: found 1 member(s), expected 0 knot group(s)"}; }},
        {"delta_v_length", [](solution& s, t_t t) { s.knots[0].delta_v = Eigen::VectorXd::Zero(t.nx() - 1); },
         [](t_t t) { return pieces_t{text("/knots/0/delta_v: found ({}), expected ({}), one entry per state of {}",
                                                 t.nx() - 1, t.nx(), t.description.id)}; }},
        {"delta_v_nan", [](solution& s, t_t t) { (*s.knots[0].delta_v)(t.nx() - 1) = nan; },
         [](t_t t) { return pieces_t{text("/knots/0/delta_v[{}]: found nan, expected a finite number", t.nx() - 1)}; }},
    };
}

std::string message_of(const std::function<void()>& f)
{
    try {
        f();
    } catch (const input_error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no input_error thrown";
    return "";
}

class validate_solution_rule
    : public ::testing::TestWithParam<std::tuple<model_description, defect>> {};

TEST_P(validate_solution_rule, refuses_the_defect_naming_file_piece_found_and_expected)
{
    const auto& [description, d] = GetParam();
    const model_under_test t(description);
    solution sol = valid_solution(t);
    ASSERT_NO_THROW(validate_solution(sol)) << "the solution before the edit is valid";
    d.edit(sol, t);
    const auto message = message_of([&] { validate_solution(sol); });
    const auto pieces = d.pieces(t);
    EXPECT_EQ(message.rfind(source + ": " + pieces.front(), 0), 0U) << message;
    for (const auto& piece : pieces) EXPECT_NE(message.find(piece), std::string::npos) << piece << "\n" << message;
}

INSTANTIATE_TEST_SUITE_P(every_model_and_rule, validate_solution_rule,
                         ::testing::Combine(::testing::ValuesIn(registered_models()), ::testing::ValuesIn(defects())),
                         [](const auto& info) {
                             std::string id = std::get<0>(info.param).id;
                             for (auto& c : id)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return id + "_" + std::get<1>(info.param).name;
                         });

class validate_solution_accepts : public ::testing::TestWithParam<model_description> {};

TEST_P(validate_solution_accepts, what_the_format_leaves_optional)
{
    const model_under_test t(GetParam());
    solution sol = valid_solution(t);
    sol.phases[0].costates.reset();
    sol.phases[0].names.costates.reset();
    sol.phases[0].hamiltonian.reset();
    sol.phases[1].names.control_multipliers.reset(); // multipliers' @names are optional
    sol.phases[1].control_multipliers.reset();
    sol.knots[0].delta_v.reset();
    EXPECT_NO_THROW(validate_solution(sol));
    sol.phases.pop_back();
    sol.knots.clear();
    EXPECT_NO_THROW(validate_solution(sol)) << "one phase, no knots";
}

TEST_P(validate_solution_accepts, names_on_absent_members_are_not_judged)
{
    const model_under_test t(GetParam());
    solution sol = valid_solution(t);
    sol.phases[0].costates.reset(); // names without data: nothing to name
    EXPECT_NO_THROW(validate_solution(sol));
}

TEST_P(validate_solution_accepts, a_phase_built_in_memory_without_names_in_validate_phase)
{
    const model_under_test t(GetParam());
    phase p = valid_phase(t, 6, 0.0, 1.0);
    p.names = {};
    EXPECT_NO_THROW(validate_phase(p, *t.m, "phase 'outbound'"));
    p.controls = Eigen::MatrixXd::Zero(5, t.nu());
    const auto message = message_of([&] { validate_phase(p, *t.m, "phase 'outbound'"); });
    EXPECT_EQ(message.rfind(text("phase 'outbound'/controls: found (5,{0}), expected (6,{0})", t.nu()), 0), 0U)
        << message;
}

INSTANTIATE_TEST_SUITE_P(every_model, validate_solution_accepts, ::testing::ValuesIn(registered_models()),
                         [](const auto& info) {
                             std::string id = info.param.id;
                             for (auto& c : id)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return id;
                         });

TEST(validate_solution_words, cost_and_knot_kinds_are_the_formats_words)
{
    EXPECT_EQ(parse_cost_kind("minimum-time", "a.h5: /@cost"), cost_kind::minimum_time);
    EXPECT_EQ(parse_cost_kind("mayer", "a.h5: /@cost"), cost_kind::mayer);
    EXPECT_EQ(message_of([] { (void)parse_cost_kind("fuel", "a.h5: /@cost"); }),
              "a.h5: /@cost: found 'fuel', expected 'minimum-time' or 'mayer'");
    for (const auto k : {knot_kind::continuous, knot_kind::swingby, knot_kind::impulse, knot_kind::stay})
        EXPECT_EQ(parse_knot_kind(to_string(k), "a.h5: /knots/0/@kind"), k);
    EXPECT_EQ(message_of([] { (void)parse_knot_kind("Swingby", "a.h5: /knots/0/@kind"); }),
              "a.h5: /knots/0/@kind: found 'Swingby', expected 'continuous', 'swingby', 'impulse' or 'stay'")
        << "the words are case-sensitive";
}

TEST(validate_solution_words, only_format_version_1)
{
    EXPECT_NO_THROW(check_format_version(1, "a.h5: /@format_version"));
    EXPECT_EQ(message_of([] { check_format_version(0, "a.h5: /@format_version"); }),
              "a.h5: /@format_version: found 0 (unsupported format version), expected 1, the version this reader supports");
}

} // namespace
} // namespace ocpaudit
