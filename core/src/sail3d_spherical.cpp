#include "ocpaudit/core/sail3d_spherical.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace ocpaudit {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double half_pi = 0.5 * pi;

/// The sail normal in the local frame (e_r, e_theta, e_phi).
Eigen::Vector3d sail_normal(double alpha, double delta)
{
    const double s = std::sin(alpha);
    return {std::cos(alpha), s * std::sin(delta), s * std::cos(delta)};
}

} // namespace

sail3d_spherical::sail3d_spherical(double beta, double mu) : m_beta(beta), m_mu(mu) {}

const model_capabilities& sail3d_spherical::capabilities() const
{
    // NOTE: the clock angle is periodic (period 2 pi over [-pi, pi)); the cone
    // angle is not (alpha and -alpha are different sails; its bounds are 0 and pi/2).
    static const model_capabilities caps{
        .geometry = true,
        .control_periods = {0.0, 2.0 * pi},
        .control_enters_linearly = false,
        .state_units = {"DU", "rad", "rad", "VU", "rad/TU", "rad/TU"},
        .control_units = {"rad", "rad"},
        .control_metric = "angle between the sail normals",
    };
    return caps;
}

const std::vector<std::string>& sail3d_spherical::state_names() const
{
    static const std::vector<std::string> names{"r", "theta", "phi", "v_r", "omega_theta", "omega_phi"};
    return names;
}
const std::vector<std::string>& sail3d_spherical::control_names() const
{
    static const std::vector<std::string> names{"alpha", "delta"};
    return names;
}
const std::vector<std::string>& sail3d_spherical::costate_names() const
{
    static const std::vector<std::string> names{"lambda_r",   "lambda_theta",       "lambda_phi",
                                                "lambda_v_r", "lambda_omega_theta", "lambda_omega_phi"};
    return names;
}

void sail3d_spherical::dynamics(std::span<const double> x, std::span<const double> u, std::span<double> dxdt) const
{
    dynamics_at(x, std::cos(u[0]), std::sin(u[0]), std::sin(u[1]), std::cos(u[1]), dxdt);
}

void sail3d_spherical::dynamics_at(std::span<const double> x, double c, double s, double sd, double cd,
                                   std::span<double> dxdt) const
{
    const double r = x[0], phi = x[2], vr = x[3], wt = x[4], wp = x[5];
    const double cp = std::cos(phi), sp = std::sin(phi);
    const double inv_r = 1.0 / r, a = m_beta * m_mu * inv_r * inv_r, ac2s = a * c * c * s;
    dxdt[0] = vr;
    dxdt[1] = wt;
    dxdt[2] = wp;
    dxdt[3] = r * wt * wt * cp * cp + r * wp * wp - m_mu * inv_r * inv_r + a * c * c * c;
    dxdt[4] = (2.0 * wt * (r * wp * sp - vr * cp) + ac2s * sd) / (r * cp);
    dxdt[5] = (-2.0 * vr * wp + ac2s * cd) * inv_r - wt * wt * sp * cp;
}

