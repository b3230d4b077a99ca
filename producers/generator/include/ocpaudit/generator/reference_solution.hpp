#pragma once
/// @file
/// From a problem of the table to a solution file: the guess (given or scanned),
/// the Newton solve, and the extremal sampled at LGL nodes.

#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/generator/direction_scan.hpp"
#include "ocpaudit/generator/shooting.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ocpaudit::generator {

struct reference_settings {
    shooting_settings shooting{};
    scan_settings scan{};
};

/// The solved extremal, or why there is none.
struct reference_extremal {
    bool converged = false;
    std::string how_guessed;          ///< "given" or "direction scan, N candidates"
    shooting_result shooting{};       ///< of the chosen candidate
    extremal_state final_state{};
    std::vector<shooting_result> attempts; ///< every Newton solve tried, chosen one included
};

/// Solves @p problem: from its given guess, else from every scan candidate,
/// keeping the converged extremal of least tf (minimum time).
[[nodiscard]] reference_extremal solve_reference(const transfer_problem& problem,
                                                 const reference_settings& settings = {});

/// The extremal from z sampled at the @p nodes LGL times of [0, tf] by integrating
/// to each node. Controls are the steering law, H = 1 + lambda . f at each node.
/// @p producer goes to @producer. ok = false (with the reason) when propagation fails.
struct sampled_solution {
    bool ok = false;
    std::string failure;
    solution sol;
};
[[nodiscard]] sampled_solution sample_reference(const transfer_problem& problem, const shooting_unknowns& z,
                                                int nodes, const std::string& producer,
                                                const integration_settings& settings = {});
/// The same at the times @p t (strictly increasing, from 0 to tf = z[3]), e.g.
/// the nodes of an hp mesh (node_sets.hpp mesh_times), with @p mesh as the phase's.
[[nodiscard]] sampled_solution sample_reference_at(const transfer_problem& problem, const shooting_unknowns& z,
                                                   const Eigen::VectorXd& t, std::optional<phase_mesh> mesh,
                                                   const std::string& producer,
                                                   const integration_settings& settings = {});

} // namespace ocpaudit::generator
