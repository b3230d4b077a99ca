#pragma once
/// @file
/// Planar solar sail with a rate-limited sail angle (Stevens 2002, III.E:
/// "inertia" in the controls): the sail angle alpha of sail2d-polar becomes a
/// state and its rate the control.
/// x = [r, theta, u, v, alpha], u = [alpha_dot], |alpha_dot| <= alpha_dot_max,
///   r' = u, theta' = v / r,
///   u' = v^2/r - mu/r^2 + beta mu cos^3(alpha)/r^2,
///   v' = -u v/r + beta mu cos^2(alpha) sin(alpha)/r^2,
///   alpha' = alpha_dot.
/// The first four are sail2d-polar's with alpha read from the state (the model
/// evaluates them through sail2d_polar, so the two cannot drift apart).
/// H = F + lambda . f is affine in alpha_dot, H = H_0(x, lambda) + lambda_alpha
/// alpha_dot: d2H/du2 = 0, the minimum is bang-bang on the switching function
/// lambda_alpha or singular where it vanishes, and Legendre-Clebsch does not
/// apply (capabilities().control_enters_linearly). NOTE: |alpha| <= pi/2 (the
/// sail facing the Sun) is a path constraint of a problem, not of the model:
/// the model neither enforces nor reports it. Geometry: as sail2d-polar, from
/// r, theta, u, v; alpha is not a place, so from_cartesian takes it from the
/// reference state.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"

namespace ocpaudit {

class sail2d_rate final : public model {
public:
    inline static const std::string model_id = "sail2d-rate";

    /// NOTE: the switching function lambda_alpha is read as zero (a singular
    /// arc) when |lambda_alpha| <= this times the largest |lambda_i|. Costates
    /// are defined up to a positive factor, so only a relative size means
    /// anything; 1e-12 is a few thousand ulps of the costate scale, the rounding
    /// a producer's double-precision costates carry where lambda_alpha vanishes
    /// analytically. It only keeps rounding from reading as a bang; it does not
    /// detect a singular arc of a direct method's solution, whose lambda_alpha is
    /// off zero by its discretisation error (see optimal_control).
    static constexpr double singular_arc_tolerance = 1e-12;

    /// @throws input_error unless alpha_dot_max > 0 (the bounds would be empty).
    sail2d_rate(double beta, double mu, double alpha_dot_max);

    [[nodiscard]] const model_capabilities& capabilities() const override;
    [[nodiscard]] const std::string& id() const override { return model_id; }
    [[nodiscard]] int nx() const override { return 5; }
    [[nodiscard]] int nu() const override { return 1; }
    [[nodiscard]] const std::vector<std::string>& state_names() const override;
    [[nodiscard]] const std::vector<std::string>& control_names() const override;
    [[nodiscard]] const std::vector<std::string>& costate_names() const override;

    void dynamics(std::span<const double> x, std::span<const double> u, std::span<double> dxdt) const override;
    /// Analytic df/dx (sail2d-polar's block and the thrust's alpha column); always returns true.
    bool dynamics_jacobian(std::span<const double> x, std::span<const double> u,
                           std::span<double> jac) const override;
    [[nodiscard]] double hamiltonian(std::span<const double> x, std::span<const double> u,
                                     std::span<const double> lambda, double running_cost) const override;
    /// sail2d-polar's costate equations for lambda_r .. lambda_v, and
    /// lambda_alpha' = -dH/dalpha, sail2d-polar's -dH/dalpha at alpha = x[4].
    void costate_dynamics(std::span<const double> x, std::span<const double> u, std::span<const double> lambda,
                          std::span<double> dlambda) const override;
    /// dH/dalpha_dot = lambda_alpha (the switching function).
    void hamiltonian_gradient_u(std::span<const double> x, std::span<const double> u,
                                std::span<const double> lambda, std::span<double> grad) const override;
    /// d2H/dalpha_dot2 = 0.
    void hamiltonian_hessian_u(std::span<const double> x, std::span<const double> u,
                               std::span<const double> lambda, std::span<double> hess) const override;
    /// Bang-bang: alpha_dot = -alpha_dot_max sign(lambda_alpha), the minimiser of
    /// the affine H over [-alpha_dot_max, alpha_dot_max]. Where |lambda_alpha| <=
    /// singular_arc_tolerance max |lambda_i| every admissible alpha_dot minimises
    /// H (a singular arc) and 0 is returned. NOTE: the singular control is not
    /// determined by the minimum principle alone: it follows from keeping
    /// lambda_alpha = 0 along the arc (its time derivatives vanish too), which a
    /// pointwise law cannot see; 0 is a placeholder, not the singular control.
    void optimal_control(std::span<const double> x, std::span<const double> lambda,
                         std::span<double> u) const override;
    /// [-alpha_dot_max, alpha_dot_max].
    void control_bounds(std::span<double> lower, std::span<double> upper) const override;
    /// |alpha_dot1 - alpha_dot2|, rad/TU: the difference of the sail's turning
    /// rates (not an angle; the steering-law check prints it in deg/TU).
    [[nodiscard]] double control_distance(std::span<const double> x, std::span<const double> u1,
                                          std::span<const double> u2) const override;
    [[nodiscard]] cartesian_state to_cartesian(std::span<const double> x) const override;
    /// sail2d-polar's r, theta, u, v (theta on the branch nearest reference[1]);
    /// alpha = reference[4], which the position and velocity do not fix.
    void from_cartesian(const cartesian_state& c, std::span<const double> reference,
                        std::span<double> x) const override;
    /// sail2d-polar's box for r, theta, u, v; alpha in [-pi/2, pi/2], the sail's range.
    void typical_states(std::span<double> lower, std::span<double> upper) const override;

    [[nodiscard]] double beta() const { return m_planar.beta(); }
    [[nodiscard]] double mu() const { return m_planar.mu(); }
    [[nodiscard]] double alpha_dot_max() const { return m_alpha_dot_max; }

private:
    sail2d_polar m_planar;
    double m_alpha_dot_max;
};

} // namespace ocpaudit