bool sail3d_spherical::dynamics_jacobian(std::span<const double> x, std::span<const double> u,
                                         std::span<double> jac) const
{
    const double r = x[0], phi = x[2], vr = x[3], wt = x[4], wp = x[5];
    const double cp = std::cos(phi), sp = std::sin(phi), tp = sp / cp;
    const double c = std::cos(u[0]), s = std::sin(u[0]), sd = std::sin(u[1]), cd = std::cos(u[1]);
    const double inv_r = 1.0 / r, inv_r2 = inv_r * inv_r, a = m_beta * m_mu * inv_r2, ac2s = a * c * c * s;
    std::fill(jac.begin(), jac.begin() + 36, 0.0);
    const auto at = [&](int i, int j) -> double& { return jac[static_cast<std::size_t>(i * 6 + j)]; };
    // columns: 0 r, 1 theta, 2 phi, 3 v_r, 4 omega_theta, 5 omega_phi (theta is cyclic)
    at(0, 3) = 1.0;
    at(1, 4) = 1.0;
    at(2, 5) = 1.0;
    // v_r' = r wt^2 cp^2 + r wp^2 - mu/r^2 + a c^3, a ~ 1/r^2
    at(3, 0) = wt * wt * cp * cp + wp * wp + 2.0 * m_mu * inv_r2 * inv_r - 2.0 * a * c * c * c * inv_r;
    at(3, 2) = -2.0 * r * wt * wt * cp * sp;
    at(3, 4) = 2.0 * r * wt * cp * cp;
    at(3, 5) = 2.0 * r * wp;
    // omega_theta' = 2 wt wp tan(phi) - 2 wt v_r / r + a c^2 s sd / (r cp)
    at(4, 0) = 2.0 * wt * vr * inv_r2 - 3.0 * ac2s * sd * inv_r2 / cp;
    at(4, 2) = 2.0 * wt * wp / (cp * cp) + ac2s * sd * inv_r * sp / (cp * cp);
    at(4, 3) = -2.0 * wt * inv_r;
    at(4, 4) = 2.0 * wp * tp - 2.0 * vr * inv_r;
    at(4, 5) = 2.0 * wt * tp;
    // omega_phi' = -2 v_r wp / r + a c^2 s cd / r - wt^2 sp cp
    at(5, 0) = 2.0 * vr * wp * inv_r2 - 3.0 * ac2s * cd * inv_r2;
    at(5, 2) = -wt * wt * (cp * cp - sp * sp);
    at(5, 3) = -2.0 * wp * inv_r;
    at(5, 4) = -2.0 * wt * sp * cp;
    at(5, 5) = -2.0 * vr * inv_r;
    return true;
}

double sail3d_spherical::hamiltonian(std::span<const double> x, std::span<const double> u,
                                     std::span<const double> lambda, double running_cost) const
{
    std::array<double, 6> f{};
    dynamics(x, u, f);
    double h = running_cost;
    for (std::size_t i = 0; i < 6; ++i) h += lambda[i] * f[i];
    return h;
}

void sail3d_spherical::costate_dynamics(std::span<const double> x, std::span<const double> u,
                                        std::span<const double> lambda, std::span<double> dlambda) const
{
    std::array<double, 36> jac{};
    dynamics_jacobian(x, u, jac);
    for (std::size_t j = 0; j < 6; ++j) {
        double dh = 0.0;
        for (std::size_t i = 0; i < 6; ++i) dh += lambda[i] * jac[i * 6 + j];
        dlambda[j] = -dh;
    }
}

namespace {

/// The control part of H over a = beta mu / r^2: g = c^2 (p_r c + s (p_t sd + p_n cd)).
struct sail_costates {
    double p_r, p_t, p_n;
};

sail_costates sail_costates_of(std::span<const double> x, std::span<const double> lambda)
{
    const double r = x[0], cp = std::cos(x[2]);
    return {lambda[3], lambda[4] / (r * cp), lambda[5] / r};
}

/// The law's cone: which of the two ends or the interior root has the least
/// g(alpha) = cos^2 alpha (p_r cos alpha - q sin alpha) = (p_r - q T) / (1 + T^2)^(3/2),
/// T = tan alpha.
struct cone_choice {
    enum class kind { sunward, edge_on, interior } which = kind::sunward;
    double tan = 0.0;    ///< interior: T
    double secant = 1.0; ///< interior: sqrt(1 + T^2)
};

cone_choice choose_cone(double pr, double q)
{
    cone_choice out;
    double best_g = pr; // alpha = 0
    if (0.0 < best_g) {
        out.which = cone_choice::kind::edge_on; // g = 0
        best_g = 0.0;
    }
    if (q > 0.0) {
        // NOTE: 2 q T^2 - 3 p_r T - q = 0: the roots' product is -1/2, so one is
        // positive; of the two forms of it, the one without cancellation.
        const double disc = std::sqrt(9.0 * pr * pr + 8.0 * q * q);
        const double t = pr >= 0.0 ? (3.0 * pr + disc) / (4.0 * q) : 2.0 * q / (disc - 3.0 * pr);
        const double w = 1.0 + t * t;
        const double secant = std::sqrt(w);
        const double g = (pr - q * t) / (w * secant);
        if (g < best_g) out = {cone_choice::kind::interior, t, secant};
    }
    return out;
}

/// The law's clock: atan2(-p_t, -p_n), in [-pi, pi); 0 where it does not enter H (q = 0).
double clock_angle(double pt, double pn, double q)
{
    double delta = q > 0.0 ? std::atan2(-pt, -pn) : 0.0;
    if (delta >= pi) delta = -pi; // atan2's +pi is the admissible -pi
    return delta;
}

} // namespace

