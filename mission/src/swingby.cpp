#include "ocpaudit/mission/swingby.hpp"

#include "ocpaudit/core/orbit.hpp"
#include "ocpaudit/core/units.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ocpaudit {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

/// V_inf in units of the body's surface circular speed (eq. 18's velocity unit).
double scaled_speed(double vinf_km_s, const body& b) { return vinf_km_s / surface_circular_speed_km_s(b); }

} // namespace

Eigen::Vector3d circular_velocity_at(double a, const Eigen::Vector3d& position, double mu_sun)
{
    const Eigen::Vector3d along = Eigen::Vector3d::UnitZ().cross(position);
    const double norm = along.norm();
    if (!(norm > 0.0)) return Eigen::Vector3d::Constant(nan);
    return std::sqrt(mu_sun / a) / norm * along;
}

Eigen::Vector3d body_velocity_at(const body& b, const Eigen::Vector3d& position, double mu_sun)
{
    // NOTE: the circular coplanar orbit keeps its closed form, so the chapter III
    // figures are the same to the last bit.
    if (b.e == 0.0 && b.inclination == 0.0) return circular_velocity_at(b.a, position, mu_sun);
    return state_at_true_anomaly(b, true_anomaly_at_position(b, position), mu_sun).velocity;
}

Eigen::Vector3d excess_velocity(const cartesian_state& spacecraft, const body& b, double mu_sun)
{
    return spacecraft.velocity - body_velocity_at(b, spacecraft.position, mu_sun);
}

double turn_angle(const Eigen::Vector3d& vinf_minus, const Eigen::Vector3d& vinf_plus)
{
    const double denominator = vinf_minus.norm() * vinf_plus.norm();
    if (!(denominator > 0.0) || !std::isfinite(denominator)) return nan;
    return std::atan2(vinf_minus.cross(vinf_plus).norm(), vinf_minus.dot(vinf_plus));
}

double periapsis_radius(double vinf_km_s, double delta_rad, const body& b)
{
    const double v = scaled_speed(vinf_km_s, b);
    if (!(v > 0.0) || !std::isfinite(v) || !(delta_rad >= 0.0 && delta_rad <= units::pi)) return nan;
    if (delta_rad == 0.0) return inf;
    return (1.0 / std::sin(delta_rad / 2.0) - 1.0) / (v * v);
}

double turn_angle_for_periapsis(double vinf_km_s, double rp_body_radii, const body& b)
{
    const double v = scaled_speed(vinf_km_s, b);
    if (!(v > 0.0) || !std::isfinite(v) || !(rp_body_radii >= 0.0)) return nan;
    if (std::isinf(rp_body_radii)) return 0.0;
    return 2.0 * std::asin(1.0 / (v * v * rp_body_radii + 1.0));
}

double launch_excess(const cartesian_state& initial, const body& b, double mu_sun)
{
    return excess_velocity(initial, b, mu_sun).norm();
}

swingby_geometry swingby_from_states(const cartesian_state& minus, const cartesian_state& plus, const body& b,
                                     double mu_sun)
{
    swingby_geometry g;
    g.vinf_minus = excess_velocity(minus, b, mu_sun);
    g.vinf_plus = excess_velocity(plus, b, mu_sun);
    g.vinf_minus_norm = g.vinf_minus.norm();
    g.vinf_plus_norm = g.vinf_plus.norm();
    g.vinf_km_s = 0.5 * (g.vinf_minus_norm + g.vinf_plus_norm) * units::vu_km_s();
    g.turn_angle_rad = turn_angle(g.vinf_minus, g.vinf_plus);
    g.periapsis_body_radii = periapsis_radius(g.vinf_km_s, g.turn_angle_rad, b);
    return g;
}

} // namespace ocpaudit
