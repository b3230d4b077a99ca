#pragma once
/// @file
/// State-transition matrices Phi(t, t0) = dx(t)/dx(t0) of a phase from the
/// variational equations Phi' = A(t) Phi, A = df/dx, integrated with the
/// state, and their use to attribute the final miss of a chained propagation
/// to the knots' jump errors and to each phase's own propagation error.
///
/// The STM is open loop: A = df/dx(x(t), u(t, x(t))) with the reconstructed
/// control held as a function of time along the propagated path. For the
/// node-value interpolants (lagrange, linear, pchip, cubic-spline) that is the
/// exact derivative of the flow; the steering interpolant feeds the state back
/// through the control law, a du/dx term this STM leaves out.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/propagator/chained_propagation.hpp"
#include "ocpaudit/propagator/integrator.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <Eigen/Core>

#include <span>
#include <string>
#include <vector>

namespace ocpaudit {

struct phase_transition {
    bool success = false;
    std::string message;
    Eigen::MatrixXd states;           ///< N x nx at the node times
    std::vector<Eigen::MatrixXd> stm; ///< N matrices nx x nx, Phi(t_i, t_0) (NaN past a failure)
    integration_stats stats;
};

/// [x; Phi]' = [f; A Phi] from (@p x0, I) at the phase's first time to every
/// node time, interval i with the step bound max_steps[i] (empty: settings.max_step
/// everywhere; see integrate_with_step_bounds). A is the model's
/// dynamics_jacobian, or central differences of dynamics() when the model has none.
/// @throws input_error when the shapes do not fit or nx > 32.
[[nodiscard]] phase_transition propagate_with_stm(const model& m, const phase& ph, const control_interpolant& u,
                                                  const integrator_settings& settings, const Eigen::VectorXd& x0,
                                                  std::span<const double> max_steps = {});

/// From the phase's own first node.
[[nodiscard]] phase_transition propagate_with_stm(const model& m, const phase& ph, const control_interpolant& u,
                                                  const integrator_settings& settings);

/// Linear account of the chained final miss d = x_chained(t_final) - x_solution(t_final).
/// With e_k the error of phase k propagated from its own first node (at its
/// last node, versus the solution), j_k the jump error of knot k
/// (knot_crossing::jump_error), J_k its jump Jacobian and Phi_k phase k's STM
/// (from its own first node, so about the solution):
///   d_k- = Phi_k d_(k-1)+ + e_k,  d_k+ = J_k d_k- + j_k,  d_(-1)+ = 0,
/// so d = sum_k G_k e_k + sum_k G_(k+1) Phi_(k+1) j_k with G_(P-1) = I and
/// G_(k-1) = G_k Phi_k J_(k-1): to first order in the errors.
struct miss_attribution {
    bool success = false;
    std::string message;
    Eigen::VectorXd actual;                           ///< chained final state - solution's final node
    Eigen::VectorXd predicted;                        ///< the sum of the contributions
    std::vector<Eigen::VectorXd> phase_errors;        ///< e_k, P entries
    std::vector<Eigen::VectorXd> phase_contributions; ///< G_k e_k, P entries
    std::vector<Eigen::VectorXd> knot_contributions;  ///< G_(k+1) Phi_(k+1) j_k, P - 1 entries
    std::vector<Eigen::MatrixXd> phase_stm;           ///< Phi_k(t_f, t_0), P entries
    std::vector<Eigen::MatrixXd> phase_gain;          ///< G_k = d(final state) / d(end of phase k), P entries
    std::vector<Eigen::MatrixXd> knot_gain;           ///< G_(k+1) Phi_(k+1) = d(final state) / d(j_k), P - 1 entries
    integration_stats stats;                          ///< of the STM propagations
};

/// Propagates every phase with its STM from its own first node (with the
/// knot-aware step bounds of @p chain) and combines them with @p chained's
/// jump errors and Jacobians. A failed propagation is success = false.
/// @throws input_error when the sizes of @p sol, @p controls and @p chained do not fit.
[[nodiscard]] miss_attribution attribute_final_miss(const model& m, const solution& sol,
                                                    std::span<const control_interpolant* const> controls,
                                                    const integrator_settings& settings,
                                                    const chain_settings& chain, const chained_result& chained);

} // namespace ocpaudit
