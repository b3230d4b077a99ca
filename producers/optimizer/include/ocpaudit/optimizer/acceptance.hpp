#pragma once
/// @file
/// The one rule by which a re-solve replaces the solution it started from, for every
/// stage that re-solves a problem on a finer or moved mesh: p refinement
/// (refine_nodes), and each stage of solve_on_fixed_mesh (switch-knot moves, turn
/// brackets, wrap knots, primer brackets). A refined mesh must not move the optimum
/// by more than its discretisation error; a re-solve that ends worse by more fell
/// into another local optimum, and one that ends short of Solve_Succeeded (IPOPT's
/// acceptable level, a failure) is not a solution to build on.

#include "ocpaudit/optimizer/pseudospectral.hpp"

namespace ocpaudit::optimizer {

/// The most, as a fraction of |current objective|, by which a re-solve's objective
/// may be worse than the solution it would replace (see adoptable). The measurements
/// behind it are in producers/optimizer/NOTES.md ("The acceptance rule").
inline constexpr double objective_tolerance = 1e-7;

/// Whether re-solve @p next may replace @p current: it ended in Solve_Succeeded and
/// its objective is not worse than current's by more than objective_tolerance of
/// |current's objective|.
[[nodiscard]] bool adoptable(const ps_result& next, const ps_result& current);

} // namespace ocpaudit::optimizer
