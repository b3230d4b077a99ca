#pragma once
/// @file
/// The whole audit of one solution, as `ocpaudit check` runs it: the node checks
/// (run_audit), the knots, swingbys and chained propagation (run_mission_audit)
/// when the solution has two or more phases or the case has a /mission section,
/// and the case's parameters and events, judged on the chained final state for a
/// multi-phase solution. The verdict is set once, over every check.

#include "ocpaudit/audit/audit_document.hpp"
#include "ocpaudit/cases/case_definition.hpp"
#include "ocpaudit/checks/audit_settings.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"

namespace ocpaudit {

/// Audits @p sol with model @p m under @p settings; @p the_case (nullptr: none)
/// adds its checks and its mission settings. The document's provenance is left
/// empty for the caller to fill. Settings are used as given: settings_for_case()
/// gives the ones `--case` implies.
/// Never throws for numerical trouble (a failed check says what and where).
/// @throws input_error for input the audit cannot judge (e.g. the steering
///         interpolant without costates, a case event with no node to read).
[[nodiscard]] audit_document audit(const solution& sol, const model& m, const case_definition* the_case,
                                   const audit_settings& settings);

/// @p base with the case's thresholds applied and time_dependent_events set when
/// its events depend on the phase times: what `--case` implies before the
/// command line's own options (a `--threshold` still wins when applied after).
[[nodiscard]] audit_settings settings_for_case(const case_definition& the_case,
                                               audit_settings base = default_audit_settings());

} // namespace ocpaudit
