#include "ocpaudit/core/sail2d_polar.hpp"

#include <fmt/format.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ocpaudit {

namespace {
constexpr double half_pi = 1.57079632679489661923;

/// The tangent steering law's root: T = tan(alpha) of H's least value inside
/// (-pi/2, pi/2), its sqrt(1 + T^2), and whether H is least there (else edge-on).
struct law_root {
    double tan;
    double secant;
    bool interior;
};

law_root steering_root(double lu, double lv)
{
    // The alpha-dependent part of H is (beta mu / r^2) g(alpha) with
    // g = lu cos^3 + lv cos^2 sin; at the edge-on bounds g = 0. Inside, with
    // T = tan(alpha) and cos(alpha) = 1 / sqrt(1 + T^2) > 0,
    // g = (lu + lv T) / (1 + T^2)^(3/2): no trigonometry until the winner is known.
    double t = 0.0; // lv = 0: -3 lu tan(alpha) = 0
    if (lv != 0.0) {
        // NOTE: 2 lv T^2 + 3 lu T - lv = 0 has discriminant 9 lu^2 + 8 lv^2 > 0,
        // so two real roots; the product form avoids cancellation. g changes
        // sign once, at T = -lu / lv, and tends to 0 at both ends, so one root
        // is its positive maximum and the other its negative minimum. With
        // q = -(3 lu + sign(lu) disc) / 2, g's numerator at q / (2 lv) is
        // sign(lu) (|lu| - disc) / 4 (disc > 3 |lu|: no cancellation) and at
        // -lv / q it is lu + sign(lu) lv^2 / |q|: the minimum is q / (2 lv) when
        // lu >= 0 (-0 and +0 alike) and -lv / q otherwise.
        const double disc = std::sqrt(9.0 * lu * lu + 8.0 * lv * lv);
        const double q = -0.5 * (3.0 * lu + std::copysign(disc, lu == 0.0 ? 1.0 : lu));
        t = lu >= 0.0 ? q / (2.0 * lv) : -lv / q;
    }
    // NOTE: g is not negative there when lu >= 0 with lv = 0, when
    // (1 + T^2)^(3/2) overflows to make g = -0, and for NaN costates: H is then
    // least edge-on.
    const double q = 1.0 + t * t;
    const double secant = std::sqrt(q);
    const double g = (lu + lv * t) / (q * secant);
    return {t, secant, g < 0.0};
}

} // namespace

sail2d_polar::sail2d_polar(double beta, double mu) : m_beta(beta), m_mu(mu) {}

const model_capabilities& sail2d_polar::capabilities() const
{
    // NOTE: alpha = -pi/2 and +pi/2 are the same sail edge-on (zero thrust, the
    // same plane), so the cone angle is periodic with period pi over its bounds.
    static const model_capabilities caps{
        .geometry = true,
        .control_periods = {2.0 * half_pi},
        .control_enters_linearly = false,
        .state_units = {"DU", "rad", "VU", "VU"},
        .control_units = {"rad"},
        .control_metric = "angle between the sail normals",
        // NOTE: the law is g's minimum over alpha, g = lambda_u cos^3 + lambda_v cos^2 sin:
        // the costates alone (steering_root).
        .control_law_reads_state = false,
    };
    return caps;
}

const std::vector<std::string>& sail2d_polar::state_names() const
{
    static const std::vector<std::string> names{"r", "theta", "u", "v"};
    return names;
}
const std::vector<std::string>& sail2d_polar::control_names() const
{
    static const std::vector<std::string> names{"alpha"};
    return names;
}
const std::vector<std::string>& sail2d_polar::costate_names() const
{
    static const std::vector<std::string> names{"lambda_r", "lambda_theta", "lambda_u", "lambda_v"};
    return names;
}

void sail2d_polar::dynamics(std::span<const double> x, std::span<const double> u, std::span<double> dxdt) const
{
    dynamics_at(x, std::cos(u[0]), std::sin(u[0]), dxdt);
}

