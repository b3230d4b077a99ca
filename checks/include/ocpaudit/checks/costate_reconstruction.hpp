#pragma once
/// @file
/// Costates for a primal-only phase (states and controls, no costates): the
/// costates of the extremal closest to the file's trajectory, from the
/// first-order conditions the trajectory must meet.
///
/// The contract, per phase (multi-phase files are reconstructed one phase at a
/// time, each with its own lambda(t0): no knot condition joins them):
///
/// - The costate equation lambda' = -dH/dx(x(t), u(t), lambda) is linear and
///   homogeneous in lambda for every model (model.hpp: H = F + lambda . f with a
///   constant running cost F, 1 or 0, so dH/dx = (df/dx)^T lambda; F never
///   enters model::costate_dynamics). Hence lambda(t) = Phi(t, t0) lambda0, with
///   Phi' = -dH/dx(x(t), u(t), Phi) column by column, Phi(t0) = I, integrated by
///   the given integrator along the file's own trajectory: over each node
///   interval x(t) is the flow x' = f(x, u) out of that interval's first node
///   state (restarted at every node, so an infeasible file's drift never
///   accumulates). The first pass takes u(t) from the node controls as
///   @c controls reconstructs them; each refinement pass then takes u(t) from
///   the steering law at lambda = Phi lambda0 of the pass before plus the
///   Lagrange interpolant of the node controls' offsets from that law (0 where
///   |d2H/du2| is under 1e-6 of its largest node value, the law being undefined;
///   elsewhere u(t_i) = u_i: the law shapes the control between the nodes, as the
///   extremal's own control would, and the file's node controls are kept),
///   until lambda0 settles. The equations below use the file's node controls.
///   The reconstruction refuses (success = false) a model whose costate
///   equation or dH/du is not linear in lambda at the first node.
/// - Every node whose controls are all strictly inside their bounds (by 1e-6)
///   gives nu equations dH/du(x_i, u_i, Phi_i lambda0) = 0, linear in lambda0.
///   Nodes with a control on a bound give none (the minimum may sit there).
/// - Minimum time with free final time (cost minimum-time and
///   @c hamiltonian_zero set) adds H = F + (Phi_i lambda0) . f_i = 0 at every
///   node: an inhomogeneous system, the scale and sign fixed by F = 1 (the
///   normal case of the minimum principle, multiplier of F equal to 1).
/// - Otherwise (a Mayer cost, or a minimum-time problem whose events depend on
///   the times, where H(tf) != 0) the system is homogeneous: lambda0 is the
///   direction the equations leave free, scaled to |lambda0|_2 = 1, and of the
///   two signs the one under which the node controls minimise H (Pontryagin's
///   minimum principle; the other sign makes them maximise it): the sign with
///   the smaller sum over the nodes of H(u_i) - min_u H (the model's steering
///   law is the minimiser). A file's Mayer costates are so comparable only
///   after the same normalisation.
/// - Each row is scaled to unit norm and each column of the result to unit
///   norm before the SVD; determinacy is the ratio of singular values that says
///   whether lambda0 is fixed: sigma_min / sigma_max for the inhomogeneous
///   system, the second smallest over the largest for the homogeneous one
///   (the smallest belongs to the direction sought). The equations fix lambda0
///   to about their error over the determinacy (the first-order bound of a
///   least-squares solution): uncertainty = max(residuals, integrator rtol) /
///   determinacy. A reconstruction whose uncertainty exceeds what the caller
///   accepts is ill-posed: one guess of many, not an answer (well_posed()).
///
/// Numerical trouble (a failed integration, no equation) is success = false
/// with the reason; nothing here throws for it.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/propagator/integrator.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <Eigen/Core>

#include <span>
#include <string>

namespace ocpaudit {

struct costate_reconstruction_settings {
    integrator_settings integrator;                         ///< the audit's reference integrator
    interpolant_kind controls = interpolant_kind::lagrange; ///< u(t) between the nodes; steering is refused
    /// Minimum time only: add H = 0 at every node (free final time, F = 1).
    /// false when the events depend on the times (H(tf) = -nu . de/dtf, not 0).
    bool hamiltonian_zero = true;
};

enum class costate_scale_rule {
    hamiltonian_zero, ///< H = F + lambda . f = 0 with F = 1: scale and sign from the equations
    unit_norm         ///< |lambda0|_2 = 1, the sign that makes the node controls minimise H
};

[[nodiscard]] const char* to_string(costate_scale_rule rule);

struct phase_costate_reconstruction {
    bool success = false;
    std::string message;            ///< why not, when !success
    costate_scale_rule scale_rule = costate_scale_rule::unit_norm;
    Eigen::VectorXd initial;        ///< lambda(t0), nx
    Eigen::MatrixXd costates;       ///< N x nx, lambda(t_i) = Phi_i lambda0
    int interior_nodes = 0;         ///< nodes with every control off its bounds
    int stationarity_rows = 0;      ///< dH/du = 0 equations (interior_nodes * nu)
    int hamiltonian_rows = 0;       ///< H = 0 equations (N, or 0)
    /// max |dH/du| / max sum_j |lambda_j dH/du(e_j)| over the interior nodes:
    /// the stationarity left unmet, relative to the size of its terms.
    double stationarity_residual = 0.0;
    int stationarity_node = -1;     ///< where it is largest
    /// max |H| / max(|F|, max |lambda . f|) over the nodes (hamiltonian_zero rule; NaN otherwise).
    double hamiltonian_residual = 0.0;
    int hamiltonian_node = -1;      ///< where it is largest
    double determinacy = 0.0;       ///< see the file comment; 0 when too few equations
    /// max(stationarity_residual, hamiltonian_residual, integrator rtol) / determinacy:
    /// about how well lambda0 is known, relative (infinite when determinacy is 0).
    double uncertainty = 0.0;
    /// unit_norm only: sum over the nodes of H(u_i) - min_u H for the chosen and
    /// the other sign, relative to max |lambda . f| (NaN for hamiltonian_zero).
    double minimum_principle_gap = 0.0;
    double other_sign_gap = 0.0;
    /// Refinement passes run (the law steering between the nodes) and the
    /// relative change of lambda0 in the last one.
    int refinements = 0;
    double refinement_change = 0.0;
    integration_stats stats;
};

/// The reconstruction succeeded, its uncertainty is at most @p uncertainty_limit
/// and (unit-norm rule) the minimum principle fixed its sign: the costates are
/// an answer rather than one of many.
[[nodiscard]] bool well_posed(const phase_costate_reconstruction& r, double uncertainty_limit);

/// Reconstructs the costates of @p ph (its own costates, if any, are ignored)
/// for a solution of cost @p cost; @p max_steps as propagate_states takes them.
/// @throws input_error when the phase's shape does not fit @p m or @p settings
///         asks for the steering interpolant.
[[nodiscard]] phase_costate_reconstruction reconstruct_phase_costates(const model& m, const phase& ph, cost_kind cost,
                                                                      const costate_reconstruction_settings& settings,
                                                                      std::span<const double> max_steps = {});

} // namespace ocpaudit
