#pragma once
/// @file
/// Three-dimensional solar sail in spherical coordinates (Stevens 2002,
/// chapter IV, eq. 23/28): x = [r, theta, phi, v_r, omega_theta, omega_phi]
/// (theta the longitude, phi the latitude above the ecliptic), u = [alpha, delta]
/// (cone angle in [0, pi/2], clock angle in [-pi, pi), periodic), a = beta mu / r^2:
///   r' = v_r, theta' = omega_theta, phi' = omega_phi,
///   v_r' = r omega_theta^2 cos^2 phi + r omega_phi^2 - mu/r^2 + a cos^3 alpha,
///   omega_theta' = [2 omega_theta (r omega_phi sin phi - v_r cos phi)
///                   + a cos^2 alpha sin alpha sin delta] / (r cos phi),
///   omega_phi' = [-2 v_r omega_phi + a cos^2 alpha sin alpha cos delta] / r
///                - omega_theta^2 sin phi cos phi.
/// The sail normal in the local frame (e_r, e_theta east, e_phi north) is
/// n = (cos alpha, sin alpha sin delta, sin alpha cos delta) and the sail's
/// acceleration a cos^2 alpha n. With beta = 0 it is the Kepler problem.
/// Geometry: position r (cos phi cos theta, cos phi sin theta, sin phi), velocity
/// v_r e_r + r cos phi omega_theta e_theta + r omega_phi e_phi. Singular at r = 0
/// and at the poles cos phi = 0 (outside_domain says so).

#include "ocpaudit/core/model.hpp"

namespace ocpaudit {

class sail3d_spherical final : public model {
public:
    inline static const std::string model_id = "sail3d-spherical";

    sail3d_spherical(double beta, double mu);

    [[nodiscard]] const model_capabilities& capabilities() const override;
    [[nodiscard]] const std::string& id() const override { return model_id; }
    [[nodiscard]] int nx() const override { return 6; }
    [[nodiscard]] int nu() const override { return 2; }
    [[nodiscard]] const std::vector<std::string>& state_names() const override;
    [[nodiscard]] const std::vector<std::string>& control_names() const override;
    [[nodiscard]] const std::vector<std::string>& costate_names() const override;

    void dynamics(std::span<const double> x, std::span<const double> u, std::span<double> dxdt) const override;
    /// Analytic df/dx; always returns true.
    bool dynamics_jacobian(std::span<const double> x, std::span<const double> u,
                           std::span<double> jac) const override;
    [[nodiscard]] double hamiltonian(std::span<const double> x, std::span<const double> u,
                                     std::span<const double> lambda, double running_cost) const override;
    /// -dH/dx = -(df/dx)^T lambda (H's running cost does not depend on x).
    void costate_dynamics(std::span<const double> x, std::span<const double> u, std::span<const double> lambda,
                          std::span<double> dlambda) const override;
    void hamiltonian_gradient_u(std::span<const double> x, std::span<const double> u,
                                std::span<const double> lambda, std::span<double> grad) const override;
    void hamiltonian_hessian_u(std::span<const double> x, std::span<const double> u,
                               std::span<const double> lambda, std::span<double> hess) const override;
    /// The global minimiser of H over alpha in [0, pi/2], delta in [-pi, pi)
    /// (thesis eq. 29 and 31, their signs settled by minimising). The control
    /// part of H is a cos^2 alpha (p_r cos alpha + sin alpha (p_t sin delta +
    /// p_n cos delta)) with p = (lambda_v_r, lambda_omega_theta / (r cos phi),
    /// lambda_omega_phi / r). For alpha > 0 the clock minimising is
    /// delta = atan2(-p_t, -p_n), leaving cos^2 alpha (p_r cos alpha - q sin alpha),
    /// q = |(p_t, p_n)|; with T = tan alpha its stationary points are the roots of
    /// 2 q T^2 - 3 p_r T - q = 0, of which one is positive; it is compared with
    /// both ends (alpha = 0: p_r; alpha = pi/2: 0). NOTE: at q = 0 the clock does
    /// not enter H and delta = 0 is returned; at alpha = 0 it does not enter the
    /// sail normal either.
    void optimal_control(std::span<const double> x, std::span<const double> lambda,
                         std::span<double> u) const override;
    /// The dynamics at the law's control with the sail's trigonometry taken from
    /// the law's own algebra: cos alpha = 1 / sqrt(1 + T^2), sin alpha = T cos alpha,
    /// (sin delta, cos delta) = -(p_t, p_n) / q; no atan, atan2 or sincos of the
    /// controls. Edge-on (alpha = pi/2) it is dynamics() at the law's control.
    void dynamics_under_law(std::span<const double> x, std::span<const double> lambda,
                            std::span<double> dxdt) const override;
    void control_bounds(std::span<double> lower, std::span<double> upper) const override;
    /// The angle between the sail normals n(alpha, delta) as lines, rad, in
    /// [0, pi/2]: the clock angle does not matter at alpha = 0, and edge-on sails
    /// at delta and delta + pi are one sail.
    [[nodiscard]] double control_distance(std::span<const double> x, std::span<const double> u1,
                                          std::span<const double> u2) const override;
    [[nodiscard]] cartesian_state to_cartesian(std::span<const double> x) const override;
    /// theta on the branch nearest reference[1]; phi = atan2(z, hypot(x, y)) in
    /// [-pi/2, pi/2]. @throws input_error at the origin or on the z axis, where
    /// the coordinates are singular.
    void from_cartesian(const cartesian_state& c, std::span<const double> reference,
                        std::span<double> x) const override;
    /// r <= 0 or |phi| >= pi/2 (cos phi <= 0): the coordinates are singular there.
    [[nodiscard]] std::optional<state_domain_violation> outside_domain(std::span<const double> x) const override;
    /// r in [0.8, 1.8] DU, theta in [0, 2 pi), phi in [-0.4, 0.4] rad, v_r in
    /// [-0.3, 0.3] VU, omega_theta in [0.4, 1.2], omega_phi in [-0.2, 0.2] rad/TU
    /// (the Earth-Mars band; the planar model's lowest angular momentum, 0.25).
    void typical_states(std::span<double> lower, std::span<double> upper) const override;

    [[nodiscard]] double beta() const { return m_beta; }
    [[nodiscard]] double mu() const { return m_mu; }

private:
    /// dynamics() with the controls' cos and sin given: c = cos alpha, s = sin alpha,
    /// sd = sin delta, cd = cos delta.
    void dynamics_at(std::span<const double> x, double c, double s, double sd, double cd,
                     std::span<double> dxdt) const;

    double m_beta;
    double m_mu;
};

} // namespace ocpaudit