void sail3d_spherical::hamiltonian_gradient_u(std::span<const double> x, std::span<const double> u,
                                              std::span<const double> lambda, std::span<double> grad) const
{
    const auto [pr, pt, pn] = sail_costates_of(x, lambda);
    const double c = std::cos(u[0]), s = std::sin(u[0]), sd = std::sin(u[1]), cd = std::cos(u[1]);
    const double a = m_beta * m_mu / (x[0] * x[0]);
    const double p = pt * sd + pn * cd, dp = pt * cd - pn * sd;
    grad[0] = a * (-3.0 * pr * c * c * s + p * (c * c * c - 2.0 * c * s * s));
    grad[1] = a * c * c * s * dp;
}

void sail3d_spherical::hamiltonian_hessian_u(std::span<const double> x, std::span<const double> u,
                                             std::span<const double> lambda, std::span<double> hess) const
{
    const auto [pr, pt, pn] = sail_costates_of(x, lambda);
    const double c = std::cos(u[0]), s = std::sin(u[0]), sd = std::sin(u[1]), cd = std::cos(u[1]);
    const double a = m_beta * m_mu / (x[0] * x[0]);
    const double p = pt * sd + pn * cd, dp = pt * cd - pn * sd;
    hess[0] = a * (pr * (6.0 * c * s * s - 3.0 * c * c * c) + p * (2.0 * s * s * s - 7.0 * s * c * c));
    hess[1] = a * (c * c * c - 2.0 * c * s * s) * dp;
    hess[2] = hess[1];
    hess[3] = -a * c * c * s * p;
}

void sail3d_spherical::optimal_control(std::span<const double> x, std::span<const double> lambda,
                                       std::span<double> u) const
{
    const auto [pr, pt, pn] = sail_costates_of(x, lambda);
    const double q = std::hypot(pt, pn);
    // NOTE: at q = 0 the clock does not enter H; delta = 0 (the normal tilted north).
    const cone_choice cone = choose_cone(pr, q);
    switch (cone.which) {
    case cone_choice::kind::sunward: u[0] = 0.0; break;
    case cone_choice::kind::edge_on: u[0] = half_pi; break;
    case cone_choice::kind::interior: u[0] = std::atan(cone.tan); break;
    }
    u[1] = clock_angle(pt, pn, q);
}

void sail3d_spherical::dynamics_under_law(std::span<const double> x, std::span<const double> lambda,
                                          std::span<double> dxdt) const
{
    const auto [pr, pt, pn] = sail_costates_of(x, lambda);
    const double q = std::hypot(pt, pn);
    const cone_choice cone = choose_cone(pr, q);
    if (cone.which == cone_choice::kind::edge_on) {
        // NOTE: as dynamics() has it at pi/2: cos(pi/2) in doubles is 6.1e-17.
        const std::array<double, 2> edge_on{half_pi, clock_angle(pt, pn, q)};
        dynamics(x, edge_on, dxdt);
        return;
    }
    // NOTE: sunward (alpha = 0) the clock multiplies sin alpha = 0.
    double c = 1.0, s = 0.0, sd = 0.0, cd = 1.0;
    if (cone.which == cone_choice::kind::interior) {
        c = 1.0 / cone.secant;
        s = cone.tan * c;
    }
    if (q > 0.0) {
        sd = -pt / q;
        cd = -pn / q;
    }
    dynamics_at(x, c, s, sd, cd, dxdt);
}

