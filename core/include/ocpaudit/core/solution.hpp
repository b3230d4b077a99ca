#pragma once
/// @file
/// In-memory form of a solution file (format version 1, see docs/solution-format.md).
/// A solution is a list of phases joined by knots, so single- and multi-phase
/// solutions share one type.

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ocpaudit {

/// Component names a file declares for its matrices (`@names`, split at the
/// commas, blanks around a name removed); std::nullopt where the file has none.
/// A reader fills them and validate_solution compares them with the model's;
/// a phase built in memory leaves them empty, its columns being the model's.
struct declared_names {
    std::optional<std::vector<std::string>> states;
    std::optional<std::vector<std::string>> controls;
    std::optional<std::vector<std::string>> costates;
    std::optional<std::vector<std::string>> control_multipliers;
};

/// The points each interval of an hp mesh is made of (docs/solution-format.md,
/// `/phases/k/mesh/@points`): Legendre-Gauss-Lobatto (both ends), Legendre-Gauss-
/// Radau (the start and the interior points; the next interval's start closes it,
/// as GPOPS-II lists them), Legendre-Gauss (interior points, closed by the
/// boundaries), Chebyshev-Gauss-Lobatto, or another set.
enum class mesh_points { lgl, lgr, lg, cgl, other };

/// An hp mesh of one phase: interval j spans nodes interval_start_nodes[j] to
/// interval_start_nodes[j + 1] inclusive (the last to node N - 1); the boundary
/// node is listed once and shared by the two intervals it joins.
struct phase_mesh {
    std::vector<Eigen::Index> interval_start_nodes; ///< K entries, strictly increasing, the first 0, each < N - 1
    mesh_points points = mesh_points::other;

    [[nodiscard]] std::size_t intervals() const { return interval_start_nodes.size(); }
    /// First and last node of interval @p j (inclusive), for @p n nodes in the phase.
    [[nodiscard]] std::pair<Eigen::Index, Eigen::Index> interval(std::size_t j, Eigen::Index n) const
    {
        return {interval_start_nodes[j], j + 1 < interval_start_nodes.size() ? interval_start_nodes[j + 1] : n - 1};
    }
};

/// Node data of one phase. Rows are nodes, columns are components. The shapes
/// and the other rules of docs/solution-format.md hold once validate_solution
/// (validate_solution.hpp) has accepted the solution; a reader's raw result
/// holds whatever the file holds.
struct phase {
    std::string name;                               ///< optional `@name`
    Eigen::VectorXd time;                           ///< N, strictly increasing
    Eigen::MatrixXd states;                         ///< N x nx
    Eigen::MatrixXd controls;                       ///< N x nu
    std::optional<Eigen::MatrixXd> costates;        ///< N x nx
    std::optional<Eigen::VectorXd> hamiltonian;     ///< N, the producer's own H
    std::optional<Eigen::MatrixXd> control_multipliers; ///< N x nu
    declared_names names;                           ///< as read from the file
    /// The phase's hp mesh (optional `/phases/k/mesh`); std::nullopt: one
    /// interval, or none declared.
    std::optional<phase_mesh> mesh;

    [[nodiscard]] Eigen::Index nodes() const { return time.size(); }
    [[nodiscard]] double t0() const { return time(0); }
    [[nodiscard]] double tf() const { return time(time.size() - 1); }
};

enum class knot_kind { continuous, swingby, impulse, stay };

/// Junction between phase k and phase k + 1.
struct knot {
    knot_kind kind = knot_kind::continuous;
    std::string body;                      ///< optional, e.g. "mars"
    std::optional<Eigen::VectorXd> delta_v; ///< nx, x(k+1, first) - x(k, last)
};

enum class cost_kind {
    minimum_time, ///< running cost F = 1
    mayer         ///< F = 0
};

struct solution {
    std::string source;                    ///< file it was read from (for messages)
    int format_version = 1;
    std::string model;                     ///< model id, e.g. "sail2d-polar"
    cost_kind cost = cost_kind::minimum_time;
    std::string producer;
    std::map<std::string, double> parameters;
    /// The solution's free scalars (optional `/static_parameters`, one named
    /// attribute each, GPOPS-II's `parameter`), e.g. a departure true anomaly;
    /// empty when the file has none. Case events and the report use them by name.
    std::map<std::string, double> static_parameters;
    std::vector<phase> phases;
    std::vector<knot> knots;               ///< phases.size() - 1 entries
};

/// F of H = F + lambda . f for the cost kind.
[[nodiscard]] double running_cost(cost_kind cost);

[[nodiscard]] const char* to_string(cost_kind cost);
[[nodiscard]] const char* to_string(knot_kind kind);
/// @return std::nullopt when @p text names no cost kind.
[[nodiscard]] std::optional<cost_kind> cost_kind_from_string(const std::string& text);
[[nodiscard]] std::optional<knot_kind> knot_kind_from_string(const std::string& text);
[[nodiscard]] const char* to_string(mesh_points points);
[[nodiscard]] std::optional<mesh_points> mesh_points_from_string(const std::string& text);

} // namespace ocpaudit
