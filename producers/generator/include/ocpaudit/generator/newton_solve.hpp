#pragma once
/// @file
/// Newton's method on n equations in n unknowns with SUNDIALS KINSOL:
/// line-search globalisation, dense linear solver, a central-difference Jacobian
/// re-evaluated at every iteration, stopping and acceptance by shooting_settings.
/// The one KINSOL driver of the generator: the planar shooting (shooting.hpp)
/// and the 3-D transfers (orbit_transfer_problem.hpp) both run on it. Converged:
/// KINSOL stopped on its residual or step test (or its line search failed, when
/// settings.line_search_stall_converges), and max |residual| < accept_tolerance.

#include "ocpaudit/generator/shooting.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ocpaudit::generator {

/// The residual at z (same size as z), or std::nullopt when it cannot be
/// evaluated there (a propagation that fails): KINSOL then shortens its step.
using residual_function = std::function<std::optional<std::vector<double>>(const std::vector<double>&)>;

/// Outcome of the Newton solve (a failure is a value with a message, never thrown).
struct newton_result {
    bool converged = false;
    std::string message;            ///< KINSOL's return flag name and, on failure, why
    std::vector<double> z;          ///< last iterate
    std::vector<double> residual;   ///< at z (empty when it does not evaluate)
    double residual_norm = 0.0;     ///< max |residual| at z
    long iterations = 0;
    long residual_evaluations = 0;  ///< Jacobian included
};

/// Solves f(z) = 0 from @p guess. @p constraints per unknown in KINSOL's
/// convention (0 free, 2 kept > 0). Uses @p settings' residual, acceptance and
/// Jacobian-step tolerances and iteration limit (its integration part is the
/// caller's business). @throws std::invalid_argument when the sizes differ.
[[nodiscard]] newton_result solve_newton(const residual_function& f, const std::vector<double>& guess,
                                         const std::vector<double>& constraints,
                                         const shooting_settings& settings);

} // namespace ocpaudit::generator