void sail2d_polar::dynamics_at(std::span<const double> x, double c, double s, std::span<double> dxdt) const
{
    const double r = x[0], vr = x[2], vt = x[3];
    const double inv_r = 1.0 / r, a_sail = m_beta * m_mu * inv_r * inv_r * c * c;
    dxdt[0] = vr;
    dxdt[1] = vt * inv_r;
    dxdt[2] = vt * vt * inv_r - m_mu * inv_r * inv_r + a_sail * c;
    dxdt[3] = -vr * vt * inv_r + a_sail * s;
}

bool sail2d_polar::dynamics_jacobian(std::span<const double> x, std::span<const double> u,
                                     std::span<double> jac) const
{
    const double r = x[0], vr = x[2], vt = x[3];
    const double c = std::cos(u[0]), s = std::sin(u[0]);
    const double inv_r = 1.0 / r, inv_r2 = inv_r * inv_r, inv_r3 = inv_r2 * inv_r, bm = m_beta * m_mu;
    // rows: r' = u, theta' = v/r, u' = v^2/r - mu/r^2 + bm c^3/r^2, v' = -u v/r + bm c^2 s/r^2
    jac[0] = 0.0, jac[1] = 0.0, jac[2] = 1.0, jac[3] = 0.0;
    jac[4] = -vt * inv_r2, jac[5] = 0.0, jac[6] = 0.0, jac[7] = inv_r;
    jac[8] = -vt * vt * inv_r2 + 2.0 * m_mu * inv_r3 - 2.0 * bm * c * c * c * inv_r3;
    jac[9] = 0.0, jac[10] = 0.0, jac[11] = 2.0 * vt * inv_r;
    jac[12] = vr * vt * inv_r2 - 2.0 * bm * c * c * s * inv_r3;
    jac[13] = 0.0, jac[14] = -vt * inv_r, jac[15] = -vr * inv_r;
    return true;
}

double sail2d_polar::hamiltonian(std::span<const double> x, std::span<const double> u,
                                 std::span<const double> lambda, double running_cost) const
{
    std::array<double, 4> f{};
    dynamics(x, u, f);
    return running_cost + lambda[0] * f[0] + lambda[1] * f[1] + lambda[2] * f[2] + lambda[3] * f[3];
}

void sail2d_polar::costate_dynamics(std::span<const double> x, std::span<const double> u,
                                    std::span<const double> lambda, std::span<double> dlambda) const
{
    const double r = x[0], vr = x[2], vt = x[3];
    const double lt = lambda[1], lu = lambda[2], lv = lambda[3];
    const double c = std::cos(u[0]), s = std::sin(u[0]);
    const double r2 = r * r, r3 = r2 * r, bm = m_beta * m_mu;
    const double dH_dr = -lt * vt / r2 + lu * (-vt * vt / r2 + 2.0 * m_mu / r3 - 2.0 * bm * c * c * c / r3)
                         + lv * (vr * vt / r2 - 2.0 * bm * c * c * s / r3);
    const double dH_du = lambda[0] - lv * vt / r;
    const double dH_dv = lt / r + 2.0 * lu * vt / r - lv * vr / r;
    dlambda[0] = -dH_dr;
    dlambda[1] = 0.0; // theta is cyclic: H does not depend on it
    dlambda[2] = -dH_du;
    dlambda[3] = -dH_dv;
}

void sail2d_polar::hamiltonian_gradient_u(std::span<const double> x, std::span<const double> u,
                                          std::span<const double> lambda, std::span<double> grad) const
{
    const double c = std::cos(u[0]), s = std::sin(u[0]);
    const double lu = lambda[2], lv = lambda[3];
    // d/dalpha [lu c^3 + lv c^2 s] = -3 lu c^2 s + lv (c^3 - 2 c s^2)
    grad[0] = m_beta * m_mu / (x[0] * x[0]) * (-3.0 * lu * c * c * s + lv * (c * c * c - 2.0 * c * s * s));
}

