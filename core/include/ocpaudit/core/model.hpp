#pragma once
/// @file
/// A dynamics model of an optimal-control problem: f(x, u), the Hamiltonian
/// H = F + lambda . f, its control derivatives, the costate dynamics and the
/// control law that minimises H (Pontryagin). Models are looked up by the id a
/// solution file names (see model_registry.hpp), so the checks never name one.

#include <span>
#include <string>
#include <vector>

namespace ocpaudit {

class model {
public:
    virtual ~model() = default;

    [[nodiscard]] virtual const std::string& id() const = 0;
    [[nodiscard]] virtual int nx() const = 0;
    [[nodiscard]] virtual int nu() const = 0;
    /// Component names in file order, e.g. {"r", "theta", "u", "v"}.
    [[nodiscard]] virtual const std::vector<std::string>& state_names() const = 0;
    [[nodiscard]] virtual const std::vector<std::string>& control_names() const = 0;
    [[nodiscard]] virtual const std::vector<std::string>& costate_names() const = 0;

    /// dx/dt = f(x, u). Hot path: no allocation.
    virtual void dynamics(std::span<const double> x, std::span<const double> u, std::span<double> dxdt) const = 0;
    /// df/dx at (x, u), nx x nx entries, row-major (jac[i * nx + j] = df_i/dx_j). Hot path: no allocation.
    /// @return false, leaving @p jac untouched, when the model has no analytic
    ///         Jacobian (the default); callers then difference dynamics().
    virtual bool dynamics_jacobian(std::span<const double> /*x*/, std::span<const double> /*u*/,
                                   std::span<double> /*jac*/) const
    {
        return false;
    }
    /// H = F + lambda . f(x, u).
    [[nodiscard]] virtual double hamiltonian(std::span<const double> x, std::span<const double> u,
                                             std::span<const double> lambda, double running_cost) const = 0;
    /// dlambda/dt = -dH/dx.
    virtual void costate_dynamics(std::span<const double> x, std::span<const double> u,
                                  std::span<const double> lambda, std::span<double> dlambda) const = 0;
    /// dH/du, nu entries.
    virtual void hamiltonian_gradient_u(std::span<const double> x, std::span<const double> u,
                                        std::span<const double> lambda, std::span<double> grad) const = 0;
    /// d2H/du2, nu x nu entries, row-major.
    virtual void hamiltonian_hessian_u(std::span<const double> x, std::span<const double> u,
                                       std::span<const double> lambda, std::span<double> hess) const = 0;
    /// The control minimising H over the admissible set (the steering law).
    virtual void optimal_control(std::span<const double> x, std::span<const double> lambda,
                                 std::span<double> u) const = 0;
    /// The derivatives of optimal_control at (x, lambda): du*/dx and du*/dlambda, nu x nx
    /// entries each, row-major (du_dx[c * nx + j] = du*_c/dx_j).
    /// @return false, leaving both untouched, when the model has no analytic derivative of
    ///         its steering law (the default) or it is not differentiable at (x, lambda).
    virtual bool optimal_control_jacobian(std::span<const double> /*x*/, std::span<const double> /*lambda*/,
                                          std::span<double> /*du_dx*/, std::span<double> /*du_dlambda*/) const
    {
        return false;
    }
    /// Box bounds of the controls, nu entries each.
    virtual void control_bounds(std::span<double> lower, std::span<double> upper) const = 0;
};

} // namespace ocpaudit