void sail3d_spherical::control_bounds(std::span<double> lower, std::span<double> upper) const
{
    lower[0] = 0.0;
    upper[0] = half_pi;
    lower[1] = -pi;
    upper[1] = pi;
}

double sail3d_spherical::control_distance(std::span<const double> /*x*/, std::span<const double> u1,
                                          std::span<const double> u2) const
{
    const Eigen::Vector3d n1 = sail_normal(u1[0], u1[1]), n2 = sail_normal(u2[0], u2[1]);
    // NOTE: atan2 of the cross and dot products keeps the accuracy at small
    // angles that acos of the dot product loses; |dot|: the normals as lines.
    return std::atan2(n1.cross(n2).norm(), std::abs(n1.dot(n2)));
}

cartesian_state sail3d_spherical::to_cartesian(std::span<const double> x) const
{
    const double r = x[0], ct = std::cos(x[1]), st = std::sin(x[1]), cp = std::cos(x[2]), sp = std::sin(x[2]);
    const Eigen::Vector3d e_r{cp * ct, cp * st, sp}, e_t{-st, ct, 0.0}, e_p{-sp * ct, -sp * st, cp};
    cartesian_state out;
    out.position = r * e_r;
    out.velocity = x[3] * e_r + r * cp * x[4] * e_t + r * x[5] * e_p;
    return out;
}

void sail3d_spherical::from_cartesian(const cartesian_state& c, std::span<const double> reference,
                                      std::span<double> x) const
{
    const double px = c.position.x(), py = c.position.y(), pz = c.position.z();
    const double rho = std::hypot(px, py), r = std::hypot(rho, pz);
    if (!(rho > 0.0))
        throw_input_error("sail3d-spherical from_cartesian", fmt::format("position ({}, {}, {})", px, py, pz),
                          "a position off the z axis: the spherical coordinates are singular on it");
    const double angle = std::atan2(py, px), phi = std::atan2(pz, rho);
    const double two_pi = 2.0 * pi;
    x[0] = r;
    x[1] = angle + two_pi * std::round((reference[1] - angle) / two_pi);
    x[2] = phi;
    const double ct = px / rho, st = py / rho, cp = rho / r, sp = pz / r;
    const Eigen::Vector3d e_r{cp * ct, cp * st, sp}, e_t{-st, ct, 0.0}, e_p{-sp * ct, -sp * st, cp};
    x[3] = c.velocity.dot(e_r);
    x[4] = c.velocity.dot(e_t) / rho;
    x[5] = c.velocity.dot(e_p) / r;
}

std::optional<state_domain_violation> sail3d_spherical::outside_domain(std::span<const double> x) const
{
    if (!(x[0] > 0.0))
        return state_domain_violation{fmt::format("r = {}", x[0]),
                                      "r > 0: sail3d-spherical is singular at the origin"};
    const double cp = std::cos(x[2]);
    if (!(std::abs(x[2]) < half_pi) || !(cp > 0.0))
        return state_domain_violation{fmt::format("phi = {} (cos phi = {:.3g})", x[2], cp),
                                      "|phi| < pi/2: sail3d-spherical is singular at the poles (cos phi = 0)"};
    return std::nullopt;
}

void sail3d_spherical::typical_states(std::span<double> lower, std::span<double> upper) const
{
    const double lo[6] = {0.8, 0.0, -0.4, -0.3, 0.4, -0.2}, hi[6] = {1.8, 2.0 * pi, 0.4, 0.3, 1.2, 0.2};
    std::copy(lo, lo + 6, lower.begin());
    std::copy(hi, hi + 6, upper.begin());
}

} // namespace ocpaudit
