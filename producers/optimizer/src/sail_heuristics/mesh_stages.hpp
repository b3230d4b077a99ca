#pragma once
/// @file
/// Internal to the optimizer: the stages of solve_on_fixed_mesh (fixed_mesh.cpp runs
/// them in order, each when it applies) and what they share. Every stage that
/// re-solves offers the re-solve to the one acceptance rule (adoptable,
/// acceptance.hpp) and keeps it only when adopted. The sail heuristics: switch knots
/// and turn brackets (switch_moves.cpp), wrap knots (wrap_knots.cpp), primer brackets
/// (primer_brackets.cpp); NOTES.md has the measurements behind their constants.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/optimizer/fixed_mesh.hpp"

#include "transcription/mesh_tools.hpp"

#include <string_view>
#include <vector>

namespace ocpaudit::optimizer {

/// A knot moves within this fraction of its phase's duration per pass (a move beyond
/// it would be onto another switch).
inline constexpr double switch_search_half_width = 0.02;
/// Knots closer than this fraction of their phase to each other or to a phase's end
/// are not made.
inline constexpr double wrap_merge_fraction = 1e-4;
/// No wrap knot where the control's authority is below this fraction of its phase's largest.
inline constexpr double wrap_min_authority = 1e-3;
/// IPOPT mu_init for the re-solves that start next to the optimum (primer brackets,
/// late wrap knots).
inline constexpr double near_optimum_mu_init = 1e-9;

/// What the stages share: the problem before meshing, the settings, and the mesh
/// solved last (the current solution), which a stage replaces when adoptable.
struct mesh_context {
    const model& m;
    const ps_problem& problem;
    const ps_settings& settings;
    const fixed_mesh_settings& mesh;
    /// With switch_knots: per phase, the switches of the mesh solved last.
    std::vector<std::vector<switch_point>> switches;
    mesh_state state;
    fixed_mesh_solution& out;
    bool refined = false; ///< the p refinement stage ran

    /// The acceptance rule applied to re-solve @p next of mesh (@p problem, @p fractions):
    /// when adoptable(next, state.result), it becomes the state. Returns whether it did.
    bool offer(ps_problem problem, ps_result next, std::vector<std::vector<double>> fractions);
};

/// A stage: its name, when it applies (on the settings and the state), what it does.
struct mesh_stage {
    std::string_view name;
    bool (*applies)(const mesh_context&);
    void (*run)(mesh_context&);
};

/// Switch-knot moves (fixed_mesh_settings::switch_passes): each switch knot moved to
/// the least control authority of the last solution and re-solved, until no knot
/// moves by more than switch_move_tolerance or a re-solve is not adopted. Each
/// re-solve is appended to out.switch_moves; false when none was made.
bool move_switch_knots(mesh_context& c);

/// Turn brackets (fixed_mesh_settings::bracket_factor): knots at t* -+ factor tau of
/// each wide switch, solved once from the last solution interpolated and, when that is
/// not adoptable, from the steering law of its costates (out.bracket_pass).
void add_turn_brackets(mesh_context& c);

/// Wrap knots before the refinement (fixed_mesh_settings::wrap_knots): at the wrap
/// crossings of the last solution, on fixed branches, then moved to each new
/// solution's crossing (out.wrap_moves, out.wraps).
void add_early_wrap_knots(mesh_context& c);

/// Wrap knots after the refinement (fixed_mesh_settings::wrap_after_refinement): each
/// crossing's segment of free controls split into two held pieces on fixed branches,
/// then moved to each new solution's crossing.
void add_late_wrap_knots(mesh_context& c);

/// Primer brackets (fixed_mesh_settings::primer_bracket_factor): each narrow switch's
/// knot replaced by a steering-line segment, solved once (out.primer_brackets,
/// out.primer_pass).
void add_primer_brackets(mesh_context& c);

} // namespace ocpaudit::optimizer
