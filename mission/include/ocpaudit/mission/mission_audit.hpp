#pragma once
/// @file
/// The multi-phase part of an audit: the knot and swingby checks, thesis Table 5,
/// and the chained propagation in both jump modes with the miss at every
/// encounter and the attribution of the final miss (issue 4). The restart mode
/// (each phase from its own first node) is run_audit's per-phase feasibility.

#include "ocpaudit/checks/check_result.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/mission/encounter_misses.hpp"
#include "ocpaudit/mission/knot_jumps.hpp"
#include "ocpaudit/mission/mission_checks.hpp"
#include "ocpaudit/mission/mission_settings.hpp"
#include "ocpaudit/propagator/chained_propagation.hpp"
#include "ocpaudit/propagator/state_transition.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ocpaudit {

/// One chained propagation of the whole mission.
struct chained_record {
    jump_mode mode = jump_mode::file_delta_v;
    bool applicable = true;           ///< false when the model or knots do not allow the mode
    std::string message;              ///< why not applicable, or the propagation's failure
    chained_result result;
    std::vector<encounter_miss> misses;
    /// max |propagated - node| over the last phase's last node states: how far the whole mission drifts.
    double final_error = 0.0;
};

/// One row of the cyclic-error table (thesis Table 6 form): a quantity at the
/// start of the cycle, at its end in the solution and in the chained propagation.
struct cyclic_row {
    std::string name;   ///< "r", "z", "V", "y"
    std::string unit;   ///< "DU", "deg", "km/s", "deg"
    double initial = 0.0;
    double final_solution = 0.0;
    double final_propagated = 0.0;
    double error = 0.0;     ///< final_propagated - initial
    double percent = 0.0;   ///< 100 error / |initial|; NaN where initial is 0 (the lead angle)
};

struct mission_audit {
    std::vector<check_result> checks;           ///< check_mission: knots, swingbys, launch
    std::vector<encounter_summary> encounters;  ///< thesis Table 5 rows
    std::vector<chained_record> chained;        ///< file_delta_v, then physical_turn (multi-phase only)
    std::optional<miss_attribution> attribution; ///< of the file_delta_v chain's final miss
    /// mission_settings::cyclic only, from the file_delta_v chain, for a model
    /// with a geometry. NOTE: the definitions used, from the Cartesian state: r
    /// = |position|; V = |velocity|; zenith angle y, the velocity's angle from
    /// the local vertical (atan2 of the transverse and radial speeds; planar:
    /// atan2(v, u)); lead angle z, the position's angle in the ecliptic minus the
    /// launch body's, advanced at its mean motion from the first node (so z = 0
    /// there), wrapped to (-180, 180] deg.
    std::vector<cyclic_row> cyclic;
};

/// Runs the knot and mission checks and, for two or more phases, both chained
/// propagations with @p integrator and @p kind controls and the check of the
/// file_delta_v chain's final drift (chained_drift.hpp), whose allowance carries
/// @p phase_tolerance (canonical: the feasibility threshold) from every phase.
[[nodiscard]] mission_audit run_mission_audit(const solution& sol, const model& m, const integrator_settings& integrator,
                                              interpolant_kind kind, const mission_settings& settings,
                                              double phase_tolerance);
/// The same with phase k's controls reconstructed by @p kinds[k] (e.g. the
/// interpolants that witnessed each phase's feasibility, audit_report::flown).
[[nodiscard]] mission_audit run_mission_audit(const solution& sol, const model& m, const integrator_settings& integrator,
                                              const std::vector<interpolant_kind>& kinds,
                                              const mission_settings& settings, double phase_tolerance);

} // namespace ocpaudit
