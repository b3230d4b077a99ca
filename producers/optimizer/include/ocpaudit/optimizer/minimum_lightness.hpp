#pragma once
/// @file
/// The minimum lightness number of the synodic double-rendezvous cycler (thesis:
/// beta = 0.297): the smallest beta for which Earth-Mars-Earth with rendezvous at
/// both ends (a free stay at Mars, Earth's phasing on return) fits in one synodic
/// period. The total minimum time T(beta) falls as beta grows, so the root of
/// T(beta) = S is found by bisection; each beta is solved from the cold guess and from
/// the last feasible solution, keeping the better.

#include "ocpaudit/optimizer/fixed_mesh.hpp"
#include "ocpaudit/optimizer/ps_problem.hpp"
#include "ocpaudit/optimizer/pseudospectral.hpp"

#include <vector>

namespace ocpaudit::optimizer {

struct lightness_step {
    double beta = 0.0;
    double total_time = 0.0;  ///< minimum total time at beta, TU (NaN when unconverged)
    bool converged = false;
    int iterations = 0;
};

struct lightness_result {
    bool converged = false;   ///< a bracket was found and narrowed to the tolerance
    double beta = 0.0;        ///< the feasible end of the final bracket
    double synodic_period = 0.0;
    ps_result solution;       ///< the double rendezvous at beta (total time <= S; on a mesh, nearest S)
    ps_problem problem;       ///< the problem solution solves (meshed on a fixed mesh)
    std::vector<lightness_step> steps;
};

/// Bisection on [beta_low, beta_high] until the bracket is narrower than
/// @p beta_tolerance. Needs T(beta_low) > S >= T(beta_high); a bracket that does
/// not hold is reported (converged = false), never thrown.
[[nodiscard]] lightness_result minimum_lightness_cycler(const ps_settings& settings, double beta_low = 0.17,
                                                        double beta_high = 0.6, double beta_tolerance = 1e-9);

/// The root of T(beta) = S with every T from solve_on_fixed_mesh (the knotted legs
/// that resolve the swing and the edge-on crossing), by TOMS 748 (Boost.Math) on
/// [beta_low, beta_high] until the bracket is narrower than @p beta_tolerance or
/// max_evaluations solves were made. The solution kept is the evaluated one with the
/// smallest |T - S|, its beta reported; converged = false when an end does not
/// bracket the root or a solve fails (a result, not thrown).
/// @throws input_error unless 0 < beta_low < beta_high.
[[nodiscard]] lightness_result minimum_lightness_on_mesh(const ps_settings& settings, const fixed_mesh_settings& mesh,
                                                         double beta_low, double beta_high,
                                                         double beta_tolerance = 1e-10, int max_evaluations = 24);

} // namespace ocpaudit::optimizer
