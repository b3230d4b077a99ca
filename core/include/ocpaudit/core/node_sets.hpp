#pragma once
/// @file
/// The node sets pseudospectral producers sample a phase (or each interval of an
/// hp mesh) at, and how a phase's nodes are recognised as one of them.
///
/// Every set is given by its listed nodes on [-1, 1], both interval ends
/// included, as a file lists them: n nodes in all.
///   lgl: -1, the roots of P'_(n-1), 1 (Legendre-Gauss-Lobatto);
///   lgr: the n - 1 Legendre-Gauss-Radau points (-1 and the roots of
///        (P_(n-2) + P_(n-1)) / (1 + x)) closed by 1, the next interval's start,
///        as GPOPS-II lists them;
///   lg:  -1, the n - 2 roots of P_(n-2), 1 (Legendre-Gauss, closed by the boundaries);
///   cgl: -cos(pi j / (n - 1)) (Chebyshev-Gauss-Lobatto).
/// A phase's representation says which polynomial the audit builds through its
/// nodes: one over the phase (its nodes are one known set), one per interval of
/// a declared or a detected mesh, or none (the nodes are no known set and no mesh
/// is recognised; a global polynomial through them would be Runge's phenomenon).

#include "ocpaudit/core/solution.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>

namespace ocpaudit {

/// NOTE: |tau_file - tau_set| allowed on [-1, 1] for a match: producers compute
/// their nodes by a few Newton steps (1e-15) and map them to times (rounding of
/// |t| about 1e-16 relative, over intervals as short as 1e-4 of the phase); 1e-9
/// is far above both and far below the spacing of any two sets of 4 or more nodes
/// (LGL(n) and CGL(n) differ by 2e-2 at n = 4, LGL(n) and LGL(n + 1) by more).
inline constexpr double node_set_tolerance = 1e-9;
/// NOTE: the smallest interval a mesh is detected with: 3 nodes match every set
/// whose middle node is 0 (any equally spaced triple), so a mesh of 3-node
/// intervals could not be told from a uniform grid.
inline constexpr int min_detected_interval_nodes = 4;
/// The largest interval a detection tries (hp producers use 3 to 20 points per interval).
inline constexpr int max_detected_interval_nodes = 64;

/// The n listed nodes of @p points on [-1, 1], ascending, both ends included.
/// @throws std::invalid_argument for n < 2, or for mesh_points::other.
[[nodiscard]] Eigen::VectorXd interval_nodes(mesh_points points, int n);

/// The times of @p intervals equal intervals of [t0, tf], each sampled at the
/// @p n listed nodes of @p points (the shared boundaries once: intervals (n - 1)
/// + 1 nodes), with the mesh that describes them.
struct meshed_times {
    Eigen::VectorXd time;
    phase_mesh mesh;
};
/// @throws std::invalid_argument for intervals < 1, n < 2 or mesh_points::other.
[[nodiscard]] meshed_times mesh_times(mesh_points points, int intervals, int n, double t0, double tf);

/// Whether times[first..last] (inclusive), mapped affinely onto [-1, 1], are the
/// listed nodes of @p points to node_set_tolerance.
[[nodiscard]] bool is_node_set(const Eigen::VectorXd& times, Eigen::Index first, Eigen::Index last,
                               mesh_points points);

struct phase_representation {
    enum class source {
        single_set,    ///< one polynomial over the phase: its nodes are one known set
        declared_mesh, ///< one polynomial per interval of the file's /phases/k/mesh
        detected_mesh, ///< one per interval of a mesh recognised in the nodes
        none           ///< no known set, no mesh: no polynomial through all the nodes
    };
    source from = source::none;
    mesh_points points = mesh_points::other; ///< the set of the phase or of its intervals
    /// The intervals (one spanning the phase for single_set); empty for none.
    phase_mesh mesh;

    /// One line for reports, e.g. "10 intervals of LGL nodes (declared mesh)".
    [[nodiscard]] std::string describe() const;
};

/// The representation of @p ph: its declared mesh when it has one; else the
/// single set its nodes are; else a mesh whose every interval is one set of
/// min_detected_interval_nodes or more nodes (the same kind of set throughout);
/// else none.
[[nodiscard]] phase_representation represent(const phase& ph);

} // namespace ocpaudit
