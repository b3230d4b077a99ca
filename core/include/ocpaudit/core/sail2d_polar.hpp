#pragma once
/// @file
/// Planar solar sail in polar coordinates (Stevens 2002, chapter III, eq. 2):
/// x = [r, theta, u, v], u = [alpha], -pi/2 <= alpha <= pi/2,
///   r' = u, theta' = v / r,
///   u' = v^2/r - mu/r^2 + beta mu cos^3(alpha)/r^2,
///   v' = -u v/r + beta mu cos^2(alpha) sin(alpha)/r^2.
/// With beta = 0 it is the Kepler problem. Geometry: the ecliptic plane (z = 0),
/// position r (cos theta, sin theta, 0), velocity u r_hat + v theta_hat.

#include "ocpaudit/core/model.hpp"

namespace ocpaudit {

class sail2d_polar final : public model {
public:
    inline static const std::string model_id = "sail2d-polar";

    sail2d_polar(double beta, double mu);

    [[nodiscard]] const model_capabilities& capabilities() const override;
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
    /// The dynamics at the law's angle with the sail's cos and sin taken from
    /// the law's T (1 / sqrt(1 + T^2) and T / sqrt(1 + T^2)): no atan to an
    /// angle and no sincos of it.
    void dynamics_under_law(std::span<const double> x, std::span<const double> lambda,
                            std::span<double> dxdt) const override;
    void control_bounds(std::span<double> lower, std::span<double> upper) const override;
    /// The angle between the sail normals (cos alpha, sin alpha) as lines, rad:
    /// |alpha1 - alpha2| modulo pi, so edge-on at -pi/2 and +pi/2 is one sail.
    [[nodiscard]] double control_distance(std::span<const double> x, std::span<const double> u1,
                                          std::span<const double> u2) const override;
    [[nodiscard]] cartesian_state to_cartesian(std::span<const double> x) const override;
    /// The planar state of @p c projected on the ecliptic (z ignored), theta on the
    /// branch nearest reference[1].
    void from_cartesian(const cartesian_state& c, std::span<const double> reference,
                        std::span<double> x) const override;
    /// r in [0.5, 2] DU, theta in [0, 2 pi), u in [-0.3, 0.3], v in [0.5, 1.5] VU.
    void typical_states(std::span<double> lower, std::span<double> upper) const override;
    /// r <= 0 (the origin, where gravity and the sail's 1/r^2 are singular and the
    /// polar angle is undefined) is outside.
    [[nodiscard]] std::optional<state_domain_violation> outside_domain(std::span<const double> x) const override;

    [[nodiscard]] double beta() const { return m_beta; }
    [[nodiscard]] double mu() const { return m_mu; }

private:
    /// dx/dt with the sail normal (cos alpha, sin alpha) = (@p c, @p s).
    void dynamics_at(std::span<const double> x, double c, double s, std::span<double> dxdt) const;

    double m_beta;
    double m_mu;
};

} // namespace ocpaudit
