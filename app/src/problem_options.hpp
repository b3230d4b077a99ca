#pragma once
// What a MAT or CSV file lacks (model, parameters, cost, knot kinds), from the
// case file or the command line: options shared by `check` and `convert`.

#include "ocpaudit/cases/case_definition.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace ocpaudit::app {

struct problem_options {
    std::string model;
    std::vector<std::string> parameters; ///< NAME=VALUE
    std::string cost;
    std::vector<std::string> knots;      ///< one kind per junction
    std::vector<std::string> static_names; ///< names of an unnamed static-parameter vector, in order
};

/// The VALUE of a NAME=VALUE option given as @p option (e.g. "--threshold
/// 'feasibility=x'"), the whole text a number (std::stod, nothing left over).
/// @throws input_error "<option>: found value '<value>', expected a number" otherwise.
[[nodiscard]] double option_number(const std::string& option, const std::string& value);

/// Adds --model, --parameter, --cost, --knots and --static-names to @p command.
void add_problem_options(CLI::App& command, problem_options& options);

/// The case's model, parameters, cost and static parameter names, each replaced
/// by the command line's where given; the knot kinds from --knots.
/// @throws input_error for a malformed --parameter or an unknown --cost or knot kind.
[[nodiscard]] problem_statement make_problem(const problem_options& options, const case_definition* the_case,
                                             const std::string& case_file);

} // namespace ocpaudit::app
