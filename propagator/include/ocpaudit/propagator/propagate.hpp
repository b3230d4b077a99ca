#pragma once
/// @file
/// Re-propagation of one phase from its first node with reconstructed controls.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/propagator/integrator.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

namespace ocpaudit {

struct phase_propagation {
    bool success = false;
    std::string message;
    Eigen::MatrixXd states;   ///< N x nx, propagated states at the node times
    integration_stats stats;
};

/// x' = f(x, u(t, x)) from the first node's state to every node time.
/// A failed integration is success = false with the integrator's message.
/// @throws input_error when the phase's shape does not fit @p m.
/// @p max_steps: empty, or a step bound per node interval (N - 1 entries, 0:
/// none), e.g. knot_aware_max_steps() of chained_propagation.hpp; each run of
/// equal bounds is one integrator call with that max_step.
[[nodiscard]] phase_propagation propagate_states(const model& m, const phase& ph, const control_interpolant& u,
                                                 const integrator& integ, std::span<const double> max_steps = {});

/// x' = f(x, u(t, x)) from the first node's state, as propagate_states, with the
/// states returned at @p times (ascending, times[0] the first node's time, every
/// entry within the phase) instead of the node times: a path sampled for a plot.
/// The result's states are times.size() x nx.
/// @throws input_error when the phase's shape does not fit @p m or @p times does
///         not start at the first node's time.
[[nodiscard]] phase_propagation propagate_states_at(const model& m, const phase& ph, const control_interpolant& u,
                                                    const integrator& integ, std::span<const double> times);

/// [x; lambda]' = [f; -dH/dx] from the first node's state and costates, to every
/// node time. Result states are N x 2 nx (states then costates). The control
/// is u(t, x) of @p u at the propagated x (a steering interpolant keeps using
/// the node costates' interpolant, not the propagated costates).
/// @throws input_error when the phase has no costates or its shape does not fit @p m.
[[nodiscard]] phase_propagation propagate_with_adjoint(const model& m, const phase& ph,
                                                       const control_interpolant& u, const integrator& integ,
                                                       std::span<const double> max_steps = {});

} // namespace ocpaudit
