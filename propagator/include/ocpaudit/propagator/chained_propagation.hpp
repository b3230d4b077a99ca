#pragma once
/// @file
/// Chained propagation of a multi-phase solution (Stevens 2002, III.D.3 and
/// III.E): one initial state (phase 0's first node) carried through every
/// phase and across every knot, with each phase's own node times and controls
/// (controls are never interpolated across a knot), the miss of the propagated
/// path at each encounter, and the node-aware step limit near the knots.
///
/// The jumps, the body geometry and the encounter figures assume the planar
/// polar state x = [r, theta, u, v] (sail2d-polar) where they need positions or
/// velocities: see the @throws of each function. The `file_delta_v` jumps are
/// model-independent.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/propagator/integrator.hpp"
#include "ocpaudit/propagator/interpolant.hpp"
#include "ocpaudit/propagator/propagate.hpp"

#include <Eigen/Core>

#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ocpaudit {

/// How the propagated state crosses a knot.
enum class jump_mode {
    /// Add the knot's delta_v; when the knot has none, the node difference
    /// x(k+1, first) - x(k, last). Every knot kind, any model.
    file_delta_v,
    /// Swingby knots: the propagated V_inf- (velocity relative to the body) is
    /// rotated by the solution's own turn angle (the signed angle from the
    /// solution's V_inf- to its V_inf+), keeping |V_inf| (zero-sphere patched
    /// conic); position unchanged. Stay knots: the spacecraft rides with the
    /// body over the time gap, so phase k + 1 starts from the body's state
    /// [a, theta_k + n gap, 0, sqrt(mu/a)], n = sqrt(mu/a^3), where theta_k is
    /// the solution's knot angle (the solution says the body is there); the
    /// incoming miss does not carry over (encounter_misses reports it).
    /// Continuous and impulse knots: as file_delta_v.
    physical_turn
};

[[nodiscard]] const char* to_string(jump_mode mode);
[[nodiscard]] std::optional<jump_mode> jump_mode_from_string(const std::string& text);

/// Circular heliocentric orbit radii of the bodies, DU: earth 1, mars 1.524 (thesis Table 1).
[[nodiscard]] std::map<std::string, double> default_body_orbit_radii();
/// Equatorial radii of the bodies, km: earth 6378.14, mars 3396.19.
[[nodiscard]] std::map<std::string, double> default_body_radii_km();

// NOTE: defaults of the node-aware step limit. LGL nodes crowd towards the
// ends of a phase (end spacing ~ T pi^2 / (2 N^2) against T pi / (2 N) in the
// middle), which is where a phase meets a knot and where the velocity and the
// control change fastest in a flyby. An adaptive step sized on the smooth
// middle of the phase covers such an end interval in one step and never sees
// the control's variation inside it. Bounding the step there is the remedy
// issue 4 takes from the thesis (III.E) for re-propagation error gathered at
// the phase ends (not re-derived here). Three intervals cover the visibly compressed LGL end spacing
// (N >= 16) and a quarter of the local spacing forces at least four steps per
// interval, which leaves the interior (where the adaptive step is already
// small compared with the node spacing) alone.
inline constexpr int default_knot_window = 3;
inline constexpr double default_knot_step_fraction = 4.0;

struct chain_settings {
    jump_mode jump = jump_mode::file_delta_v;
    /// Circular orbit radius (DU) by body name, for V_body = (0, sqrt(mu/a)) at
    /// swingby knots and the body's motion over a stay. A body not listed (or a
    /// knot without @body) uses the radius of the solution's knot node.
    std::map<std::string, double> body_orbit_radius = default_body_orbit_radii();
    double central_mu = 1.0; ///< the Sun's mu in canonical units
    /// Node intervals on each side of a knot whose step is bounded (0: none).
    int knot_window = default_knot_window;
    /// Within the window, max_step = min(settings.max_step or inf, local node spacing / this).
    double knot_step_fraction = default_knot_step_fraction;
};

