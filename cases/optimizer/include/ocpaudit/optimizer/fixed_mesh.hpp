#pragma once
/// @file
/// The fixed-mesh solve that resolves the rendezvous's control swing: one polynomial
/// per phase first (coarse), knots where that solution's control variation is
/// equidistributed, kept at their fractions of each phase's duration (meshed()), the
/// problem solved on that mesh from the coarse solution, then p refinement
/// (refine_nodes) of the segments whose Legendre tail is over the tolerance. Free
/// knot times (segmented()) let IPOPT collapse segments onto local optima; fixed
/// ones do not (README: measured on the rendezvous, the double rendezvous and the stay).
/// With switch_knots the knots go to the steering law's switches instead (switch_knots.hpp).

#include "ocpaudit/optimizer/ps_problem.hpp"
#include "ocpaudit/optimizer/ps_segments.hpp"
#include "ocpaudit/optimizer/pseudospectral.hpp"
#include "ocpaudit/optimizer/switch_knots.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ocpaudit::optimizer {

struct fixed_mesh_settings {
    int coarse_nodes = 40;        ///< LGL nodes of the one-polynomial solve that places the knots
    int segments = 4;             ///< per phase
    /// > 0: per phase, this many knots at the steering law's fastest turns from the
    /// coarse costates (steering_switch_knots) instead of segments - 1 equidistributed ones.
    int switch_knots = 0;
    /// With switch_knots: the most re-solves that move each knot to the least control
    /// authority next to it (least_authority) on the last mesh solution, ending
    /// when no knot moves by more than switch_move_tolerance of its phase.
    int switch_passes = 16;
    double switch_move_tolerance = 1e-6;
    /// With switch_knots, after the knots stop moving: a switch whose turn width tau
    /// is over bracket_min_width of its phase also gets knots at t* -+ bracket_factor
    /// tau, and the problem is solved once more from the steering law of the last
    /// solution's costates (its controls do not resolve the turn, its costates do);
    /// kept when it ends in Solve_Succeeded. 0 (the default): no brackets.
    /// NOTE: off by default because it is fragile. Measured on the cycler (factor 4,
    /// 30 nodes) with the switches of the whole-window least-authority fit: at tol 1e-10
    /// Solve_Succeeded in 207 iterations, 0.1208753272 VU, and the audit's steering law
    /// passes (0.135 deg; 1.79 without) with H spread 1.0e-6 (3.2e-4); factor 6 gives the
    /// same objective to 1e-10. At tol 5e-11, 2e-10 and 1e-11 the same solve ends at
    /// IPOPT's acceptable level (357 - 1247 iterations, 0.1208760 - 0.1209116 VU) and is
    /// not kept. With the local fit (the switches now) it ends at the acceptable level at
    /// tol 1e-10 too (832 iterations, 0.1208753123 VU).
    double bracket_factor = 0.0;
    /// NOTE: 1e-3: narrower turns (the cycler's outbound one, 1.4e-4 TU = 3.4e-5 of its
    /// leg) are jumps to the mesh; bracketing one too sent IPOPT wandering (no end in 240 s).
    double bracket_min_width = 1e-3;
    /// With switch_knots and periodic controls, after the switch knots stop moving: knots
    /// also where the steering law of that solution's costates crosses a control's wrap
    /// boundary (wrap_crossings: the sail edge-on), then moved to each new solution's
    /// crossing (at most switch_passes re-solves, until they move < wrap_move_tolerance);
    /// the switches stay. None when two knots would be within wrap_merge_fraction of a phase.
    bool wrap_knots = false;
    /// NOTE: the wrap knots stop moving below this fraction of their phase. The
    /// crossing comes from the costates, whose closure error (~1e-4 before the brackets)
    /// puts it within ~1e-4 of the phase: measured on the double rendezvous, moves of
    /// 2.4e-6 .. 9.7e-5 that go up and down from pass to pass. A crossing that far from
    /// its knot (7e-4 TU of a 6.7 TU leg) leaves a jump of ~2.4 in the dynamics' second
    /// time derivative inside a segment, an error of ~J delta^2 / 2 = 5e-7 in the
    /// acceleration over delta, 3e-10 in the velocity: far below the solve's tolerance.
    double wrap_move_tolerance = 1e-4;
    /// With wrap_knots and a refinement: the wrap knots placed after the refinement and
    /// the primer brackets instead of before, each splitting the segment of free
    /// controls that holds it into two pieces on fixed branches with their end
    /// controls at the knot held at edge-on (ps_phase::hold_first_control); the longer
    /// piece keeps the segment's nodes, the shorter gets wrap_piece_nodes.
    bool wrap_after_refinement = false;
    int wrap_piece_nodes = 20;
    /// With switch_knots, > 0: after the refinement, each switch knot at a turn narrower
    /// than bracket_min_width of its phase (a near-jump at a primer null) is replaced by
    /// a segment over t_c -+ primer_bracket_factor tau (t_c and tau of the costates'
    /// primer line at the knot) of primer_bracket_nodes nodes whose controls follow the
    /// steering law of a costate line (ps_phase::steering), solved once; kept on
    /// Solve_Succeeded with an objective no worse than before by more than 1e-7 of it.
    /// 0 (the default): none.
    double primer_bracket_factor = 0.0;
    int primer_bracket_nodes = 16;
    /// p refinement after the mesh solve; max_passes = 0 for none. With switch_knots,
    /// each refinement that grows a segment is followed by the knot moves above at the
    /// refined node counts (each kept only on Solve_Succeeded) and refined again, at
    /// most refinement.max_passes times.
    node_refinement refinement{1e-6, 2, 80, 1.5};
};

