#pragma once
/// @file
/// The individual checks run_audit() runs, public so tests can aim a corrupted
/// solution at one of them. Each returns a check_result, worst over the phases.

#include "ocpaudit/checks/audit.hpp"
#include "ocpaudit/propagator/integrator.hpp"
#include "ocpaudit/propagator/interpolant_cache.hpp"

#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace ocpaudit {

/// Re-propagates phase @p index with @p controls and measures the errors.
/// @p max_steps: per node interval, as restart_step_bounds() gives (empty: none).
[[nodiscard]] propagation_record propagate_record(const model& m, const phase& ph, int index,
                                                  const control_interpolant& controls, const integrator& integ,
                                                  std::span<const double> max_steps = {});

/// The restart mode's step bounds for phase @p index of @p sol: empty for a
/// single phase; otherwise knot_aware_max_steps() next to the phase's knots
/// (the step near a knot follows the local node spacing, thesis III.E).
[[nodiscard]] std::vector<double> restart_step_bounds(const solution& sol, std::size_t index,
                                                      const integrator_settings& settings);

/// What "feasibility" judges by: every propagation run_audit made and a way
/// to propagate a further interpolant with every integrator.
struct feasibility_inputs {
    const std::vector<propagation_record>& records; ///< all phases, interpolants and integrators run
    interpolant_kind verdict;                        ///< the verdict's interpolant
    bool verdict_chosen = false;                     ///< the user chose it (--interpolant): it alone judges
    bool steering_agrees = false;                    ///< the steering_law check passes
    integrator_kind reference = integrator_kind::odeint_rkf78;
    /// Phase p propagated with @p kind by every integrator (the records that
    /// exist reused, the others run and kept in the report).
    const std::function<std::vector<propagation_record>(int, interpolant_kind)>& every_integrator;
};

/// The reconstruction that witnesses one phase's feasibility, and its verdict.
struct phase_witness {
    int phase = 0;
    interpolant_kind kind = interpolant_kind::lagrange; ///< the one that judged (the verdict's when none could)
    check_result result;                                ///< "feasibility" of this phase
};

/// Do the node states follow from a control consistent with the file? Per
/// phase, the witnesses are the reconstructions that honour the file's node
/// controls: the node-value interpolants (lagrange, linear, pchip, cubic-spline)
/// always, the steering one only where the steering_law check passes; only the
/// chosen one when the user chose (verdict_chosen). In order, the verdict
/// interpolant first, the first witness that flies within the threshold under
/// the reference integrator is propagated with every integrator and judges
/// (pass, or inconclusive when the integrators spread by more than
/// integrator_agreement or some failed). When none flies, the verdict's
/// interpolant judges if it is a witness, else the witness that misses least
/// (fail when every integrator misses). The detail names what the others
/// gave. run_audit chooses them before the checks, so that the adjoint check,
/// the propagated final state and the chained propagation fly what feasibility judged.
[[nodiscard]] std::vector<phase_witness> feasibility_witnesses(const feasibility_inputs& inputs,
                                                               const std::vector<std::string>& state_names,
                                                               const audit_thresholds& thresholds);

/// "feasibility": the worst phase of @p witnesses (worst status, among equals the largest error).
[[nodiscard]] check_result check_feasibility(const std::vector<phase_witness>& witnesses,
                                             const audit_thresholds& thresholds);

/// "control_bounds": controls within the model's bounds at the nodes and at
/// @p samples points inside every node interval, as @p kind reconstructs them
/// (made by, and kept in, @p controls).
[[nodiscard]] check_result check_control_bounds(const solution& sol, const model& m, interpolant_kind kind,
                                                int samples, double threshold, interpolant_cache& controls);

/// "hamiltonian_spread": (max H - min H) / scale at the nodes, from the file's costates.
[[nodiscard]] check_result check_hamiltonian_spread(const solution& sol, const model& m, double threshold);
/// "hamiltonian_zero": max |H| / scale, for minimum time (free final time, F = 1).
/// Skipped when @p time_dependent_events (see audit_settings::time_dependent_events).
[[nodiscard]] check_result check_hamiltonian_zero(const solution& sol, const model& m, double threshold,
                                                  bool time_dependent_events = false);
/// "hamiltonian_file": max |H_file - H| / scale, where the file has `hamiltonian`.
/// A producer reporting lambda . f alone (H - F) is accepted and named in the detail.
[[nodiscard]] check_result check_hamiltonian_file(const solution& sol, const model& m, double threshold);
/// d2H/du2 at one node as "second_order" judges it.
struct second_order_node {
    /// Every control is off its bounds by more than the check's margin; only
    /// then are the two figures below computed (else NaN and 0).
    bool interior = true;
    /// The smallest eigenvalue of d2H/du2, the largest over the node's control
    /// and the control moved by the check's control accuracy along each axis.
    double smallest = std::numeric_limits<double>::quiet_NaN();
    /// max |d2H/du2| at the node's control: the check's scale is its largest over the nodes.
    double largest_entry = 0.0;
};

/// d2H/du2 at state @p x, control @p u and costates @p lambda as "second_order" judges it.
[[nodiscard]] second_order_node second_order_at_node(const model& m, std::span<const double> x,
                                                     std::span<const double> u, std::span<const double> lambda);

/// "second_order": min d2H/du2 (smallest eigenvalue) at nodes with every control off its bounds.
[[nodiscard]] check_result check_second_order(const solution& sol, const model& m, double threshold);
/// "steering_law": file controls versus the model's optimal control from the
/// file's states and costates at interior nodes; value the max, in degrees.
[[nodiscard]] check_result check_steering_law(const solution& sol, const model& m, double threshold_deg);
/// "adjoint": costates propagated from the first node (lambda' = -dH/dx along the
/// propagated trajectory) versus the file's, relative to the largest file costate.
/// Phase p flies with @p kinds[p] (the feasibility witnesses' interpolants), made
/// by, and kept in, @p controls.
[[nodiscard]] check_result check_adjoint(const solution& sol, const model& m, const std::vector<interpolant_kind>& kinds,
                                         const integrator& integ, double threshold, interpolant_cache& controls);

/// "costate_reconstruction": the worst phase's residual of the reconstructed
/// costates, the larger of stationarity_residual and (H = 0 rule) hamiltonian_residual.
/// Skipped when not @p asked or when no phase was reconstructed; inconclusive
/// when a phase is not well_posed() under @p uncertainty_threshold or its
/// reconstruction failed, unless the residual fails.
[[nodiscard]] check_result
check_costate_reconstruction(const std::vector<std::optional<phase_costate_reconstruction>>& phases, bool asked,
                             double threshold, double uncertainty_threshold);

/// The Hamiltonian scale max(|F|, max_i |lambda_i . f_i|) of one phase.
[[nodiscard]] double hamiltonian_scale(const phase& ph, const model& m, double running_cost);

} // namespace ocpaudit
