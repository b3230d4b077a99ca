#pragma once
/// @file
/// Legendre pseudospectral transcription (DIDO style, Stevens 2002; Fahroo and
/// Ross 2001) of a multi-phase problem, solved with IPOPT, and the costates from
/// the NLP multipliers by the covector mapping with the closure conditions.
///
/// Unknowns per phase p: states X (N x nx) and controls U (N x nu) at the N LGL
/// nodes of [t0, tf], t0 and tf; then the free parameters. Constraints: the
/// defects D X - ((tf - t0) / 2) f(X, U) = 0 at every node, the problem's events
/// and tf - t0 within the phase's duration bounds.

#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/optimizer/ps_problem.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace ocpaudit {
class model;
}

namespace ocpaudit::optimizer {

enum class costate_estimate {
    /// lambda_k = -nu_k / w_k alone: the LGL covector mapping without closure.
    multipliers,
    /// The covector mapping with the closure conditions (see costate_closure.hpp).
    closure
};

struct ps_settings {
    int nodes = 16;                 ///< per phase, unless the phase sets its own
    /// IPOPT `tol` (scaled NLP error).
    double tolerance = 1e-10;
    /// IPOPT `constr_viol_tol` (absolute constraint violation, canonical units).
    double constraint_tolerance = 1e-12;
    int max_iterations = 3000;
    /// IPOPT `mu_init` when > 0 (IPOPT's default, 0.1, otherwise).
    double mu_init = 0.0;
    /// true: the exact-Jacobian Newton Hessian (see pseudospectral.cpp);
    /// false: IPOPT's limited-memory quasi-Newton Hessian.
    bool newton_hessian = true;
    /// IPOPT `limited_memory_max_history` when newton_hessian is false.
    int lbfgs_history = 30;
    costate_estimate costates = costate_estimate::closure;
    int print_level = 0;            ///< IPOPT print_level (0 = silent, 5 = per iteration)
    /// IPOPT's derivative checker at the starting point (first and second order;
    /// prints at print_level >= 4).
    bool derivative_test = false;
    /// true: the model's control bounds [lo, hi) span one period of an angle (the
    /// sail's cone angle: normals n and -n are one sail, so alpha and alpha + pi are
    /// one control). The NLP leaves the controls unbounded and wraps them into
    /// [lo, hi) before every model evaluation, so a node can pass through edge-on
    /// (alpha = +-pi/2, no thrust) to the other side continuously instead of
    /// through full thrust; results keep the unwrapped values (smooth in time),
    /// the written file the wrapped ones.
    bool periodic_controls = false;
};

/// The most a node's control may lie beyond its fixed branch's bounds
/// (ps_phase::fixed_branch), rad; beyond it the result is not converged (NOTES.md).
inline constexpr double fixed_branch_margin = 1e-6;

/// @p u wrapped into [lo, lo + (hi - lo)), one period; u itself when it is inside.
[[nodiscard]] double wrap_control(double u, double lo, double hi);

/// @p u moved by whole periods (hi - lo) to the branch nearest @p reference: the
/// unwrapping of a periodic control along a sequence.
[[nodiscard]] double nearest_branch(double u, double reference, double lo, double hi);

/// Whether periodic_controls holds for @p m: at every phase's guess x0 and control,
/// f and df/du equal with each control at its lower and at its upper bound (the
/// periodic extension is then continuous and C^1). solve_pseudospectral calls it.
/// @throws input_error naming the model, control and phase, and the difference.
void require_periodic_controls(const model& m, const ps_problem& problem);

struct ps_phase_result {
    Eigen::VectorXd time;            ///< N LGL times on [t0, tf]
    Eigen::MatrixXd states;          ///< N x nx
    Eigen::MatrixXd controls;        ///< N x nu (unwrapped with periodic_controls)
    Eigen::MatrixXd costates;        ///< N x nx, by the settings' costate_estimate
    Eigen::MatrixXd raw_costates;    ///< N x nx, lambda_k = -nu_k / w_k
    Eigen::VectorXd hamiltonian;     ///< F + lambda . f at the nodes, with `costates`
    /// A steering-line phase (ps_phase::steering): the line's value at t_ref and its
    /// slope at the solution, over its components (empty otherwise).
    Eigen::VectorXd line_value, line_slope;
};

struct ps_result {
    bool converged = false;          ///< Solve_Succeeded or Solved_To_Acceptable_Level
    std::string status;              ///< IPOPT's return status
    int iterations = 0;
    double seconds = 0.0;            ///< wall time of the IPOPT solve
    double objective = 0.0;
    std::vector<ps_phase_result> phases;
    Eigen::VectorXd parameters;      ///< the free parameters at the solution
    Eigen::VectorXd events;          ///< the problem's event values at the solution
    double max_violation = 0.0;      ///< largest defect or event bound violation
    /// Largest residual of the costate closure conditions (the costate equation
    /// collocated at the phase ends), for the multiplier estimate and the estimate
    /// written; canonical costate units per unit of normalised time.
    double closure_residual_multipliers = 0.0;
    double closure_residual = 0.0;
    /// With fixed-branch phases: the largest distance of a node's control beyond its
    /// branch's bounds, rad (0 otherwise).
    double branch_overshoot = 0.0;
};

/// Solves @p problem; with @p warm_start, the guess is that result interpolated to
/// the new nodes (a continuation in the number of nodes). A failed solve is a
/// result (converged = false), never thrown.
/// @throws input_error for a model without an analytic dynamics_jacobian or bad sizes.
[[nodiscard]] ps_result solve_pseudospectral(const ps_problem& problem, const ps_settings& settings,
                                             const ps_result* warm_start = nullptr);

/// The result as a version-1 solution (phases, knots with delta_v, costates,
/// hamiltonian, @producer).
[[nodiscard]] solution to_solution(const ps_problem& problem, const ps_settings& settings, const ps_result& result);

/// The @producer text: optimizer, transcription, the node counts of the phases
/// (@p nodes; "N per phase" when all are settings.nodes) and IPOPT settings (no
/// timings, so regenerated files are comparable); @p fixed_branches: some segments
/// were on a fixed branch (ps_phase::fixed_branch).
[[nodiscard]] std::string producer_text(const ps_settings& settings, const std::string& status,
                                        const std::vector<int>& nodes, bool fixed_branches = false);

} // namespace ocpaudit::optimizer
