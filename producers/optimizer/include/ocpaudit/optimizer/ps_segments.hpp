#pragma once
/// @file
/// Pseudospectral knotting (Ross and Fahroo 2004): each phase of a problem split
/// into segments joined by continuous knots whose times are free, so one global
/// polynomial per segment need not follow a fast control swing across the whole
/// phase. The events and the objective of the original problem see the first
/// segment's start and the last segment's end of each phase.

#include "ocpaudit/optimizer/ps_problem.hpp"
#include "ocpaudit/optimizer/pseudospectral.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ocpaudit::optimizer {

/// @p problem with every phase split into @p segments (>= 1; 1 returns it unchanged).
/// Segment s of phase p is phase p * segments + s; the guesses are the original's
/// split in equal times; each segment lasts at least 1e-2 TU.
/// @throws input_error for segments < 1.
[[nodiscard]] ps_problem segmented(const ps_problem& problem, int segments);

/// @p problem with every phase split on a fixed mesh: phase p gets a knot at each of
/// @p fractions[p] (ascending, strictly inside (0, 1)) of its duration, so the
/// segment boundaries move with t0 and tf but are not free (mesh intervals in the
/// manner of GPOPS-II; no segment can collapse). Segments are numbered phase by
/// phase; a phase with no fractions stays one segment.
/// @throws input_error for a list per phase missing, or fractions not ascending inside (0, 1).
[[nodiscard]] ps_problem meshed(const ps_problem& problem, const std::vector<std::vector<double>>& fractions);

/// States and controls of @p phase (its LGL nodes) at @p times by barycentric
/// Lagrange interpolation; rows of the returned phase follow @p times.
[[nodiscard]] ps_phase_result interpolate_phase(const ps_phase_result& phase, const Eigen::VectorXd& times);

/// Knots a coarse solution suggests for @p segments segments (Ross and Fahroo's
/// knotting, placed by equidistribution): the times at which the control's
/// cumulative variation sum |u_{k+1} - u_k| (linear between nodes) reaches 1/S,
/// 2/S, ... of its total, so the segments share the control's variation and a fast
/// swing gets segments of its own. segments - 1 ascending times inside the phase.
[[nodiscard]] std::vector<double> equidistributed_knots(const ps_phase_result& phase, int segments);

/// A warm start for segmented(problem, S) (S - 1 = every knots[p].size()) from a one-segment
/// solution @p coarse: phase p split at the times knots[p] (ascending, inside it),
/// @p nodes LGL nodes per segment, values interpolated from the coarse phase.
[[nodiscard]] ps_result split_result(const ps_result& coarse, const std::vector<std::vector<double>>& knots,
                                     int nodes);

/// The fractions of [t0, tf] at which @p knots (times) lie.
[[nodiscard]] std::vector<double> fractions_of(const std::vector<double>& knots, double t0, double tf);

/// The times in [t0, tf] at @p fractions of it (fractions_of's inverse).
[[nodiscard]] std::vector<double> times_of(const std::vector<double>& fractions, double t0, double tf);

/// The fractions of each phase's duration at which @p knots (times, per phase of
/// @p coarse, as split_result takes them) lie: a fixed mesh for meshed().
[[nodiscard]] std::vector<std::vector<double>> knot_fractions(const ps_result& coarse,
                                                              const std::vector<std::vector<double>>& knots);

/// The largest relative Legendre tail of @p segment: over its states and controls,
/// (|c_{N-2}| + |c_{N-1}|) / max(1, max |value|), c the Legendre coefficients of the
/// degree N - 1 interpolant at its N LGL nodes. An a posteriori resolution estimate
/// (a resolved smooth function has spectrally decaying coefficients; Gong, Ross and
/// Fahroo's spectral algorithm).
/// @throws input_error for fewer than 3 nodes.
[[nodiscard]] double legendre_tail(const ps_phase_result& segment);

/// p refinement of a mesh: the segments whose Legendre tail is over @c tolerance get
/// more nodes and the problem is solved again from the last solution; the segment
/// boundaries do not move (so no segment can collapse onto a fast control swing).
struct node_refinement {
    /// Largest Legendre tail a segment may keep (see legendre_tail).
    double tolerance = 1e-6;
    int max_passes = 3;        ///< solves after the first
    int max_nodes = 80;        ///< per segment
    double growth = 1.5;       ///< a segment over the tolerance gets ceil(growth N) nodes
};

struct node_refinement_pass {
    std::vector<int> nodes;    ///< per segment, of this solve
    double worst_tail = 0.0;   ///< over its segments
    std::string status;
    int iterations = 0;
    double seconds = 0.0;
    double objective = 0.0;
};

struct node_refinement_result {
    ps_result result;          ///< the last solve
    std::vector<node_refinement_pass> passes; ///< the given solution first, then each solve
    /// Every segment within the tolerance on a converged last solve.
    bool resolved = false;
};

/// Refines @p solved, a converged solution of @p problem, by p refinement; on
/// return the phases of @p problem carry the node counts of the last solve
/// (ps_phase::nodes). A solve the shared acceptance rule does not adopt (adoptable,
/// acceptance.hpp) ends the refinement with the previous solution (resolved = false;
/// the rejected solve is the last pass, with no nodes and no tail).
/// @throws input_error for a tolerance that is not positive, growth <= 1, or a solution
///         with another number of phases than @p problem.
[[nodiscard]] node_refinement_result refine_nodes(ps_problem& problem, const ps_settings& settings, ps_result solved,
                                                  const node_refinement& refinement);

} // namespace ocpaudit::optimizer
