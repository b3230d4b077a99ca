#pragma once
/// @file
/// The fixed-mesh solve: one polynomial per phase first (coarse), knots where that
/// solution's control variation is equidistributed (or, with switch_knots, at the
/// steering law's switches, switch_knots.hpp), kept at their fractions of each phase's
/// duration (meshed()), the problem solved on that mesh from the coarse solution; then
/// a list of stages run in order, each when it applies (the switch-knot moves, turn
/// brackets, wrap knots, p refinement, primer brackets), every re-solve kept only when
/// the one acceptance rule adopts it (adoptable, acceptance.hpp). Fixed knots cannot
/// collapse onto local optima as free ones (segmented()) can. NOTES.md has the
/// measurements behind every default below.

#include "ocpaudit/optimizer/acceptance.hpp"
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
    /// tau, and the problem is solved once more (from the last solution, then from the
    /// steering law of its costates). 0 (the default): no turn brackets (fragile: NOTES.md).
    double bracket_factor = 0.0;
    /// Narrower turns are jumps to the mesh and get no turn bracket.
    double bracket_min_width = 1e-3;
    /// With switch_knots and periodic controls, after the turn brackets: knots also where
    /// the steering law of that solution's costates crosses a control's wrap boundary
    /// (wrap_crossings: the sail edge-on), then moved to each new solution's crossing (at
    /// most switch_passes re-solves, until they move < wrap_move_tolerance of their
    /// phase); the switches stay. None when two knots would be within 1e-4 of a phase.
    bool wrap_knots = false;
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
    /// steering law of a costate line (ps_phase::steering), solved once. 0 (the
    /// default): none.
    double primer_bracket_factor = 0.0;
    int primer_bracket_nodes = 16;
    /// p refinement after the mesh solve; max_passes = 0 for none. With switch_knots,
    /// each refinement that grows a segment is followed by the switch-knot moves at the
    /// refined node counts and refined again, at most refinement.max_passes times.
    node_refinement refinement{1e-6, 2, 80, 1.5};
};

/// One re-solve after knots moved: the largest move (fraction of its phase's
/// duration; 1 for the first solve with wrap knots), how the solve ended, and
/// whether the acceptance rule kept it.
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
    ps_result result;             ///< the solution on the mesh (after every stage)
    std::vector<node_refinement_pass> passes;   ///< the mesh solve first, then each refinement solve
    bool resolved = false;        ///< every segment within the refinement tolerance
    /// With switch_knots: per knot-moving pass, the solve on the moved mesh.
    std::vector<knot_move> switch_moves;
    /// With switch_knots: per phase, the switches of the mesh solved last.
    std::vector<std::vector<switch_point>> switches;
    /// With wrap_knots: per re-solve, its wrap knots' move.
    std::vector<knot_move> wrap_moves;
    /// With wrap_knots: per phase, the wrap crossings (knot times) of the mesh solved last.
    std::vector<std::vector<double>> wraps;
    /// The turn-bracketed solve, when there was one (no nodes, no tail); it is the
    /// result when the acceptance rule adopted it.
    std::optional<node_refinement_pass> bracket_pass;
    bool bracket_kept = false;    ///< the acceptance rule adopted bracket_pass
    /// With primer_bracket_factor: the brackets and their solve.
    std::vector<primer_bracket> primer_brackets;
    std::optional<knot_move> primer_pass;
};

/// Solves @p problem on a fixed mesh (see the file comment); settings.nodes is the
/// first node count per segment. @p coarse_warm, when given, starts the coarse
/// solve. A failed solve is a result (result.converged = false), never thrown.
/// @throws input_error for settings out of range (segments < 1, as meshed and refine_nodes)
/// and for wrap_knots without switch_knots or without settings.periodic_controls.
[[nodiscard]] fixed_mesh_solution solve_on_fixed_mesh(const ps_problem& problem, const ps_settings& settings,
                                                      const fixed_mesh_settings& mesh,
                                                      const ps_result* coarse_warm = nullptr);

} // namespace ocpaudit::optimizer
