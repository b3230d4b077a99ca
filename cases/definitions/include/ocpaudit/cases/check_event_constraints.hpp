#pragma once
/// @file
/// The checks a case adds: its event constraints and its parameters.

#include "ocpaudit/cases/case_definition.hpp"
#include "ocpaudit/checks/check_result.hpp"
#include "ocpaudit/core/solution.hpp"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ocpaudit {

/// One check per constraint and target: "event:<name>" on the solution's nodes
/// and "event:<name>:propagated" on @p propagated_final_state. value is the
/// violation (0 inside [lower, upper]), detail the expression, its value and the
/// bounds. The threshold on the nodes is the case's event tolerance, on the
/// propagated state its propagated tolerance times |d expression / d x_f|_1, the
/// derivative taken in the final state's components (numerically, see
/// propagated_gradient_step_bits; the unmapped tolerance where it is not finite).
/// NOTE: why mapped. The propagated tolerance is a miss of the trajectory flown,
/// per state component (1e-3: 150 000 km, 1e-3 rad, 30 m/s); an expression in other
/// units amplifies or damps that miss (the cycler's Earth periapsis in Earth radii
/// moves by ~440 radii per VU of V_inf), so the expression's own tolerance is the
/// state tolerance carried through its gradient: to first order, some final state
/// within the tolerance of the propagated one meets the bounds. For an expression
/// that is one state component (r_f) the threshold is the tolerance itself.
/// A propagated check is skipped when @p propagated_final_state is empty; a
/// non-finite value is inconclusive.
/// @throws input_error when @p sol has no node to read (see event_variables::bind).
[[nodiscard]] std::vector<check_result> check_event_constraints(
    const case_definition& c, const solution& sol, const std::optional<Eigen::VectorXd>& propagated_final_state);

/// "case_parameters": fails when @p sol is for another model or cost, has
/// another number of phases than the case declares (/phases), or one of
/// the case's parameters is missing from it or differs (beyond
/// case_parameter_tolerance, relative), e.g. a wrong lightness number.
[[nodiscard]] check_result check_case_parameters(const case_definition& c, const solution& sol);

/// NOTE: the step of the propagated checks' central differences, 2^-20 (~1e-6) of
/// each final-state component's binade: the rounding error of an O(10) expression
/// is ~1e-16 x 10 / 1e-6 = 1e-9 of it, and the truncation error ~h^2 = 1e-12
/// relative for expressions smooth on that scale.
inline constexpr int propagated_gradient_step_bits = 20;

/// NOTE: parameters are declared, not computed: the file and the case write the
/// same decimal, so anything past a few float64 roundings is another problem.
inline constexpr double case_parameter_tolerance = 1e-12;

/// The knots of @p sol the case's events name, each with the names of the
/// constraints that name it (case order): a constraint names knot k when its
/// expression uses a variable read at one of k's sides (event_variables::knot_of:
/// a per-phase variable of phase k's end or phase k + 1's start, or a leg variable
/// whose leg ends or starts there). NOTE: such a constraint is an interior-point
/// condition, under which the costates (and H, where it involves a time) may
/// legitimately jump at the knot; the corner-condition checks skip those knots.
[[nodiscard]] std::map<std::size_t, std::vector<std::string>> knots_named_by_events(const case_definition& c,
                                                                                    const solution& sol);

/// check_case_parameters followed by check_event_constraints.
[[nodiscard]] std::vector<check_result> check_case(const case_definition& c, const solution& sol,
                                                   const std::optional<Eigen::VectorXd>& propagated_final_state);

} // namespace ocpaudit
