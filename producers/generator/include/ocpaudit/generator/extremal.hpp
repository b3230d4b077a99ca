#pragma once
/// @file
/// Extremals of the planar solar-sail minimum-time problem: states and costates
/// integrated together (8 ODEs), x' = f(x, u*), lambda' = -dH/dx(x, u*, lambda),
/// with u* = argmin_u H(x, u, lambda) the model's steering law (Pontryagin).

#include "ocpaudit/core/sail2d_polar.hpp"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace ocpaudit::generator {

/// [r, theta, u, v, lambda_r, lambda_theta, lambda_u, lambda_v].
using extremal_state = std::array<double, 8>;

/// Settings of the controlled Runge-Kutta-Fehlberg 7(8) integration.
struct integration_settings {
    /// NOTE: 1e-13 absolute and relative per step keeps the global error of r, u,
    /// v near 1e-12 over the ~7 TU of a rendezvous (double precision leaves about
    /// three digits of room for the accumulation).
    double abs_tol = 1e-13;
    double rel_tol = 1e-13;
    double initial_step = 1e-3;  ///< TU; the controller adapts it at once
    long max_steps = 200'000;    ///< between two requested times, then the integration fails
};

/// The right-hand side of the 8 ODEs for odeint.
class extremal_system {
public:
    explicit extremal_system(const sail2d_polar& model) : m_model(model) {}
    void operator()(const extremal_state& y, extremal_state& dydt, double t) const;

private:
    const sail2d_polar& m_model;
};

/// Outcome of a propagation: either every requested sample, or the reason it failed.
template <class State>
struct sampled_propagation {
    bool ok = false;
    std::string failure;        ///< empty when ok
    std::vector<State> samples; ///< one per requested time when ok
};
using propagation_result = sampled_propagation<extremal_state>;

/// Integrates from times[0] and returns the state at each of @p times (ascending)
/// by stepping exactly onto each of them, never by interpolation.
/// A non-finite state or r <= 0 is a failure, not an exception.
[[nodiscard]] propagation_result propagate_extremal(const sail2d_polar& model, const extremal_state& y0,
                                                    std::span<const double> times,
                                                    const integration_settings& settings = {});

/// alpha = optimal_control(x, lambda) of the model at @p y.
[[nodiscard]] double steering_angle(const sail2d_polar& model, const extremal_state& y);
/// H = 1 + lambda . f(x, alpha*) at @p y (minimum time, F = 1).
[[nodiscard]] double minimum_time_hamiltonian(const sail2d_polar& model, const extremal_state& y);

} // namespace ocpaudit::generator