/// What the chained propagation did at knot k (between phase k and k + 1).
struct knot_crossing {
    knot_kind kind = knot_kind::continuous;
    std::string body;
    std::string rule;              ///< "file delta_v", "node difference", "physical turn", "ride with body"
    Eigen::VectorXd state_before;  ///< propagated x at the last node of phase k
    Eigen::VectorXd state_after;   ///< x the propagation of phase k + 1 starts from
    /// The same rule applied to the solution's own x(k, last), minus the
    /// solution's x(k + 1, first): what the jump itself gets wrong (zero when
    /// the solution is consistent with the rule).
    Eigen::VectorXd jump_error;
    /// d state_after / d state_before of the rule (identity, rotation of the
    /// velocity block, or zero when riding with the body).
    Eigen::MatrixXd jump_jacobian;
    double turn_angle = 0.0;       ///< rad, signed, swingby with physical_turn (0 otherwise)
    double v_inf = 0.0;            ///< |propagated V_inf-|, swingby with physical_turn
    /// t(k + 1, first) - t(k, last): spanned by the body's motion at a stay
    /// knot with physical_turn; any other rule crosses the knot instantly and
    /// restarts at phase k + 1's first time, so a gap there is only reported.
    double time_gap = 0.0;
    bool applied = false;          ///< false when phase k failed
};

struct chained_result {
    bool success = false;
    std::string message;                  ///< first failure, empty on success
    std::vector<phase_propagation> phases; ///< per phase: states at its node times (NaN where not reached)
    std::vector<knot_crossing> knots;
    integration_stats stats;              ///< summed over the phases
};

/// One control interpolant per phase, each over its own phase's nodes only.
struct phase_interpolants {
    std::vector<std::unique_ptr<control_interpolant>> owned;
    std::vector<const control_interpolant*> view; ///< what the functions below take
};

/// make_control_interpolant(kind, sol.phases[k], m) for every phase (@p m must outlive the result).
/// @throws input_error as make_control_interpolant.
[[nodiscard]] phase_interpolants make_phase_interpolants(interpolant_kind kind, const solution& sol,
                                                         const model& m);

/// Per node interval of @p ph (N - 1 entries) the step bound the integrator
/// gets: settings.max_step (0: none), and within chain.knot_window intervals
/// of a knot before the phase (@p knot_before) or after it (@p knot_after)
/// min(settings.max_step or inf, spacing / chain.knot_step_fraction).
[[nodiscard]] std::vector<double> knot_aware_max_steps(const phase& ph, bool knot_before, bool knot_after,
                                                       const integrator_settings& settings,
                                                       const chain_settings& chain);

/// Integrates over @p times (ascending) stopping at each, interval i with the
/// step bound max_steps[i] (0: none). Consecutive intervals with the same bound
/// share one integrator call; each call is made with @p settings but that bound.
[[nodiscard]] integration_result integrate_with_step_bounds(const rhs_function& rhs, std::span<const double> y0,
                                                            std::span<const double> times,
                                                            std::span<const double> max_steps,
                                                            const integrator_settings& settings);

/// Propagates phase 0 from its first node, applies the knot rule, continues
/// with phase 1 from the jumped state over its own node times with
/// controls[1], and so on. A phase that fails ends the chain (later phases
/// hold NaN and say why); failure is a value, never thrown.
/// @p controls: one per phase, e.g. make_control_interpolant(kind, sol.phases[k], m).
/// @throws input_error when the phase/knot counts or shapes do not fit, or
///         when physical_turn meets a model whose state is not [r, theta, u, v].
[[nodiscard]] chained_result propagate_chained(const model& m, const solution& sol,
                                               std::span<const control_interpolant* const> controls,
                                               const integrator_settings& settings, const chain_settings& chain);

/// As above, building each phase's interpolant of @p kind.
[[nodiscard]] chained_result propagate_chained(const model& m, const solution& sol, interpolant_kind kind,
                                               const integrator_settings& settings, const chain_settings& chain);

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
/// @p body_radius_km: by body name (see default_body_radii_km()).
/// @throws input_error when the model's state is not [r, theta, u, v] or the sizes do not fit.
[[nodiscard]] std::vector<encounter_miss>
encounter_misses(const model& m, const solution& sol, std::span<const control_interpolant* const> controls,
                 const integrator_settings& settings, const chain_settings& chain, const chained_result& chained,
                 const std::map<std::string, double>& body_radius_km);

} // namespace ocpaudit
