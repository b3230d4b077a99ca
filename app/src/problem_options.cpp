#include "problem_options.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/core/validate_solution.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace ocpaudit::app {

void add_problem_options(CLI::App& c, problem_options& o)
{
    c.add_option("--model", o.model,
                 fmt::format("For a MAT or CSV file (which does not state it): the model id, one of {} "
                             "(replaces the case's).",
                             model_ids()));
    c.add_option("--parameter", o.parameters,
                 "For a MAT or CSV file: a model parameter, NAME=VALUE, repeatable, e.g. --parameter beta=0.17 "
                 "--parameter mu=1 (replaces the case's parameters when given).");
    c.add_option("--cost", o.cost, "For a MAT or CSV file: minimum-time or mayer (replaces the case's).");
    c.add_option("--knots", o.knots,
                 "For a MAT or CSV file of several phases: the knot kind of each junction, comma-separated "
                 "(continuous, swingby, impulse, stay); default: every knot continuous.")
        ->delimiter(',');
    c.add_option("--static-names", o.static_names,
                 "For a MAT file whose static parameters are an unnamed vector (GPOPS-II's "
                 "output.result.solution.parameter): their names in order, comma-separated (replaces the case's "
                 "\"static_parameters\"); without either they are parameter_1 ... parameter_n.")
        ->delimiter(',');
}

double option_number(const std::string& option, const std::string& value)
{
    try {
        std::size_t used = 0;
        const double v = std::stod(value, &used);
        if (used == value.size()) return v;
    } catch (const std::exception&) {
    }
    throw_input_error(option, fmt::format("value '{}'", value), "a number");
}

problem_statement make_problem(const problem_options& o, const case_definition* the_case, const std::string& case_file)
{
    problem_statement p;
    std::vector<std::string> origins;
    if (the_case != nullptr) {
        p.model = the_case->model;
        p.parameters = the_case->parameters;
        p.cost = the_case->cost;
        origins.push_back("--case " + case_file);
    }
    if (the_case != nullptr) p.static_names = the_case->static_parameters;
    const bool given = !o.model.empty() || !o.parameters.empty() || !o.cost.empty() || !o.static_names.empty();
    if (given) {
        p.from_command_line = true;
        origins.emplace_back("--model/--parameter/--cost/--static-names");
    }
    if (!o.static_names.empty()) p.static_names = o.static_names;
    if (!o.model.empty()) p.model = o.model;
    if (!o.parameters.empty()) {
        p.parameters.clear();
        for (const auto& item : o.parameters) {
            const auto eq = item.find('=');
            const auto option = fmt::format("--parameter '{}'", item);
            if (eq == std::string::npos || eq == 0) throw_input_error(option, "no NAME=", "NAME=VALUE, e.g. beta=0.17");
            const std::string name = item.substr(0, eq);
            const double v = option_number(option, item.substr(eq + 1));
            if (!p.parameters.emplace(name, v).second) throw_input_error(option, "a parameter given twice", "each once");
        }
    }
    if (!o.cost.empty()) p.cost = parse_cost_kind(o.cost, fmt::format("--cost '{}'", o.cost));
    for (const auto& k : o.knots) p.knots.push_back(parse_knot_kind(k, fmt::format("--knots '{}'", k)));
    p.origin = origins.empty() ? std::string("no --case, --model, --parameter or --cost")
                               : fmt::format("{}", fmt::join(origins, " with "));
    return p;
}

} // namespace ocpaudit::app
