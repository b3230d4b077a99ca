#pragma once
/// @file
/// The physical knot rules of the chained propagation (Stevens 2002, III.D.3):
/// a zero-sphere swingby turns the propagated V_inf, a stay rides with the
/// body. Worked in the model's Cartesian geometry; no state is named here.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/mission/mission_settings.hpp"
#include "ocpaudit/propagator/chained_propagation.hpp"

#include <optional>
#include <string>

namespace ocpaudit {

/// How the propagated state crosses a knot.
enum class jump_mode {
    /// Add the knot's delta_v; when the knot has none, the node difference
    /// x(k+1, first) - x(k, last) (file_delta_v_jump). Every knot kind, any model.
    file_delta_v,
    /// Swingby knots: the propagated V_inf- (velocity relative to the body,
    /// body_velocity_at) is turned as the solution's own V_inf- turns into its
    /// V_inf+ (the rotation about V_inf- x V_inf+ by the angle between them, in
    /// the local frame of each side's position), keeping |V_inf| (zero-sphere
    /// patched conic); position unchanged. Stay knots: the spacecraft rides with
    /// the body over the time gap, so phase k + 1 starts from the body's state
    /// on its orbit (core/orbit.hpp: Kepler's equation over the gap) from the true
    /// anomaly of the solution's knot position (the solution says the body is
    /// there; on a circular orbit of radius a, advanced by n gap); the
    /// incoming miss does not carry over (the encounter misses report it).
    /// Continuous and impulse knots: as file_delta_v. Needs the model's geometry.
    physical_turn
};

[[nodiscard]] const char* to_string(jump_mode mode);
[[nodiscard]] std::optional<jump_mode> jump_mode_from_string(const std::string& text);

/// The chain's knot rule for @p mode, over @p sol with the bodies of @p settings
/// (a body the settings do not know, or a knot without @body, moves on the
/// circular coplanar orbit of the solution's knot position). @p m and @p sol must outlive the rule
/// (@p settings is copied).
/// Empty for file_delta_v. The rule's Jacobian is central differences of the
/// rule itself (it is smooth; step 1e-7 relative, error ~1e-9).
/// @throws std::logic_error for physical_turn with a model that declares no
///         geometry (callers ask capabilities() first).
[[nodiscard]] knot_rule make_knot_rule(jump_mode mode, const model& m, const solution& sol,
                                       const mission_settings& settings);

} // namespace ocpaudit
