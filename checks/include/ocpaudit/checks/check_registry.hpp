#pragma once
/// @file
/// Every check as one unit: its name, the threshold it judges by (default, unit,
/// reason) and, for the node checks run_audit runs, the function that runs it.
/// The `--threshold NAME=VALUE` names, the case files' /thresholds keys and the
/// defaults printed by `ocpaudit check --help` all come from here.
///
/// Adding a node check: one new file in checks/src/ defining
/// `check_definition <name>_check()` (a definition with its name, unit, one-line
/// reason, the thresholds it reads and its run function), and one line
/// `CHECK(<name>)` in the list of check_registry.cpp (plus the file in
/// checks/CMakeLists.txt). A new threshold needs no member in audit_thresholds:
/// one without a member lives in audit_thresholds::more under its name.
/// The checks produced outside run_audit (the mission's knot checks, a case's
/// events) are listed by audit/check_catalog.hpp with their defaults.

#include "ocpaudit/checks/audit.hpp"
#include "ocpaudit/checks/audit_settings.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/checks/check_result.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/propagator/integrator.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ocpaudit {

/// One threshold a user may set (`--threshold NAME=VALUE`, a case's /thresholds).
struct threshold_definition {
    std::string name;
    double default_value = 0.0;
    std::string unit;
    std::string reason; ///< one line: why this default (README.md "Checks and thresholds")
    /// Where audit_thresholds keeps it; nullptr: in audit_thresholds::more under name.
    double audit_thresholds::*member = nullptr;
};

/// What a node check sees: the solution, the model, the settings and what
/// run_audit has propagated. References only: it lives for one run_audit call.
struct node_check_context {
    const solution& sol;
    const model& m;
    const audit_settings& settings;
    interpolant_kind interpolant;                   ///< the primary (verdict's) interpolant
    const std::vector<std::string>& state_names;
    const integrator& reference;                    ///< the first of settings.integrators
    /// Per phase, the costate reconstruction run_audit made (std::nullopt where none).
    const std::vector<std::optional<phase_costate_reconstruction>>& reconstructions;
    /// Per phase, the reconstruction that witnesses its feasibility (checks.hpp).
    const std::vector<phase_witness>& witnesses;
    /// Per phase, the interpolant its path is flown with: the witness's.
    const std::vector<interpolant_kind>& flown;
    /// The audit's control interpolants of sol's phases, each made once.
    interpolant_cache& controls;

    /// The value of the threshold @p name in settings.thresholds (get_threshold).
    [[nodiscard]] double threshold(const std::string& name) const;
};

using node_check_function = check_result (*)(const node_check_context&);

struct check_definition {
    /// The result's name, or a pattern of names: `<k>` stands for a knot index,
    /// `<name>` for a case's constraint name (e.g. `swingby:<k>:vinf`).
    std::string name;
    std::string unit;   ///< the unit of the result's value, as check_result::unit
    std::string reason; ///< one line: what the figure is and why the default
    /// The threshold the value is compared with by default; std::nullopt when
    /// there is none to default (a case file or the mission settings set it).
    std::optional<double> default_threshold;
    /// The settable thresholds the check reads, its own first; empty when none
    /// is settable from the command line (mission tolerances, a case's events).
    std::vector<threshold_definition> thresholds;
    /// Runs the check (node checks); nullptr for a check produced elsewhere.
    node_check_function run = nullptr;
    /// The check reads the costates: on reconstructed ones (audit_settings::
    /// reconstruct_costates) its detail says so, and an ill-posed reconstruction
    /// makes its pass inconclusive.
    bool reads_costates = false;
};

/// The node checks, in the order run_audit runs them and the reports list them.
[[nodiscard]] const std::vector<check_definition>& node_checks();

/// Every settable threshold of the node checks, in registry order.
[[nodiscard]] const std::vector<threshold_definition>& registered_thresholds();

/// The threshold named @p name, or nullptr.
[[nodiscard]] const threshold_definition* find_threshold_definition(const std::string& name);

} // namespace ocpaudit
