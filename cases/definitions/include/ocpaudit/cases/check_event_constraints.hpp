#pragma once
/// @file
/// The checks a case adds: its event constraints and its parameters.

#include "ocpaudit/cases/case_definition.hpp"
#include "ocpaudit/checks/check_result.hpp"
#include "ocpaudit/core/solution.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace ocpaudit {

/// One check per constraint and target: "event:<name>" on the solution's nodes
/// and "event:<name>:propagated" on @p propagated_final_state. value is the
/// violation (0 inside [lower, upper]), threshold the case's tolerance, detail
/// the expression, its value and the bounds. A propagated check is skipped when
/// @p propagated_final_state is empty; a non-finite value is inconclusive.
/// @throws input_error when @p sol has no node to read (see event_variables::bind).
[[nodiscard]] std::vector<check_result> check_event_constraints(
    const case_definition& c, const solution& sol, const std::optional<Eigen::VectorXd>& propagated_final_state);

/// "case_parameters": fails when @p sol is for another model or cost, has
/// another number of phases than the case declares (/phases), or one of
/// the case's parameters is missing from it or differs (beyond
/// case_parameter_tolerance, relative), e.g. a wrong lightness number.
[[nodiscard]] check_result check_case_parameters(const case_definition& c, const solution& sol);

/// NOTE: parameters are declared, not computed: the file and the case write the
/// same decimal, so anything past a few float64 roundings is another problem.
inline constexpr double case_parameter_tolerance = 1e-12;

/// check_case_parameters followed by check_event_constraints.
[[nodiscard]] std::vector<check_result> check_case(const case_definition& c, const solution& sol,
                                                   const std::optional<Eigen::VectorXd>& propagated_final_state);

} // namespace ocpaudit
