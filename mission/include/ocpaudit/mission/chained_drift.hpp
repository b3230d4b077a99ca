#pragma once
/// @file
/// `chained:final_drift`: the final drift d of the chained propagation with the
/// file's jumps (the first node's state carried through every phase and knot),
/// judged through its first-order attribution (state_transition.hpp):
///   d = sum_k G_k e_k + sum_k H_k j_k + R,
/// e_k phase k's own propagation error at its last node, j_k knot k's jump error,
/// G_k and H_k = G_(k+1) Phi_(k+1) their gains to the end, R the remainder the
/// linear account leaves (higher orders and the integrators' own error).
///
/// The threshold carries every tolerance the solution is held to through the
/// same gains, component by component:
///   allowance_i = sum_k sum_j |G_k|_ij phase_tolerance
///               + sum_k sum_j |H_k|_ij knot_tolerance
///               + chained_drift_integrator_factor sum_k sum_j |G_k|_ij tau_kj,
///   tau_kj = rel_tol |x_j(end of phase k)| + abs_tol,
/// phase_tolerance the feasibility threshold and knot_tolerance the knots' state
/// tolerance. So a drift above it says that the phases' and knots' errors,
/// each measured, combine at the end into more than their tolerances allow; the
/// detail names the phase or knot whose contribution is largest there.
/// The drift is explained to first order when
///   |R|_max <= max_i integrator part_i + chained_drift_linearity |d|_max;
/// otherwise the check is inconclusive: the attribution cannot say what caused
/// the drift. A failed chained or state-transition propagation is inconclusive.

#include "ocpaudit/checks/check_result.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/propagator/integrator.hpp"
#include "ocpaudit/propagator/state_transition.hpp"

#include <string>

namespace ocpaudit {

/// NOTE: an adaptive integrator's global error over a phase is its tolerance
/// times a growth factor, not the tolerance itself, and both the per-phase and
/// the chained propagations carry one. 100 covers both: on the committed
/// multi-phase references the remainder R is 1.9e-13 to 2.5e-10 where this part
/// of the allowance is 3.0e-9 to 3.2e-7 (mission/NOTES.md).
inline constexpr double chained_drift_integrator_factor = 100.0;
/// NOTE: a first-order account whose remainder is below a tenth of the drift
/// explains it; a larger remainder means the phases' errors are too large for a
/// linear account (the double rendezvous at 60 nodes: R 4.2e-2 of a 5.1e-2 drift).
inline constexpr double chained_drift_linearity = 0.1;

/// The per-phase and per-knot tolerances the drift's allowance carries to the end.
struct chained_drift_tolerances {
    double phase = 0.0; ///< canonical: the feasibility threshold
    double knot = 0.0;  ///< canonical: the knots' state tolerance (mission_settings::state_tolerance)
};

/// The check from the file_delta_v chain's attribution @p attribution of @p sol,
/// propagated with @p integrator; nullptr (no chain ran) is inconclusive with @p reason.
[[nodiscard]] check_result check_chained_drift(const model& m, const solution& sol,
                                               const miss_attribution* attribution,
                                               const integrator_settings& integrator,
                                               const chained_drift_tolerances& tolerances, const std::string& reason);

} // namespace ocpaudit
