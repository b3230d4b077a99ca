#pragma once
/// @file
/// The minimum lightness number of the synodic double-rendezvous cycler (thesis:
/// beta = 0.297): the smallest beta for which Earth-Mars-Earth with rendezvous at
/// both ends (a free stay at Mars, Earth's phasing on return) fits in one synodic
/// period. The total minimum time T(beta) falls as beta grows, so the root of
/// T(beta) = S is found by bisection; each beta is solved from the cold guess and from
/// the last feasible solution, keeping the better.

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
    ps_result solution;       ///< the double rendezvous at beta (total time <= S)
    std::vector<lightness_step> steps;
};

/// Bisection on [beta_low, beta_high] until the bracket is narrower than
/// @p beta_tolerance. Needs T(beta_low) > S >= T(beta_high); a bracket that does
/// not hold is reported (converged = false), never thrown.
[[nodiscard]] lightness_result minimum_lightness_cycler(const ps_settings& settings, double beta_low = 0.17,
                                                        double beta_high = 0.6, double beta_tolerance = 1e-9);

} // namespace ocpaudit::optimizer
