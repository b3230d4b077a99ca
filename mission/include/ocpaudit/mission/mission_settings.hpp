#pragma once
/// @file
/// What the mission checks judge a multi-phase solution by: the bodies, the
/// periapsis limits of each swingby body, the launch excess limit and the knot
/// tolerances. Plain data, so a report can print exactly what was used.

#include "ocpaudit/core/body.hpp"

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ocpaudit {

/// Allowed periapsis radius of a swingby, in body radii, inclusive.
struct periapsis_limits {
    /// NOTE: 1 radius is the body's surface: below it the hyperbola hits the
    /// planet. A mission margin (atmosphere, altitude) is the case file's choice.
    double rp_min = 1.0;
    double rp_max = std::numeric_limits<double>::infinity();
};

/// NOTE: 1e-6 DU = 150 km, the linkage-constraint tolerance of a converged NLP
/// or shooting solution, the same as the cases' event tolerance on the nodes.
inline constexpr double default_knot_position_tolerance = 1e-6;
/// NOTE: 1e-6 TU = 5 s; the knot times of a solution are the same decision
/// variable on both sides, or linked by a constraint met to about that.
inline constexpr double default_knot_time_tolerance = 1e-6;
/// Largest |difference| of any state component (DU, rad, VU) where the format
/// requires equality (continuous knots, an impulse's delta_v). NOTE: 1e-6 VU is
/// 3 cm/s, 1e-6 DU 150 km: a converged NLP's constraint tolerance again.
inline constexpr double default_knot_state_tolerance = 1e-6;
/// ||V_inf-| - |V_inf+|| allowed at a swingby, VU. NOTE: 1e-6 VU = 3 cm/s; a
/// powered swingby of even 1 m/s (3.4e-5 VU) must fail.
inline constexpr double default_vinf_tolerance = 1e-6;

struct mission_settings {
    /// Bodies by name (a knot's @body). Default: default_mission_settings()'s.
    std::map<std::string, body> bodies;
    /// Periapsis limits by body name; a body not listed gets periapsis_limits{}.
    std::map<std::string, periapsis_limits> periapsis;
    /// Largest launch excess |V_0 - V_launch_body| (eq. 20), km/s.
    /// NOTE: km/s, the unit launch energies and thesis Table 5 are quoted in.
    /// std::nullopt: no launch_delta_v check.
    std::optional<double> launch_delta_v_max_km_s;
    std::string launch_body = "earth";
    /// The Sun's gravitational parameter in canonical units (1 by definition).
    double mu_sun = 1.0;
    double position_tolerance = default_knot_position_tolerance; ///< DU
    double time_tolerance = default_knot_time_tolerance;         ///< TU
    double state_tolerance = default_knot_state_tolerance;       ///< canonical
    double vinf_tolerance = default_vinf_tolerance;              ///< VU
    /// The mission is a cycler: report the cyclic errors of the chained
    /// propagation in the form of thesis Table 6 (mission_audit::cyclic).
    bool cyclic = false;
    std::string note; ///< the reason for the limits (a case file's /mission/note)
    /// The knots a case's event constraints name (knot index -> the constraints'
    /// names), where an interior-point condition may make the costates and H jump;
    /// audit() fills it from the case and the solution (knots_named_by_events).
    /// NOTE: std::nullopt means no case says which knots are constrained (no
    /// --case), so a corner-condition jump is inconclusive rather than a failure;
    /// an empty map is a case that names no knot.
    std::optional<std::map<std::size_t, std::vector<std::string>>> event_knots;
};

/// The built-in bodies (core/body.hpp) on circular coplanar orbits of their
/// semi-major axes (the chapter III problems: a case declares elliptic orbits),
/// default limits and tolerances, no launch limit.
[[nodiscard]] mission_settings default_mission_settings();

/// The body named @p name, or nullptr.
[[nodiscard]] const body* find_body(const mission_settings& settings, const std::string& name);
/// The limits for @p name (periapsis_limits{} when the settings name none).
[[nodiscard]] periapsis_limits limits_for(const mission_settings& settings, const std::string& name);

} // namespace ocpaudit
