#include "ocpaudit/core/sail2d_rate.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace ocpaudit {

namespace {
constexpr double half_pi = 1.57079632679489661923;

/// The r, theta, u, v part of a state or costate.
std::span<const double> planar(std::span<const double> x) { return x.first(4); }
} // namespace

sail2d_rate::sail2d_rate(double beta, double mu, double alpha_dot_max)
    : m_planar(beta, mu), m_alpha_dot_max(alpha_dot_max)
{
    if (!(alpha_dot_max > 0.0))
        throw_input_error("/parameters/@alpha_dot_max", fmt::format("{}", alpha_dot_max),
                          "a positive bound on |alpha_dot|, rad/TU");
}

const model_capabilities& sail2d_rate::capabilities() const
{
    // NOTE: alpha_dot is a rate, not an angle: not periodic.
    static const model_capabilities caps{
        .geometry = true,
        .control_periods = {0.0},
        .control_enters_linearly = true,
        .state_units = {"DU", "rad", "VU", "VU", "rad"},
        .control_units = {"rad/TU"},
        .control_metric = "difference of the sail's turning rates |alpha_dot1 - alpha_dot2| (per TU)",
    };
    return caps;
}

const std::vector<std::string>& sail2d_rate::state_names() const
{
    static const std::vector<std::string> names{"r", "theta", "u", "v", "alpha"};
    return names;
}
const std::vector<std::string>& sail2d_rate::control_names() const
{
    static const std::vector<std::string> names{"alpha_dot"};
    return names;
}
const std::vector<std::string>& sail2d_rate::costate_names() const
{
    static const std::vector<std::string> names{"lambda_r", "lambda_theta", "lambda_u", "lambda_v",
                                                "lambda_alpha"};
    return names;
}

void sail2d_rate::dynamics(std::span<const double> x, std::span<const double> u, std::span<double> dxdt) const
{
    m_planar.dynamics(planar(x), x.subspan(4, 1), dxdt.first(4));
    dxdt[4] = u[0];
}

bool sail2d_rate::dynamics_jacobian(std::span<const double> x, std::span<const double> /*u*/,
                                    std::span<double> jac) const
{
    std::array<double, 16> block{};
    m_planar.dynamics_jacobian(planar(x), x.subspan(4, 1), block);
    std::fill(jac.begin(), jac.begin() + 25, 0.0);
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) jac[i * 5 + j] = block[i * 4 + j];
    // The thrust's alpha column: d/dalpha of a c^3 and a c^2 s, a = beta mu / r^2.
    const double c = std::cos(x[4]), s = std::sin(x[4]);
    const double a = m_planar.beta() * m_planar.mu() / (x[0] * x[0]);
    jac[2 * 5 + 4] = -3.0 * a * c * c * s;
    jac[3 * 5 + 4] = a * (c * c * c - 2.0 * c * s * s);
    return true; // row alpha' = alpha_dot: no state dependence
}

double sail2d_rate::hamiltonian(std::span<const double> x, std::span<const double> u,
                                std::span<const double> lambda, double running_cost) const
{
    return m_planar.hamiltonian(planar(x), x.subspan(4, 1), planar(lambda), running_cost) + lambda[4] * u[0];
}

void sail2d_rate::costate_dynamics(std::span<const double> x, std::span<const double> /*u*/,
                                   std::span<const double> lambda, std::span<double> dlambda) const
{
    // NOTE: H = H_polar(x_1..4, alpha = x_5) + lambda_alpha alpha_dot, so dH/dx_1..4
    // are sail2d-polar's and dH/dalpha is sail2d-polar's dH/du at u = alpha.
    m_planar.costate_dynamics(planar(x), x.subspan(4, 1), planar(lambda), dlambda.first(4));
    double dh_dalpha = 0.0;
    m_planar.hamiltonian_gradient_u(planar(x), x.subspan(4, 1), planar(lambda), std::span<double>(&dh_dalpha, 1));
    dlambda[4] = -dh_dalpha;
}

void sail2d_rate::hamiltonian_gradient_u(std::span<const double> /*x*/, std::span<const double> /*u*/,
                                         std::span<const double> lambda, std::span<double> grad) const
{
    grad[0] = lambda[4];
}

void sail2d_rate::hamiltonian_hessian_u(std::span<const double> /*x*/, std::span<const double> /*u*/,
                                        std::span<const double> /*lambda*/, std::span<double> hess) const
{
    hess[0] = 0.0;
}

void sail2d_rate::optimal_control(std::span<const double> /*x*/, std::span<const double> lambda,
                                  std::span<double> u) const
{
    double scale = 0.0;
    for (std::size_t i = 0; i < 5; ++i) scale = std::max(scale, std::abs(lambda[i]));
    const double switching = lambda[4];
    u[0] = std::abs(switching) <= singular_arc_tolerance * scale ? 0.0
                                                                  : -std::copysign(m_alpha_dot_max, switching);
}

void sail2d_rate::control_bounds(std::span<double> lower, std::span<double> upper) const
{
    lower[0] = -m_alpha_dot_max;
    upper[0] = m_alpha_dot_max;
}

double sail2d_rate::control_distance(std::span<const double> /*x*/, std::span<const double> u1,
                                     std::span<const double> u2) const
{
    return std::abs(u1[0] - u2[0]);
}

cartesian_state sail2d_rate::to_cartesian(std::span<const double> x) const { return m_planar.to_cartesian(planar(x)); }

void sail2d_rate::from_cartesian(const cartesian_state& c, std::span<const double> reference,
                                 std::span<double> x) const
{
    m_planar.from_cartesian(c, planar(reference), x.first(4));
    x[4] = reference[4];
}

void sail2d_rate::typical_states(std::span<double> lower, std::span<double> upper) const
{
    m_planar.typical_states(lower.first(4), upper.first(4));
    lower[4] = -half_pi;
    upper[4] = half_pi;
}

} // namespace ocpaudit