/// One re-solve after knots moved: the largest move (fraction of its phase's
/// duration; 1 for the first solve with wrap knots), how the solve ended, and
/// whether its solution was kept.
struct knot_move {
    double move = 0.0;
    std::string status;
    int iterations = 0;
    double objective = 0.0;
    bool kept = false;
};

/// A primer bracket (fixed_mesh_settings::primer_bracket_factor): the knot it replaced,
/// and the primer line's closest approach to zero (time, distance |lambda|min and turn
/// width tau = |lambda|min / |lambda'|) from the costates at the knot and on the solution.
struct primer_bracket {
    std::size_t phase = 0;        ///< of the problem before meshing
    double knot = 0.0;            ///< TU
    double from = 0.0, to = 0.0;  ///< the bracket segment, TU
    double guess_center = 0.0, guess_miss = 0.0, guess_tau = 0.0;
    double center = 0.0, miss = 0.0, tau = 0.0; ///< the solution's line (0 when not solved)
};

struct fixed_mesh_solution {
    ps_problem problem;           ///< meshed(original, fractions), phases with their final node counts
    ps_result coarse;             ///< the one-polynomial solve
    std::vector<std::vector<double>> fractions; ///< per phase, the knots' fractions of its duration
    ps_result result;             ///< the solution on the mesh (after refinement)
    std::vector<node_refinement_pass> passes;   ///< the mesh solve first, then each refinement solve
    bool resolved = false;        ///< every segment within the refinement tolerance
    /// With switch_knots: per knot-moving pass, the solve on the moved mesh.
    std::vector<knot_move> switch_moves;
    /// With switch_knots: per phase, the switches of the mesh solved last.
    std::vector<std::vector<switch_point>> switches;
    /// With wrap_knots: per re-solve (kept on Solve_Succeeded and an objective no worse
    /// than the last one's by more than 1e-7 of it), its wrap knots' move.
    std::vector<knot_move> wrap_moves;
    /// With wrap_knots: per phase, the wrap crossings (knot times) of the mesh solved last.
    std::vector<std::vector<double>> wraps;
    /// The bracketed solve, when there was one (no nodes, no tail); it is the result
    /// when its status is Solve_Succeeded.
    std::optional<node_refinement_pass> bracket_pass;
    /// With primer_bracket_factor: the brackets and their solve (kept when its status is
    /// Solve_Succeeded and its objective within the guard).
    std::vector<primer_bracket> primer_brackets;
    std::optional<knot_move> primer_pass;
};

// NOTE: a wrap re-solve whose objective is worse than the solution it would replace
// by more than this fraction of |objective| is not kept (see its use). Measured on the
// double rendezvous with a free stay (20 nodes, brackets): at beta = 0.300124975861 the
// wrap knots took the total time from 13.4119569223 to 13.4119568498 TU (-5.4e-9 of it,
// the same optimum), at 0.300124977110 from 13.4119569109 to 13.4119945649 TU (+2.8e-6,
// another local optimum); 1e-7 is about their geometric mean (18x and 28x from each).
inline constexpr double wrap_objective_tolerance = 1e-7;

/// Whether re-solve @p next on a refined mesh may replace @p current: it ended in
/// Solve_Succeeded and its objective is no worse by more than wrap_objective_tolerance
/// of |current's|. A knot that refines the mesh (a wrap knot, a primer bracket) must
/// not move the optimum by more than the discretisation error; worse by more, the
/// re-solve fell into another local optimum.
[[nodiscard]] bool adoptable(const ps_result& next, const ps_result& current);

/// Solves @p problem on a fixed mesh (see the file comment); settings.nodes is the
/// first node count per segment. @p coarse_warm, when given, starts the coarse
/// solve. A failed solve is a result (result.converged = false), never thrown.
/// @throws input_error for settings out of range (segments < 1, as meshed and refine_nodes)
/// and for wrap_knots without switch_knots or without settings.periodic_controls.
[[nodiscard]] fixed_mesh_solution solve_on_fixed_mesh(const ps_problem& problem, const ps_settings& settings,
                                                      const fixed_mesh_settings& mesh,
                                                      const ps_result* coarse_warm = nullptr);

} // namespace ocpaudit::optimizer
