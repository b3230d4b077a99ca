#pragma once
/// @file
/// Corner conditions (Weierstrass-Erdmann) at the free continuous knots of a
/// multi-phase solution. Where nothing constrains a continuous knot's state or
/// time, the knot is an interior point of one extremal: the costates and the
/// Hamiltonian are continuous across it even where the controls jump (Bryson and
/// Ho, 3.5; a producer's phase boundary is then only a mesh boundary). A jump there
/// means at least one side is not the problem's extremal, or the knot carries an
/// interior-point constraint nobody declared.
///
/// Check names, k the knot index (between phase k and phase k + 1), for every
/// continuous knot:
/// - `continuous:<k>:costate`: max_i |lambda_i(k+1, first) - lambda_i(k, last)|
///   / max(max_i |lambda_i(k, last)|, max_i |lambda_i(k+1, first)|), relative;
/// - `continuous:<k>:hamiltonian`: |H(k+1, first) - H(k, last)| / max(scale of
///   phase k, scale of phase k + 1), the scale of hamiltonian_spread
///   (max(|F|, max |lambda . f|) over a phase's nodes), H = F + lambda . f from the
///   model with each node's own x, u and lambda (a file's `hamiltonian` is not used).
///
/// Skipped, with the reason, where either phase has no costates, and where the
/// case's events name the knot (mission_settings::event_knots). A figure over its
/// threshold fails; without a case (event_knots std::nullopt) it is inconclusive instead,
/// since the knot may carry an interior-point constraint the file does not declare.

#include "ocpaudit/checks/check_result.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/mission/mission_settings.hpp"

#include <vector>

namespace ocpaudit {

/// Largest relative costate jump of a free continuous knot.
/// NOTE: the figure compares two numbers at one node, with no propagation or
/// interpolation in between (the adjoint check's 1e-4 carries those), so it is
/// the producer's optimality tolerance: the jump is the cost's gradient with
/// respect to the knot state relative to its gradient with respect to the state,
/// which an NLP meets to its tolerance (SNOPT's default 1e-6 relative, under DIDO
/// and GPOPS-II; IPOPT's 1e-8). 1e-5 leaves 10x on SNOPT's; the committed passing
/// meshes measure at most 7.9e-10 (mission/NOTES.md), the cycler's primer bracket
/// 4.0e-5, a Mayer phase with its costates scaled by 1.25 0.2.
inline constexpr double default_corner_costate_tolerance = 1e-5;
/// Largest relative Hamiltonian jump of a free continuous knot.
/// NOTE: 10x the hamiltonian_spread threshold (1e-6): each phase may hold its H
/// within that spread about its own level, so two phases that pass it may differ
/// by a few of it; a jump of 10 is a second level. The committed passing meshes
/// measure at most 4.1e-9 (mission/NOTES.md), the two-segment rendezvous 2.5e-7,
/// the cycler's primer bracket 7.7e-5.
inline constexpr double default_corner_hamiltonian_tolerance = 1e-5;

/// `continuous:<k>:costate` and `continuous:<k>:hamiltonian` of knot @p k, which
/// must be a continuous knot of @p sol (@throws std::invalid_argument otherwise:
/// a programming error).
[[nodiscard]] std::vector<check_result> check_corner_conditions(const solution& sol, const model& m, std::size_t k,
                                                                const mission_settings& settings);

} // namespace ocpaudit
