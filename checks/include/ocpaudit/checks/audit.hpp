#pragma once
/// @file
/// The audit of a solution: propagations and the named checks. Never throws for
/// numerical trouble; the report says what failed and where.

#include "ocpaudit/checks/audit_settings.hpp"
#include "ocpaudit/checks/check_result.hpp"
#include "ocpaudit/checks/costate_reconstruction.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ocpaudit {

/// One re-propagation of one phase: errors of propagated versus node states.
struct propagation_record {
    int phase = 0;
    integrator_settings integrator;
    interpolant_kind interpolant = interpolant_kind::lagrange;
    bool success = false;
    std::string message;
    Eigen::VectorXd mean_square_error;   ///< per state, over the nodes (thesis Table 8)
    Eigen::VectorXd max_error;           ///< per state
    Eigen::VectorXi max_error_node;      ///< node index of max_error, per state
    Eigen::MatrixXd states;              ///< N x nx propagated states
    integration_stats stats;
};

/// Where a phase's costates, as the checks read them, come from.
enum class costate_source {
    file,          ///< the file's own
    reconstructed, ///< reconstruct_phase_costates (audit_settings::reconstruct_costates)
    none           ///< neither: the checks that need them are skipped
};

[[nodiscard]] const char* to_string(costate_source source);

struct audit_report {
    std::vector<std::string> state_names;
    interpolant_kind interpolant = interpolant_kind::lagrange; ///< the primary one used
    /// Per phase, the interpolant its path is flown with: the reconstruction that
    /// witnessed its feasibility (checks.hpp feasibility_witnesses; the primary one
    /// where none could). The adjoint check, propagated_final_state and the
    /// chained propagation use these.
    std::vector<interpolant_kind> flown;
    std::vector<costate_source> costates; ///< per phase
    /// Per phase: the reconstruction, where one was run (a phase without costates
    /// under audit_settings::reconstruct_costates); std::nullopt elsewhere.
    std::vector<std::optional<phase_costate_reconstruction>> reconstructions;
    /// The solution the checks read: the file's with the reconstructed costates
    /// in the phases that had none; nullptr when nothing was reconstructed.
    std::shared_ptr<const solution> with_reconstructed_costates;
    std::vector<propagation_record> propagations;
    std::vector<check_result> checks;
    check_status verdict = check_status::pass;

    /// The reference integrator's propagated state at the last node of the last
    /// phase, with its flown interpolant (NaN when that propagation failed).
    [[nodiscard]] Eigen::VectorXd propagated_final_state() const;
};

/// Propagates every phase (settings.integrators with the primary interpolant, the
/// compared interpolants with the reference one) and runs the node checks of the
/// registry (check_registry.hpp) in order; verdict = overall_verdict(checks).
/// With settings.reconstruct_costates, the phases without costates get
/// reconstructed ones first (costate_reconstruction.hpp): the checks that read
/// costates then read those, and say so in their detail; the primary
/// interpolant a std::nullopt settings.interpolant picks stays the one the
/// file's own costates decide (lagrange for a primal-only file).
/// The whole audit (knots, chained propagation, a case's events) is audit/audit.hpp's.
[[nodiscard]] audit_report run_audit(const solution& sol, const model& m, const audit_settings& settings);

} // namespace ocpaudit
