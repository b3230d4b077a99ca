#pragma once
/// @file
/// The minimum-time 3-D transfers between inclined elliptic orbits that the
/// generator solves (Stevens 2002, chapter IV, model sail3d-spherical, bodies on
/// their Table 9 orbits, core/orbit.hpp), as a table, and their shooting residual.
///
/// Unknowns z (9): lambda(0) (6, every costate: theta(tf) is fixed by the
/// arrival anomaly, so lambda_theta, though constant, does not vanish), tf, the
/// departure body's true anomaly nu_dep at t = 0 and the arrival body's nu_arr at
/// tf. x(0) is the departure body's state at nu_dep (position and velocity).
///
/// Residual (9), minimum time (F = 1, free tf so H = 0):
///  - rendezvous: x(tf) - X_arr(nu_arr) (6, spherical coordinates, theta on the
///    sail's branch), lambda(0) . dx0/dnu_dep, lambda(tf) . dX_arr/dnu_arr, H(0);
///  - flyby:      position (r, theta, phi)(tf) - P_arr(nu_arr) (3),
///    lambda_v_r(tf), lambda_omega_theta(tf), lambda_omega_phi(tf) (velocity free),
///    lambda(0) . dx0/dnu_dep, lambda_position(tf) . dP_arr/dnu_arr, H(0).
/// The two dot products are the transversality conditions of the free anomalies.
/// dX/dnu is the body's Kepler flow in spherical coordinates (sail3d-spherical at
/// beta = 0) times dt/dnu = r^2 / h, h = sqrt(mu a (1 - e^2)).
/// NOTE: H at t = 0, as the planar problems (transfer_problem.hpp): at a flyby's
/// tf the steering law is undefined and H(tf) not differentiable in z.
///
/// Continuation (orbit_reference.hpp): the bodies' eccentricities and
/// inclinations are scaled by a fraction s in [0, 1] (orbit_at_fraction), the
/// orientation angles kept; s = 1 is Table 9.

#include "ocpaudit/core/body.hpp"
#include "ocpaudit/generator/spherical_extremal.hpp"
#include "ocpaudit/generator/transfer_problem.hpp"

#include <array>
#include <optional>
#include <string_view>
#include <vector>

namespace ocpaudit::generator {

/// Positions in z.
inline constexpr std::size_t z_tf = 6;
inline constexpr std::size_t z_nu_departure = 7;
inline constexpr std::size_t z_nu_arrival = 8;
inline constexpr std::size_t orbit_unknowns = 9;

struct orbit_transfer_problem {
    std::string_view id;          ///< command-line name, e.g. "earth-mars-rendezvous-3d"
    std::string_view description;
    std::string_view thesis_reference;
    double beta = 0.17;
    std::string_view departure;   ///< built-in body names (core/body.hpp)
    std::string_view arrival;
    terminal_kind terminal = terminal_kind::rendezvous;
    /// The planar problem (transfer_problem.hpp) whose extremal, embedded in 3-D,
    /// seeds the continuation.
    std::string_view planar_seed;
    /// Equal steps of s from 0 to 1 (orbit_reference.hpp says why how many).
    int continuation_steps = 4;
    /// Rotations of the embedded planar extremal tried at the first step.
    int phase_seeds = 8;
    /// Names of the static parameters written for nu_dep and nu_arr.
    std::string_view departure_anomaly_name;
    std::string_view arrival_anomaly_name;
};

/// Every 3-D problem the generator knows, in a fixed order.
[[nodiscard]] const std::vector<orbit_transfer_problem>& orbit_transfer_problems();
/// The problem named @p id, or nullptr.
[[nodiscard]] const orbit_transfer_problem* find_orbit_transfer_problem(std::string_view id);

/// @p b with its eccentricity and inclination times @p fraction (in [0, 1]).
[[nodiscard]] body orbit_at_fraction(const body& b, double fraction);

/// The bodies of a problem at a continuation fraction.
struct orbit_pair {
    body departure;
    body arrival;
};
[[nodiscard]] orbit_pair orbits_of(const orbit_transfer_problem& problem, double fraction);

/// The spherical state (sail3d-spherical coordinates) of @p b at true anomaly
/// @p nu, theta on the branch nearest @p theta_reference.
[[nodiscard]] std::array<double, 6> spherical_state_on_orbit(const body& b, double nu, double theta_reference);
/// d(spherical state)/dnu of @p b at the state @p x it has at anomaly nu.
[[nodiscard]] std::array<double, 6> orbit_tangent(const body& b, const std::array<double, 6>& x);

/// y(0): the departure body's state at z[7] (theta near its longitude
/// Omega + omega + nu) and lambda(0) = z[0..5].
[[nodiscard]] spherical_extremal_state initial_orbit_state(const orbit_pair& orbits, const std::vector<double>& z);

/// The residual (file comment) at z, with y(tf); ok = false when the propagation fails.
struct orbit_residual_evaluation {
    bool ok = false;
    std::vector<double> residual;
    spherical_extremal_state final_state{};
};
[[nodiscard]] orbit_residual_evaluation evaluate_orbit_residual(const orbit_transfer_problem& problem,
                                                                const sail3d_spherical& model,
                                                                const orbit_pair& orbits,
                                                                const std::vector<double>& z,
                                                                const integration_settings& settings);

} // namespace ocpaudit::generator
