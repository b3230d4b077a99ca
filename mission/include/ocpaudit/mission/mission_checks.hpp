#pragma once
/// @file
/// Checks of the knots of a multi-phase solution (docs/solution-format.md) and
/// of its swingbys (Stevens 2002, III.D.3), and the per-encounter summary of
/// thesis Table 5. Positions and velocities come from the model's geometry
/// (model::to_cartesian); no state is named here. Numerical trouble, a body the
/// settings do not know, a model without geometry (for every knot kind but
/// continuous) or states of the wrong size is a failed or inconclusive result
/// with the reason, never an exception.
///
/// Check names, k the knot index (between phase k and phase k + 1):
/// - swingby: `swingby:<k>:position` (Cartesian distance between the two
///   sides' positions, DU), `swingby:<k>:time` (|t_0(k+1) - t_f(k)|, TU),
///   `swingby:<k>:radius` (max |r - a_body| of both sides, DU),
///   `swingby:<k>:vinf` (||V_inf-| - |V_inf+||, VU), `swingby:<k>:periapsis`
///   (r_p in body radii against the body's periapsis_limits);
/// - continuous: `continuous:<k>:state` (max |x(k+1, first) - x(k, last)| over
///   the components), `continuous:<k>:time`; from check_mission also the corner
///   conditions `continuous:<k>:costate` and `continuous:<k>:hamiltonian`
///   (corner_conditions.hpp);
/// - impulse: `impulse:<k>:position`, `impulse:<k>:time`, `impulse:<k>:delta_v`
///   (max |delta_v - (x(k+1, first) - x(k, last))|; skipped without delta_v);
/// - stay: `stay:<k>:arrival` and `stay:<k>:departure` (|r - a_body| at the
///   last node of phase k and the first of phase k + 1, DU), `stay:<k>:time`
///   (how far phase k + 1 starts before phase k ends, TU; a gap is allowed);
/// - `launch_delta_v`: |V_0 - V_launch_body| at phase 0 node 0, km/s, when
///   mission_settings::launch_delta_v_max_km_s is set.
///
/// A model without geometry (except at a continuous knot) or a side whose state
/// is not the model's gives one inconclusive result named `<kind>:<k>` instead. value is the figure,
/// threshold the tolerance (or the periapsis limit), unit as above, where
/// "knot k: phase k node N-1 -> phase k+1 node 0", detail the numbers on both
/// sides.

#include "ocpaudit/checks/check_result.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/mission/mission_settings.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ocpaudit {

/// The checks of knot @p k (0 <= k < sol.knots.size()), by its kind.
/// @throws std::out_of_range for a @p k with no knot (a programming error).
[[nodiscard]] std::vector<check_result> check_knot(const solution& sol, const model& m, std::size_t k,
                                                   const mission_settings& settings);

/// The same checks from the two sides' states, e.g. a propagated arrival
/// @p x_minus (end of phase k, time @p t_minus) against the file's departure
/// @p x_plus (start of phase k + 1): names as check_knot's with @p name_suffix
/// appended (e.g. "swingby:0:vinf:propagated").
[[nodiscard]] std::vector<check_result> check_knot_sides(const model& m, const knot& kn, std::size_t k,
                                                         const Eigen::VectorXd& x_minus, double t_minus,
                                                         const Eigen::VectorXd& x_plus, double t_plus,
                                                         const mission_settings& settings,
                                                         const std::string& name_suffix = "");

/// `launch_delta_v`; skipped when the settings set no limit.
[[nodiscard]] check_result check_launch_delta_v(const solution& sol, const model& m,
                                                const mission_settings& settings);

/// check_knot for every knot, in order, then launch_delta_v when its limit is set.
/// Empty for a single phase without a launch limit.
[[nodiscard]] std::vector<check_result> check_mission(const solution& sol, const model& m,
                                                      const mission_settings& settings);

/// One swingby in the form of thesis Table 5.
struct encounter_summary {
    std::size_t knot = 0;
    std::string body;
    double vinf_km_s = 0.0;           ///< (|V-| + |V+|) / 2
    double vinf_minus_km_s = 0.0;
    double vinf_plus_km_s = 0.0;
    double periapsis_body_radii = 0.0;
    double turn_angle_deg = 0.0;
    /// Time of flight of the leg arriving at the body, in months (1/12 of the year
    /// of 2 pi TU): from the start of the phase after the previous knot that is not
    /// continuous (or of phase 0) to the end of phase k, so a leg split into segments
    /// by continuous knots counts whole.
    double time_to_body_months = 0.0;
    std::string detail; ///< why figures are NaN (unknown body, missing constants), else empty
};

/// One row per swingby knot, in knot order.
[[nodiscard]] std::vector<encounter_summary> encounter_table(const solution& sol, const model& m,
                                                             const mission_settings& settings);

/// TU to months of 1/12 year.
[[nodiscard]] double tu_to_months(double t);

} // namespace ocpaudit
