#pragma once
/// @file
/// Chained propagation of a multi-phase solution (Stevens 2002, III.D.3 and
/// III.E): one initial state (phase 0's first node) carried through every
/// phase and across every knot, with each phase's own node times and controls
/// (controls are never interpolated across a knot), the miss of the propagated
/// path at each encounter, and the node-aware step limit near the knots.
///
/// Model-independent: how the state crosses a knot is a knot_rule the caller
/// supplies (mission/ gives the physical swingby turn and the stay with the
/// body); without one, the file's delta_v (or the node difference) is added.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/propagator/integrator.hpp"
#include "ocpaudit/propagator/interpolant.hpp"
#include "ocpaudit/propagator/propagate.hpp"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ocpaudit {

/// What a knot rule does to the propagated state at one knot.
struct knot_jump {
    std::string rule;            ///< e.g. "file delta_v", "node difference", "physical turn"
    Eigen::VectorXd state_after; ///< x the propagation of phase k + 1 starts from
    /// d state_after / d state_before, nx x nx.
    Eigen::MatrixXd jacobian;
    /// The same rule applied to the solution's own x(k, last), minus the
    /// solution's x(k + 1, first): what the jump itself gets wrong.
    Eigen::VectorXd jump_error;
    /// rad, when the rule turns a velocity (else 0): the angle of the turn,
    /// signed by its sense about z (the ecliptic normal), so a planar turn's sign
    /// says clockwise or counter-clockwise.
    double turn_angle = 0.0;
    double v_inf = 0.0;          ///< when the rule works with an excess speed (else 0)
};

/// How the chain crosses knot k, given the propagated state at the last node of
/// phase k; std::nullopt leaves that knot to file_delta_v_jump.
using knot_rule = std::function<std::optional<knot_jump>(std::size_t k, const Eigen::VectorXd& before)>;

/// The default rule: add the knot's delta_v or, when it has none, the node
/// difference x(k+1, first) - x(k, last). Any model, every knot kind.
[[nodiscard]] knot_jump file_delta_v_jump(const solution& sol, std::size_t k, const Eigen::VectorXd& before);

/// dx/dt = f(x, u(t, x)) of @p m with the controls of @p u (both must outlive it). No allocation per call.
[[nodiscard]] rhs_function control_rhs(const model& m, const control_interpolant& u);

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
    /// The knot crossings; empty: file_delta_v_jump at every knot.
    knot_rule rule;
    /// Node intervals on each side of a knot whose step is bounded (0: none).
    int knot_window = default_knot_window;
    /// Within the window, max_step = min(settings.max_step or inf, local node spacing / this).
    double knot_step_fraction = default_knot_step_fraction;
};

/// What the chained propagation did at knot k (between phase k and k + 1).
struct knot_crossing {
    knot_kind kind = knot_kind::continuous;
    std::string body;
    std::string rule;              ///< knot_jump::rule, or "not applied: phase failed"
    Eigen::VectorXd state_before;  ///< propagated x at the last node of phase k
    Eigen::VectorXd state_after;   ///< x the propagation of phase k + 1 starts from
    /// The same rule applied to the solution's own x(k, last), minus the
    /// solution's x(k + 1, first): what the jump itself gets wrong (zero when
    /// the solution is consistent with the rule).
    Eigen::VectorXd jump_error;
    /// d state_after / d state_before of the rule (identity, rotation of the
    /// velocity block, or zero when riding with the body).
    Eigen::MatrixXd jump_jacobian;
    double turn_angle = 0.0;       ///< knot_jump::turn_angle
    double v_inf = 0.0;            ///< knot_jump::v_inf
    /// t(k + 1, first) - t(k, last). The propagation restarts at phase k + 1's
    /// first time; a rule may span the gap (a stay riding with the body).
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
/// The same with @p kinds[k] for phase k. @throws input_error unless one kind per phase.
[[nodiscard]] phase_interpolants make_phase_interpolants(const std::vector<interpolant_kind>& kinds,
                                                         const solution& sol, const model& m);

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
/// @p sol must be valid (validate_solution, core/validate_solution.hpp).
/// @throws std::logic_error when it is not, when the interpolants are not one
///         per phase, or when a rule returns a jump of the wrong size.
[[nodiscard]] chained_result propagate_chained(const model& m, const solution& sol,
                                               std::span<const control_interpolant* const> controls,
                                               const integrator_settings& settings, const chain_settings& chain);

/// As above, building each phase's interpolant of @p kind.
[[nodiscard]] chained_result propagate_chained(const model& m, const solution& sol, interpolant_kind kind,
                                               const integrator_settings& settings, const chain_settings& chain);

} // namespace ocpaudit
