#pragma once
/// @file
/// Legendre pseudospectral transcription (DIDO style, Stevens 2002; Fahroo and
/// Ross 2001) of a single-phase minimum-time problem, solved with IPOPT, and the
/// covector mapping that turns the NLP multipliers into costates.
///
/// Unknowns: states X (N x nx) and controls U (N x nu) at the N LGL nodes of
/// [0, tf], and tf. Constraints: the defects D X - (tf / 2) f(X, U) = 0 at every
/// node, the fixed initial state and the fixed final components. Cost: tf.

#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/optimizer/ps_transfer.hpp"

#include <Eigen/Core>

#include <string>

namespace ocpaudit::optimizer {

struct ps_settings {
    int nodes = 16;
    /// IPOPT `tol` (scaled NLP error).
    double tolerance = 1e-10;
    /// IPOPT `constr_viol_tol` (absolute constraint violation, canonical units).
    double constraint_tolerance = 1e-12;
    int max_iterations = 3000;
    /// IPOPT `limited_memory_max_history`.
    // NOTE: 30, not IPOPT's 6: measured on the flyby, 16 nodes converge in 95
    // iterations instead of 635, and 40 nodes reach tf to 9e-5 instead of
    // stopping at 3000 iterations with the constraints violated by 5e-4.
    int lbfgs_history = 30;
    int print_level = 0; ///< IPOPT print_level (0 = silent, 5 = per iteration)
};

struct ps_result {
    bool converged = false;        ///< Solve_Succeeded or Solved_To_Acceptable_Level
    std::string status;            ///< IPOPT's return status
    int iterations = 0;
    double seconds = 0.0;          ///< wall time of IpoptApplication::OptimizeTNLP
    double tf = 0.0;
    Eigen::VectorXd time;          ///< N LGL times on [0, tf]
    Eigen::MatrixXd states;        ///< N x nx
    Eigen::MatrixXd controls;      ///< N x nu
    /// Covector mapping lambda_k = -nu_k / w_k (see pseudospectral.cpp), N x nx.
    Eigen::MatrixXd costates;
    Eigen::VectorXd hamiltonian;   ///< 1 + lambda . f at the nodes
    double max_defect = 0.0;       ///< largest |defect| or boundary violation at the solution
};

/// Solves @p transfer. A failed solve is a result (converged = false), never thrown.
/// @throws input_error for a model without an analytic dynamics_jacobian or bad sizes.
[[nodiscard]] ps_result solve_pseudospectral(const ps_transfer& transfer, const ps_settings& settings);

/// The result as a version-1 solution (one phase, costates, hamiltonian, @producer).
[[nodiscard]] solution to_solution(const ps_transfer& transfer, const ps_settings& settings,
                                   const ps_result& result);

/// The @producer text: optimizer, transcription and IPOPT settings (no timings,
/// so regenerated files are comparable).
[[nodiscard]] std::string producer_text(const ps_settings& settings, const std::string& status);

} // namespace ocpaudit::optimizer