void sail2d_polar::hamiltonian_hessian_u(std::span<const double> x, std::span<const double> u,
                                         std::span<const double> lambda, std::span<double> hess) const
{
    const double c = std::cos(u[0]), s = std::sin(u[0]);
    const double lu = lambda[2], lv = lambda[3];
    // d2/dalpha2 [lu c^3 + lv c^2 s] = lu (6 c s^2 - 3 c^3) + lv (2 s^3 - 7 s c^2)
    hess[0] = m_beta * m_mu / (x[0] * x[0])
              * (lu * (6.0 * c * s * s - 3.0 * c * c * c) + lv * (2.0 * s * s * s - 7.0 * s * c * c));
}

void sail2d_polar::optimal_control(std::span<const double> /*x*/, std::span<const double> lambda,
                                   std::span<double> u) const
{
    const law_root root = steering_root(lambda[2], lambda[3]);
    // NOTE: of the two edge-on bounds (equal H) the lower one is returned.
    u[0] = root.interior ? std::atan(root.tan) : -half_pi;
}

void sail2d_polar::dynamics_under_law(std::span<const double> x, std::span<const double> lambda,
                                      std::span<double> dxdt) const
{
    const law_root root = steering_root(lambda[2], lambda[3]);
    if (!root.interior) {
        // NOTE: as dynamics() has it at -pi/2: cos(-pi/2) in doubles is 6.1e-17.
        const std::array<double, 1> edge_on{-half_pi};
        dynamics(x, edge_on, dxdt);
        return;
    }
    const double c = 1.0 / root.secant;
    dynamics_at(x, c, root.tan * c, dxdt);
}

void sail2d_polar::control_bounds(std::span<double> lower, std::span<double> upper) const
{
    lower[0] = -half_pi;
    upper[0] = half_pi;
}

double sail2d_polar::control_distance(std::span<const double> /*x*/, std::span<const double> u1,
                                      std::span<const double> u2) const
{
    return std::abs(std::remainder(u1[0] - u2[0], 2.0 * half_pi));
}

cartesian_state sail2d_polar::to_cartesian(std::span<const double> x) const
{
    const double c = std::cos(x[1]), s = std::sin(x[1]);
    cartesian_state out;
    out.position = {x[0] * c, x[0] * s, 0.0};
    out.velocity = {x[2] * c - x[3] * s, x[2] * s + x[3] * c, 0.0};
    return out;
}

void sail2d_polar::from_cartesian(const cartesian_state& c, std::span<const double> reference,
                                  std::span<double> x) const
{
    const double px = c.position.x(), py = c.position.y();
    const double r = std::hypot(px, py);
    const double angle = std::atan2(py, px);
    const double two_pi = 4.0 * half_pi;
    x[0] = r;
    x[1] = angle + two_pi * std::round((reference[1] - angle) / two_pi);
    const double cr = px / r, sr = py / r;
    x[2] = c.velocity.x() * cr + c.velocity.y() * sr;
    x[3] = -c.velocity.x() * sr + c.velocity.y() * cr;
}

std::optional<state_domain_violation> sail2d_polar::outside_domain(std::span<const double> x) const
{
    if (!(x[0] > 0.0))
        return state_domain_violation{fmt::format("r = {}", x[0]), "r > 0: sail2d-polar is singular at the origin"};
    return std::nullopt;
}

void sail2d_polar::typical_states(std::span<double> lower, std::span<double> upper) const
{
    const double lo[4] = {0.5, 0.0, -0.3, 0.5}, hi[4] = {2.0, 4.0 * half_pi, 0.3, 1.5};
    std::copy(lo, lo + 4, lower.begin());
    std::copy(hi, hi + 4, upper.begin());
}

} // namespace ocpaudit
