#pragma once
/// @file
/// Zero-sphere-of-influence patched-conic swingby geometry (Stevens 2002,
/// III.D.3, eqs. 13-21), planar polar frame: a velocity is (u, v), u radial and
/// v transverse, in canonical units (DU = 1 AU, mu_sun = 1, VU =
/// units::vu_km_s()). Pure functions; bad numbers give NaN, never an exception.

#include "ocpaudit/mission/body_constants.hpp"

#include <Eigen/Core>

namespace ocpaudit {

/// The body's heliocentric velocity at its own position, (0, sqrt(mu_sun / a)).
[[nodiscard]] Eigen::Vector2d body_velocity(const body_constants& body, double mu_sun = 1.0);

/// Hyperbolic excess velocity V_inf = V_spacecraft - V_body (eq. 16), canonical.
/// NOTE: the body's velocity is taken at its orbit radius a, in the spacecraft's
/// local polar frame; the spacecraft is at the body (r = a) at a swingby.
[[nodiscard]] Eigen::Vector2d excess_velocity(const Eigen::Vector2d& spacecraft_velocity, const body_constants& body,
                                              double mu_sun = 1.0);

/// Turn angle delta, rad, in [0, pi]: cos delta = V- . V+ / (|V-| |V+|) (eq. 17).
/// NOTE: eq. 17 divides by V_inf^2, which assumes |V-| = |V+|; dividing by
/// |V-| |V+| keeps the angle meaningful when a solution breaks that (the vinf
/// check reports it), and the cosine is clamped to [-1, 1] against rounding.
/// NaN when either vector is zero or not finite.
[[nodiscard]] double turn_angle(const Eigen::Vector2d& vinf_minus, const Eigen::Vector2d& vinf_plus);

/// Periapsis radius in body radii for the turn angle @p delta_rad at excess speed
/// @p vinf_km_s: sin(delta / 2) = 1 / (V^2 r_p + 1) (eq. 18) with V = V_inf /
/// sqrt(mu / R) and r_p in radii R. Infinite for delta = 0 (no turn: the
/// spacecraft passes at any distance), NaN for delta outside [0, pi], V <= 0 or
/// a body without mu or R.
[[nodiscard]] double periapsis_radius(double vinf_km_s, double delta_rad, const body_constants& body);

/// Inverse of periapsis_radius: delta = 2 asin(1 / (V^2 r_p + 1)), rad. NaN for
/// r_p < 0 or V <= 0; 0 for infinite r_p.
[[nodiscard]] double turn_angle_for_periapsis(double vinf_km_s, double rp_body_radii, const body_constants& body);

/// Launch excess speed |V_0 - V_body| (eq. 20), canonical (VU).
[[nodiscard]] double launch_excess(const Eigen::Vector2d& initial_velocity, const body_constants& body,
                                   double mu_sun = 1.0);

/// Everything eqs. 16-18 give for one swingby.
struct swingby_geometry {
    Eigen::Vector2d vinf_minus = Eigen::Vector2d::Zero(); ///< arriving V_inf, canonical
    Eigen::Vector2d vinf_plus = Eigen::Vector2d::Zero();  ///< departing V_inf, canonical
    double vinf_minus_norm = 0.0;                         ///< VU
    double vinf_plus_norm = 0.0;                          ///< VU
    /// (|V-| + |V+|) / 2, km/s: the V_inf the periapsis is computed with.
    /// NOTE: the mean, so neither side is preferred when a solution breaks |V-| = |V+|.
    double vinf_km_s = 0.0;
    double turn_angle_rad = 0.0;
    double periapsis_body_radii = 0.0;
};

/// The geometry of a swingby with heliocentric velocities @p velocity_minus
/// (arriving) and @p velocity_plus (departing) at the body.
[[nodiscard]] swingby_geometry swingby_from_velocities(const Eigen::Vector2d& velocity_minus,
                                                       const Eigen::Vector2d& velocity_plus,
                                                       const body_constants& body, double mu_sun = 1.0);

} // namespace ocpaudit
