#pragma once
/// @file
/// The bodies of the thesis's missions, one table for the whole project
/// (Stevens 2002, Table 1 and Table 9): heliocentric orbital elements in
/// canonical units and the constants a swingby needs. Every other source takes
/// a body's figures from here; a case file may override them for its mission.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit {

/// A body orbiting the Sun: Keplerian elements in the ecliptic frame and its own
/// gravitational parameter and radius.
struct body {
    std::string name;            ///< lower case, e.g. "mars"; a knot's @body
    double a = 0.0;              ///< semi-major axis, DU
    double e = 0.0;              ///< eccentricity
    double inclination = 0.0;    ///< rad, to the ecliptic
    double raan = 0.0;           ///< longitude of the ascending node Omega, rad (0 when i = 0)
    double arg_periapsis = 0.0;  ///< argument of periapsis omega, rad
    /// Gravitational parameter, km^3/s^2; NaN when unknown (the body can then
    /// host a `stay` but not a swingby).
    double mu_km3_s2 = 0.0;
    double radius_km = 0.0;      ///< equatorial radius, km; NaN when unknown
};

/// Every built-in body, in a fixed order (earth, mars).
/// NOTE: a, e, i, Omega, omega from thesis Table 9 (Earth: a 1, e 0.0167, i 0,
/// omega 102.9 deg; Mars: a 1.524, e 0.0935, i 1.85 deg, Omega 49.57 deg, omega
/// 286.5 deg); mu and R: Earth 398600.4418 km^3/s^2, 6378.14 km; Mars 42828.37
/// km^3/s^2, 3396.19 km. The circular coplanar problems of chapter III use a alone.
[[nodiscard]] const std::vector<body>& builtin_bodies();

/// The built-in body @p name, or std::nullopt.
[[nodiscard]] std::optional<body> builtin_body(std::string_view name);

/// The built-in body @p name. @throws std::out_of_range for a name the table
/// does not hold (a programming error: callers name bodies of the table).
[[nodiscard]] const body& builtin_body_named(std::string_view name);

/// Circular speed of the body around the Sun at its semi-major axis,
/// sqrt(mu_sun / a), canonical units.
[[nodiscard]] double body_orbital_speed(const body& b, double mu_sun = 1.0);
/// Mean motion sqrt(mu_sun / a^3), rad/TU.
[[nodiscard]] double body_mean_motion(const body& b, double mu_sun = 1.0);
/// Circular speed at the body's surface, sqrt(mu / R), km/s: the velocity unit of
/// the periapsis formula (thesis eq. 18). NaN when mu or R is unknown.
[[nodiscard]] double surface_circular_speed_km_s(const body& b);

} // namespace ocpaudit
