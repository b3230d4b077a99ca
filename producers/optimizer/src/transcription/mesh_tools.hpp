#pragma once
/// @file
/// Internal to the optimizer: the model-generic pieces of a mesh that the fixed-mesh
/// stages share (the segments of a phase, warm starts on a new mesh). Nothing here
/// knows a model's heuristics.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/optimizer/ps_problem.hpp"
#include "ocpaudit/optimizer/pseudospectral.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <utility>
#include <vector>

namespace ocpaudit::optimizer {

/// A solve on a fixed mesh: the meshed problem (segments with their node counts and
/// branches), its solution, and its knots' fractions per phase.
struct mesh_state {
    ps_problem problem;
    ps_result result;
    std::vector<std::vector<double>> fractions;
};

/// The segments of @p r (meshed numbering, fractions[p].size() + 1 per phase) of phase @p p.
[[nodiscard]] std::vector<ps_phase_result> phase_segments(const ps_result& r,
                                                          const std::vector<std::vector<double>>& fractions,
                                                          std::size_t p);

/// The first and last time of consecutive segments.
[[nodiscard]] std::pair<double, double> span_of(const std::vector<ps_phase_result>& segs);

/// The index, in @p segs (consecutive), of the segment whose span holds @p t.
[[nodiscard]] std::size_t segment_holding(const std::vector<ps_phase_result>& segs, double t);

/// States and controls (by interpolate_phase) and, when the segments have them,
/// costates (barycentric Lagrange of states and costates) of consecutive segments
/// @p segs at @p times, each time interpolated in the segment that holds it.
[[nodiscard]] ps_phase_result sample_segments(const std::vector<ps_phase_result>& segs, const Eigen::VectorXd& times);

/// A warm start on a new mesh (knot times @p knots per phase) from @p old on the mesh
/// @p old_fractions: each new segment's LGL times (nodes[i] of them for segment i,
/// meshed numbering) interpolated in the old segment that holds them (costates too,
/// when @p old has them).
[[nodiscard]] ps_result remesh(const ps_result& old, const std::vector<std::vector<double>>& old_fractions,
                               const std::vector<std::vector<double>>& knots, const std::vector<int>& nodes);

/// remesh() with @p nodes on every segment.
[[nodiscard]] ps_result remesh(const ps_result& old, const std::vector<std::vector<double>>& old_fractions,
                               const std::vector<std::vector<double>>& knots, int nodes);

/// remesh() with every node's control replaced by the steering law of the old
/// solution's interpolated states and costates (on the branch nearest the
/// interpolated control when @p periodic).
[[nodiscard]] ps_result steering_remesh(const model& m, const ps_result& old,
                                        const std::vector<std::vector<double>>& old_fractions,
                                        const std::vector<std::vector<double>>& knots, int nodes, bool periodic);

/// The node count of each phase of @p r.
[[nodiscard]] std::vector<int> node_counts(const ps_result& r);

/// The warm start for @p old on the same segments with their knots moved to @p knots
/// (per phase, as many as before): each segment of @p old evaluated at its own new
/// LGL times (as many nodes as before), extrapolated across a knot that moved outward.
[[nodiscard]] ps_result moved_warm_start(const ps_result& old, const std::vector<std::vector<double>>& knots);

/// A segment's branch marks (fixed_branch, hold_first_control, hold_last_control)
/// carried to the segment that replaces it on a new mesh.
void carry_branch(const ps_phase& from, ps_phase& to);

} // namespace ocpaudit::optimizer
