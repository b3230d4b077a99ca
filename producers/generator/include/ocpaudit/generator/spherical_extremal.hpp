#pragma once
/// @file
/// Extremals of the 3-D solar-sail minimum-time problem (model sail3d-spherical):
/// states and costates integrated together (12 ODEs), x' = f(x, u*),
/// lambda' = -dH/dx(x, u*, lambda), with u* = (alpha, delta) the model's
/// optimal_control, the global minimiser of H. Integrated as extremal.hpp's
/// planar extremals (controlled RKF78, integration_settings), never with
/// ocpaudit's propagator.

#include "ocpaudit/core/sail3d_spherical.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/generator/extremal.hpp"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace ocpaudit::generator {

/// [r, theta, phi, v_r, omega_theta, omega_phi, lambda_r, ..., lambda_omega_phi].
using spherical_extremal_state = std::array<double, 12>;

/// The right-hand side of the 12 ODEs for odeint.
class spherical_extremal_system {
public:
    explicit spherical_extremal_system(const sail3d_spherical& model) : m_model(model) {}
    void operator()(const spherical_extremal_state& y, spherical_extremal_state& dydt, double t) const;

private:
    const sail3d_spherical& m_model;
};

/// Outcome of a propagation: every requested sample, or the reason it failed.
using spherical_propagation_result = sampled_propagation<spherical_extremal_state>;

/// Integrates from times[0] and returns the state at each of @p times (ascending),
/// stepping exactly onto each. Leaving the model's domain (r <= 0, |phi| >= pi/2)
/// or a non-finite value is a failure, not an exception.
[[nodiscard]] spherical_propagation_result propagate_spherical_extremal(const sail3d_spherical& model,
                                                                        const spherical_extremal_state& y0,
                                                                        std::span<const double> times,
                                                                        const integration_settings& settings = {});

/// (alpha, delta) = optimal_control(x, lambda) at @p y. Where the velocity
/// costates vanish (a flyby's tf), continued by the left limit: the law applied
/// to (lambda_position, dH/dv) (see the .cpp).
[[nodiscard]] std::array<double, 2> spherical_steering(const sail3d_spherical& model,
                                                       const spherical_extremal_state& y);
/// H = 1 + lambda . f(x, u*) at @p y (minimum time).
[[nodiscard]] double spherical_hamiltonian(const sail3d_spherical& model, const spherical_extremal_state& y);

/// A phase of the file from the extremal's @p samples at @p times (one each):
/// states, the steering law's controls, costates and H at every node.
[[nodiscard]] phase spherical_phase(const sail3d_spherical& model, const Eigen::VectorXd& times,
                                    const std::vector<spherical_extremal_state>& samples);

} // namespace ocpaudit::generator
