#include "ocpaudit/mission/swingby.hpp"

#include "ocpaudit/core/units.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ocpaudit {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

/// V_inf in units of the body's surface circular speed (eq. 18's velocity unit).
double scaled_speed(double vinf_km_s, const body_constants& body)
{
    return vinf_km_s / surface_circular_speed_km_s(body);
}

} // namespace

Eigen::Vector2d body_velocity(const body_constants& body, double mu_sun)
{
    return {0.0, body_orbital_speed(body, mu_sun)};
}

Eigen::Vector2d excess_velocity(const Eigen::Vector2d& spacecraft_velocity, const body_constants& body, double mu_sun)
{
    return spacecraft_velocity - body_velocity(body, mu_sun);
}

double turn_angle(const Eigen::Vector2d& vinf_minus, const Eigen::Vector2d& vinf_plus)
{
    const double denominator = vinf_minus.norm() * vinf_plus.norm();
    if (!(denominator > 0.0) || !std::isfinite(denominator)) return nan;
    return std::acos(std::clamp(vinf_minus.dot(vinf_plus) / denominator, -1.0, 1.0));
}

double periapsis_radius(double vinf_km_s, double delta_rad, const body_constants& body)
{
    const double v = scaled_speed(vinf_km_s, body);
    if (!(v > 0.0) || !std::isfinite(v) || !(delta_rad >= 0.0 && delta_rad <= units::pi)) return nan;
    if (delta_rad == 0.0) return inf;
    return (1.0 / std::sin(delta_rad / 2.0) - 1.0) / (v * v);
}

double turn_angle_for_periapsis(double vinf_km_s, double rp_body_radii, const body_constants& body)
{
    const double v = scaled_speed(vinf_km_s, body);
    if (!(v > 0.0) || !std::isfinite(v) || !(rp_body_radii >= 0.0)) return nan;
    if (std::isinf(rp_body_radii)) return 0.0;
    return 2.0 * std::asin(1.0 / (v * v * rp_body_radii + 1.0));
}

double launch_excess(const Eigen::Vector2d& initial_velocity, const body_constants& body, double mu_sun)
{
    return excess_velocity(initial_velocity, body, mu_sun).norm();
}

swingby_geometry swingby_from_velocities(const Eigen::Vector2d& velocity_minus, const Eigen::Vector2d& velocity_plus,
                                         const body_constants& body, double mu_sun)
{
    swingby_geometry g;
    g.vinf_minus = excess_velocity(velocity_minus, body, mu_sun);
    g.vinf_plus = excess_velocity(velocity_plus, body, mu_sun);
    g.vinf_minus_norm = g.vinf_minus.norm();
    g.vinf_plus_norm = g.vinf_plus.norm();
    g.vinf_km_s = 0.5 * (g.vinf_minus_norm + g.vinf_plus_norm) * units::vu_km_s();
    g.turn_angle_rad = turn_angle(g.vinf_minus, g.vinf_plus);
    g.periapsis_body_radii = periapsis_radius(g.vinf_km_s, g.turn_angle_rad, body);
    return g;
}

} // namespace ocpaudit
