#pragma once
/// @file
/// Zero-sphere-of-influence patched-conic swingby geometry (Stevens 2002,
/// III.D.3, eqs. 13-21) in inertial Cartesian coordinates (the models' geometry,
/// model::to_cartesian), canonical units (DU = 1 AU, mu_sun = 1, VU =
/// units::vu_km_s()). Pure functions; bad numbers give NaN, never an exception.

#include "ocpaudit/core/body.hpp"
#include "ocpaudit/core/model.hpp"

#include <Eigen/Core>

namespace ocpaudit {

/// The velocity of the circular orbit of radius @p a at @p position: speed
/// sqrt(mu_sun / a) along z x position (prograde, parallel to the ecliptic).
/// NaN for a position on the z axis.
[[nodiscard]] Eigen::Vector3d circular_velocity_at(double a, const Eigen::Vector3d& position, double mu_sun = 1.0);

/// The body's heliocentric velocity where the spacecraft meets it, at @p position:
/// its velocity on its orbit (core/orbit.hpp) at the true anomaly of
/// @p position's direction in the orbit plane (true_anomaly_at_position). NOTE:
/// the spacecraft is at the body at a swingby, so the body is where the
/// spacecraft is; no epoch is needed. For the circular coplanar orbit of thesis
/// chapter III this is circular_velocity_at(b.a, position, mu_sun) (in the planar
/// model: (u, v) = (0, sqrt(mu_sun / a)) in the local polar frame).
[[nodiscard]] Eigen::Vector3d body_velocity_at(const body& b, const Eigen::Vector3d& position, double mu_sun = 1.0);

/// Hyperbolic excess velocity V_inf = V_spacecraft - V_body (eq. 16), canonical.
[[nodiscard]] Eigen::Vector3d excess_velocity(const cartesian_state& spacecraft, const body& b, double mu_sun = 1.0);

/// Turn angle delta, rad, in [0, pi], the angle between V- and V+ (eq. 17).
/// NOTE: eq. 17 divides by V_inf^2, which assumes |V-| = |V+|; the angle between
/// the vectors (atan2 of |V- x V+| and V- . V+, exact near 0 and pi) stays
/// meaningful when a solution breaks that (the vinf check reports it).
/// NaN when either vector is zero or not finite.
[[nodiscard]] double turn_angle(const Eigen::Vector3d& vinf_minus, const Eigen::Vector3d& vinf_plus);

/// Periapsis radius in body radii for the turn angle @p delta_rad at excess speed
/// @p vinf_km_s: sin(delta / 2) = 1 / (V^2 r_p + 1) (eq. 18) with V = V_inf /
/// sqrt(mu / R) and r_p in radii R. Infinite for delta = 0 (no turn: the
/// spacecraft passes at any distance), NaN for delta outside [0, pi], V <= 0 or
/// a body without mu or R.
[[nodiscard]] double periapsis_radius(double vinf_km_s, double delta_rad, const body& b);

/// Inverse of periapsis_radius: delta = 2 asin(1 / (V^2 r_p + 1)), rad. NaN for
/// r_p < 0 or V <= 0; 0 for infinite r_p.
[[nodiscard]] double turn_angle_for_periapsis(double vinf_km_s, double rp_body_radii, const body& b);

/// Launch excess speed |V_0 - V_body| (eq. 20), canonical (VU).
[[nodiscard]] double launch_excess(const cartesian_state& initial, const body& b, double mu_sun = 1.0);

/// Everything eqs. 16-18 give for one swingby.
struct swingby_geometry {
    Eigen::Vector3d vinf_minus = Eigen::Vector3d::Zero(); ///< arriving V_inf, canonical
    Eigen::Vector3d vinf_plus = Eigen::Vector3d::Zero();  ///< departing V_inf, canonical
    double vinf_minus_norm = 0.0;                         ///< VU
    double vinf_plus_norm = 0.0;                          ///< VU
    /// (|V-| + |V+|) / 2, km/s: the V_inf the periapsis is computed with.
    /// NOTE: the mean, so neither side is preferred when a solution breaks |V-| = |V+|.
    double vinf_km_s = 0.0;
    double turn_angle_rad = 0.0;
    double periapsis_body_radii = 0.0;
};

/// The geometry of a swingby with the spacecraft arriving at @p minus and
/// departing from @p plus at the body.
[[nodiscard]] swingby_geometry swingby_from_states(const cartesian_state& minus, const cartesian_state& plus,
                                                   const body& b, double mu_sun = 1.0);

} // namespace ocpaudit
