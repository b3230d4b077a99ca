#pragma once
/// @file
/// Planar solar sail in polar coordinates (Stevens 2002, chapter III, eq. 2):
/// x = [r, theta, u, v], u = [alpha], -pi/2 <= alpha <= pi/2,
///   r' = u, theta' = v / r,
///   u' = v^2/r - mu/r^2 + beta mu cos^3(alpha)/r^2,
///   v' = -u v/r + beta mu cos^2(alpha) sin(alpha)/r^2.
/// With beta = 0 it is the Kepler problem.

#include "ocpaudit/core/model.hpp"

namespace ocpaudit {

class sail2d_polar final : public model {
public:
    inline static const std::string model_id = "sail2d-polar";

    sail2d_polar(double beta, double mu);

    [[nodiscard]] const std::string& id() const override { return model_id; }
    [[nodiscard]] int nx() const override { return 4; }
    [[nodiscard]] int nu() const override { return 1; }
    [[nodiscard]] const std::vector<std::string>& state_names() const override;
    [[nodiscard]] const std::vector<std::string>& control_names() const override;
    [[nodiscard]] const std::vector<std::string>& costate_names() const override;

    void dynamics(std::span<const double> x, std::span<const double> u, std::span<double> dxdt) const override;
    /// Analytic df/dx; always returns true.
    bool dynamics_jacobian(std::span<const double> x, std::span<const double> u,
                           std::span<double> jac) const override;
    [[nodiscard]] double hamiltonian(std::span<const double> x, std::span<const double> u,
                                     std::span<const double> lambda, double running_cost) const override;
    void costate_dynamics(std::span<const double> x, std::span<const double> u, std::span<const double> lambda,
                          std::span<double> dlambda) const override;
    void hamiltonian_gradient_u(std::span<const double> x, std::span<const double> u,
                                std::span<const double> lambda, std::span<double> grad) const override;
    void hamiltonian_hessian_u(std::span<const double> x, std::span<const double> u,
                               std::span<const double> lambda, std::span<double> hess) const override;
    /// Tangent steering law (thesis eq. 3): dH/dalpha = 0 gives
    /// 2 lambda_v T^2 + 3 lambda_u T - lambda_v = 0 with T = tan(alpha); of the two
    /// roots and the edge-on bounds alpha = +-pi/2, the one with the least H.
    void optimal_control(std::span<const double> x, std::span<const double> lambda,
                         std::span<double> u) const override;
    /// du*/dx = 0 (the law sees only lambda_u and lambda_v); du*/dlambda by implicit
    /// differentiation of dH/dalpha = 0 written without the cos(alpha) factor (smooth
    /// through edge-on, where the law passes from -pi/2 to pi/2 continuously modulo pi).
    /// False where lambda_u = lambda_v = 0 (the law is undefined there).
    bool optimal_control_jacobian(std::span<const double> x, std::span<const double> lambda,
                                  std::span<double> du_dx, std::span<double> du_dlambda) const override;
    void control_bounds(std::span<double> lower, std::span<double> upper) const override;

    [[nodiscard]] double beta() const { return m_beta; }
    [[nodiscard]] double mu() const { return m_mu; }

private:
    double m_beta;
    double m_mu;
};

} // namespace ocpaudit
