#pragma once
/// @file
/// The sail heuristics' knot placement: knots at the switches of the steering law and
/// at its wrap crossings. Where the primer (the velocity costates of the sail) passes
/// close to zero, the control that minimises H turns by up to pi within a small
/// fraction of a phase (README.md has the cycler's figures). One polynomial cannot follow that and equidistributing the
/// control's variation does not put a knot on it; a knot there lets the control
/// turn between two smooth segments. The switch is found from a coarse solution's
/// costates: the steering law is sampled densely along its interpolated states and
/// costates, and the knots go to the fastest turns.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/optimizer/pseudospectral.hpp"

#include <span>
#include <vector>

namespace ocpaudit::optimizer {

/// Up to @p count knot times inside @p phase (ascending) at the largest local maxima
/// of the turn rate |du*/dt| of the steering law u* = m.optimal_control(x, lambda),
/// with x and lambda the phase's states and costates interpolated through its nodes.
/// With @p periodic the controls are angles with the period of their bounds and
/// u* is unwrapped before differencing. Two knots are at least
/// switch_knot_separation of the duration apart and from the phase's ends; fewer
/// than @p count come back when the rate has fewer such maxima.
/// @throws input_error for count < 0 or a phase with fewer than 3 nodes or no costates.
[[nodiscard]] std::vector<double> steering_switch_knots(const model& m, const ps_phase_result& phase, int count,
                                                        bool periodic);

/// The control's authority over H at (x, lambda): max over the controls of H minus
/// min over them (H at the steering law), the maximum over a grid of
/// authority_grid points per control across its bounds. For the sail it is
/// proportional to |lambda_v| beta / r^2: zero where the primer vanishes, the
/// instant at which the steering law may jump without cost.
/// @throws input_error for a model with more than 2 controls (the grid).
[[nodiscard]] double control_authority(const model& m, std::span<const double> x, std::span<const double> lambda);

/// A switch of the steering law: where the control's authority over H is least.
struct switch_point {
    double time = 0.0;
    /// The turn's time scale tau of the fit A^2 = s^2 ((t - t*)^2 + tau^2) (A(t*) / s:
    /// the primer passes the origin at distance |lambda_v|min = tau |dlambda_v/dt|,
    /// and the cone angle turns by most of its swing within t* +- a few tau); 0 when
    /// the authority vanishes at t* (a jump).
    double width = 0.0;
};

/// The switch within [around - half_width, around + half_width] (clipped to the
/// segments): the least control_authority over consecutive @p segments of one phase
/// (states and costates interpolated per segment), sampled at switch resolution, with
/// t* and tau from a least-squares parabola through A^2 near the smallest sample (the
/// authority is ~|lambda_v|, and lambda_v is close to linear in t near its null):
/// within 4 tau of the vertex, 16 sample intervals at least, refitted until the vertex
/// settles. The smallest sample itself, with tau = 0, when the fit has no minimum inside.
[[nodiscard]] switch_point least_authority(const model& m, const std::vector<ps_phase_result>& segments,
                                           double around, double half_width);

/// The times within [from, to] (ascending) at which the steering law u* of
/// consecutive @p segments of one phase (states and costates interpolated in the
/// segment holding each time) crosses the wrap boundary of a periodic control: u*
/// leaves [lo, hi] through one bound and comes back through the other (the sail:
/// edge-on, the primer pointing at the Sun). Each is located by bisection to
/// rounding between samples at switch resolution (switch_samples over [from, to]).
/// The dynamics are only C^1 in time there, so a wrap knot belongs at each (NOTES.md,
/// "Wrap knots").
/// @throws input_error for segments without costates.
[[nodiscard]] std::vector<double> wrap_crossings(const model& m, const std::vector<ps_phase_result>& segments,
                                                 double from, double to);

/// control_authority at each of @p times over consecutive @p segments of one phase
/// (states and costates interpolated in the segment holding it), relative to its
/// largest value over them (switch_samples samples, taken once); 0 when it vanishes
/// everywhere.
[[nodiscard]] std::vector<double> authority_fractions(const model& m, const std::vector<ps_phase_result>& segments,
                                                      const std::vector<double>& times);

} // namespace ocpaudit::optimizer
