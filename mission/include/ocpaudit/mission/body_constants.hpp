#pragma once
/// @file
/// The planets a multi-phase solution swings by, on circular coplanar orbits.

#include <optional>
#include <string>
#include <string_view>

namespace ocpaudit {

/// A body on a circular coplanar heliocentric orbit.
struct body_constants {
    std::string name;        ///< lower case, e.g. "mars"; a knot's @body
    double a = 0.0;          ///< orbit radius, DU
    /// Gravitational parameter, km^3/s^2; NaN when unknown (the body can then
    /// host a `stay` but not a swingby).
    double mu_km3_s2 = 0.0;
    double radius_km = 0.0;  ///< equatorial radius, km; NaN when unknown
};

/// Earth of the thesis (Stevens 2002, Table 1): a = 1 DU, mu = 398600.4418
/// km^3/s^2, R = 6378.14 km.
[[nodiscard]] body_constants earth_constants();
/// Mars of the thesis: a = 1.524 DU, mu = 42828.37 km^3/s^2, R = 3396.19 km.
[[nodiscard]] body_constants mars_constants();
/// earth_constants() or mars_constants() by name; std::nullopt for any other name.
[[nodiscard]] std::optional<body_constants> builtin_body(std::string_view name);

/// Circular speed of the body around the Sun, sqrt(mu_sun / a), canonical units.
[[nodiscard]] double body_orbital_speed(const body_constants& body, double mu_sun = 1.0);
/// Mean motion sqrt(mu_sun / a^3), rad/TU.
[[nodiscard]] double body_mean_motion(const body_constants& body, double mu_sun = 1.0);
/// Circular speed at the body's surface, sqrt(mu / R), km/s: the velocity unit of
/// the periapsis formula (thesis eq. 18). NaN when mu or R is unknown.
[[nodiscard]] double surface_circular_speed_km_s(const body_constants& body);

} // namespace ocpaudit
