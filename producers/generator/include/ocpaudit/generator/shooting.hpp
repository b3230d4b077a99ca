#pragma once
/// @file
/// Newton solve of the shooting equations (transfer_problem.hpp) with SUNDIALS
/// KINSOL: line-search globalised Newton, dense linear solver, and a
/// central-difference Jacobian re-evaluated at every iteration.

#include "ocpaudit/generator/transfer_problem.hpp"

#include <array>
#include <string>

namespace ocpaudit::generator {

struct shooting_settings {
    integration_settings integration{};
    /// NOTE: stop when max |residual| < 1e-12: the terminal values themselves
    /// carry about 1e-12 of integration error (integration_settings), so a
    /// tighter goal would chase noise.
    double residual_tolerance = 1e-12;
    /// NOTE: KINSOL may stop on a tiny step (noise floor) before reaching
    /// residual_tolerance; such a stop still counts as converged below this.
    double accept_tolerance = 1e-10;
    /// NOTE: relative step of the central differences: truncation ~ h^2 ~ 1e-12,
    /// integration noise / h ~ 1e-13 / 1e-5 ~ 1e-8, both far below what Newton needs.
    double jacobian_step = 1e-5;
    long max_iterations = 60;
    /// Whether a failed line search below accept_tolerance counts as converged
    /// (solve_newton, newton_solve.hpp). NOTE: the planar shooting never needs it
    /// and keeps it off; the 3-D transfers' 9 conditions carry ~1e-12 of
    /// integration noise (costates ~15), where no step decreases them further.
    bool line_search_stall_converges = true;
};

/// Outcome of the Newton solve (a failure is a value with a message, never thrown).
struct shooting_result {
    bool converged = false;
    std::string message;                ///< KINSOL's return flag name and, on failure, why
    shooting_unknowns z{};              ///< last iterate
    std::array<double, 4> residual{};   ///< at z
    double residual_norm = 0.0;         ///< max |residual| at z
    long iterations = 0;                ///< Newton iterations
    long residual_evaluations = 0;      ///< shooting propagations, Jacobian included
};

/// The shooting residual of @p problem at @p z; ok = false when the propagation fails.
struct residual_evaluation {
    bool ok = false;
    std::array<double, 4> residual{};
    extremal_state final_state{};
};
[[nodiscard]] residual_evaluation evaluate_residual(const transfer_problem& problem, const sail2d_polar& model,
                                                    const shooting_unknowns& z, const integration_settings& settings);

[[nodiscard]] shooting_result solve_shooting(const transfer_problem& problem, const sail2d_polar& model,
                                             const shooting_unknowns& guess, const shooting_settings& settings = {});

} // namespace ocpaudit::generator
