#pragma once
/// @file
/// How close the chained propagation passes each encounter (Stevens 2002,
/// III.D.3): the miss at the knot time and the closest approach to the
/// solution's knot position, in the model's Cartesian geometry.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/mission/mission_settings.hpp"
#include "ocpaudit/propagator/chained_propagation.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ocpaudit {

/// Miss of the chained propagation at the end of phase k, against the
/// solution's knot position (its last node of phase k).
struct encounter_miss {
    std::size_t knot = 0;
    std::string body;
    bool success = false;
    std::string message;
    double knot_time = 0.0;                ///< t(k, last), TU
    double distance_du = 0.0;              ///< |propagated position - knot position| at knot_time
    double distance_km = 0.0;
    std::optional<double> distance_body_radii; ///< when the body's radius is known
    double closest_approach_time = 0.0;    ///< TU, minimiser of |r(t) - r_k| in the search window
    double closest_approach_du = 0.0;
    double closest_approach_km = 0.0;
    std::optional<double> closest_approach_body_radii;
    double window_start = 0.0;             ///< search window, TU
    double window_end = 0.0;
};

/// For each knot: the distance at the knot time and the closest approach of
/// the propagated path to the knot position. The path is re-integrated with
/// phase k's dynamics and controls from the chained state at node N - 2 over
/// [t(N-2), t(N-1) + (t(N-1) - t(N-2))]: one last node interval each side of
/// the knot, since a late arrival passes closest after it (past t(N-1) the
/// interpolant holds its last value: controls never cross a knot). The
/// minimum is bracketed on a dense sample of the window and refined with
/// Brent's method (boost::math::tools::brent_find_minima) on |r(t) - r_k|^2.
/// Distances are between the model's Cartesian positions (model::to_cartesian);
/// in body radii where @p settings knows the body's radius.
/// @throws input_error when the sizes do not fit; std::logic_error for a model
///         that declares no geometry (callers ask capabilities() first).
[[nodiscard]] std::vector<encounter_miss>
encounter_misses(const model& m, const solution& sol, std::span<const control_interpolant* const> controls,
                 const integrator_settings& settings, const chain_settings& chain, const chained_result& chained,
                 const mission_settings& settings_of_mission);


} // namespace ocpaudit
