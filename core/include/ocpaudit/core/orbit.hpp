#pragma once
/// @file
/// A body's Keplerian orbit (core/body.hpp's elements) in the ecliptic frame,
/// canonical units (mu_sun = 1 unless given): its state at a true anomaly and
/// its anomaly after a time by Kepler's equation (Stevens 2002, chapter IV,
/// Table 9). Elliptic orbits only (0 <= e < 1); pure functions, NaN for
/// arguments that are not finite.
///
/// The perifocal frame (x to periapsis, z along the angular momentum) is turned
/// into the ecliptic one by the 3-1-3 rotation R3(-Omega) R1(-i) R3(-omega):
/// r_ecl = Rz(Omega) Rx(i) Rz(omega) r_pf.

#include "ocpaudit/core/body.hpp"
#include "ocpaudit/core/model.hpp"

#include <Eigen/Core>

namespace ocpaudit {

/// The rotation from @p b's perifocal frame into the ecliptic frame.
[[nodiscard]] Eigen::Matrix3d perifocal_to_ecliptic(const body& b);

/// Position and velocity of @p b at true anomaly @p nu (rad), ecliptic frame:
/// r = p / (1 + e cos nu) along (cos nu, sin nu, 0) and v = sqrt(mu / p)
/// (-sin nu, e + cos nu, 0) in the perifocal frame, p = a (1 - e^2).
[[nodiscard]] cartesian_state state_at_true_anomaly(const body& b, double nu, double mu_sun = 1.0);

/// Eccentric anomaly E of mean anomaly @p mean_anomaly: the root of Kepler's
/// equation E - e sin E = M (Newton-Raphson, Boost.Math, in the bracket
/// [M - e, M + e] that holds it), continuous in M (not reduced to a period).
[[nodiscard]] double eccentric_anomaly_from_mean(double e, double mean_anomaly);

/// The true anomaly of eccentric anomaly @p eccentric_anomaly, on the same
/// revolution (continuous: E and the result differ by less than pi).
[[nodiscard]] double true_anomaly_from_eccentric(double e, double eccentric_anomaly);

/// The eccentric anomaly of true anomaly @p nu, on the same revolution.
[[nodiscard]] double eccentric_anomaly_from_true(double e, double nu);

/// The true anomaly of @p b a time @p dt (TU, either sign) after it was at true
/// anomaly @p nu0: mean motion sqrt(mu_sun / a^3) and Kepler's equation.
/// Continuous: nu0 plus the angle swept, never reduced to [0, 2 pi), so one
/// period later it is nu0 + 2 pi.
[[nodiscard]] double true_anomaly_after(const body& b, double nu0, double dt, double mu_sun = 1.0);

/// The true anomaly of the direction of @p position projected onto @p b's orbit
/// plane, in (-pi, pi]: where on its orbit the body is when a spacecraft at
/// @p position meets it. NaN when the projection is below 1e-12 of |position|
/// (the position is on the orbit's normal, up to rounding).
[[nodiscard]] double true_anomaly_at_position(const body& b, const Eigen::Vector3d& position);

} // namespace ocpaudit
