#include "ocpaudit/optimizer/fixed_mesh.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/optimizer/acceptance.hpp"
#include "ocpaudit/optimizer/ps_segments.hpp"
#include "ocpaudit/optimizer/switch_knots.hpp"

#include "sail_heuristics/mesh_stages.hpp"

#include <array>
#include <string>
#include <utility>

namespace ocpaudit::optimizer {

bool mesh_context::offer(ps_problem next_problem, ps_result next, std::vector<std::vector<double>> next_fractions)
{
    if (!adoptable(next, state.result)) return false;
    state = {std::move(next_problem), std::move(next), std::move(next_fractions)};
    return true;
}

namespace {

/// The times of @p switches.
std::vector<double> switch_times(const std::vector<switch_point>& switches)
{
    std::vector<double> t;
    for (const auto& x : switches) t.push_back(x.time);
    return t;
}

bool converged(const mesh_context& c) { return c.state.result.converged; }
bool with_switches(const mesh_context& c) { return c.mesh.switch_knots > 0 && converged(c); }
bool refines(const mesh_context& c) { return converged(c) && c.mesh.refinement.max_passes > 0; }

/// The mesh solve as the one pass of an unrefined mesh.
void record_mesh_pass(mesh_context& c)
{
    const auto& r = c.state.result;
    c.out.passes.push_back({{}, 0.0, r.status, r.iterations, r.seconds, r.objective});
}

/// p refinement (refine_nodes); with switch knots, each refinement that grew a segment
/// moves the switch knots to the refined solution's switches (their node counts kept)
/// and is refined again, until the knots stay or no segment grows.
/// NOTE: a switch narrower than the LGL spacing moves with the resolution (NOTES.md,
/// "Switch knots and refinement").
void refine(mesh_context& c)
{
    c.refined = true;
    for (int round = 0;; ++round) {
        const auto before = node_counts(c.state.result);
        auto refined = refine_nodes(c.state.problem, c.settings, std::move(c.state.result), c.mesh.refinement);
        c.out.passes.insert(c.out.passes.end(), refined.passes.begin(), refined.passes.end());
        c.out.resolved = refined.resolved;
        c.state.result = std::move(refined.result);
        if (c.mesh.switch_knots == 0 || node_counts(c.state.result) == before || round == c.mesh.refinement.max_passes)
            break;
        if (!move_switch_knots(c)) break;
    }
}

// The stages after the first mesh solve, in the order they run, each when it applies.
// NOTE: the wrap knots come after the turn brackets because their crossings come from
// the costates, which the brackets make accurate (NOTES.md, "Wrap knots").
const std::array<mesh_stage, 7> stages{{
    {"switch-knot moves", [](const mesh_context& c) { return with_switches(c); },
     [](mesh_context& c) { (void)move_switch_knots(c); }},
    {"turn brackets", [](const mesh_context& c) { return with_switches(c) && c.mesh.bracket_factor > 0.0; },
     &add_turn_brackets},
    {"early wrap knots",
     [](const mesh_context& c) { return c.mesh.wrap_knots && !c.mesh.wrap_after_refinement && converged(c); },
     &add_early_wrap_knots},
    {"unrefined mesh", [](const mesh_context& c) { return !refines(c); }, &record_mesh_pass},
    {"p refinement", [](const mesh_context& c) { return refines(c); }, &refine},
    {"primer brackets", [](const mesh_context& c) { return with_switches(c) && c.mesh.primer_bracket_factor > 0.0; },
     &add_primer_brackets},
    {"late wrap knots",
     [](const mesh_context& c) {
         return c.mesh.wrap_knots && c.mesh.wrap_after_refinement && c.refined && converged(c);
     },
     &add_late_wrap_knots},
}};

} // namespace

fixed_mesh_solution solve_on_fixed_mesh(const ps_problem& problem, const ps_settings& settings,
                                        const fixed_mesh_settings& mesh, const ps_result* coarse_warm)
{
    if (mesh.segments < 1) throw_input_error("segments", std::to_string(mesh.segments), "at least 1");
    if (mesh.switch_knots < 0) throw_input_error("switch knots", std::to_string(mesh.switch_knots), "0 or more");
    if (mesh.wrap_knots && mesh.switch_knots == 0) throw_input_error("wrap knots", "no switch knots", "switch knots");
    if (mesh.wrap_knots && !settings.periodic_controls)
        throw_input_error("wrap knots", "controls that are not periodic", "periodic controls");
    fixed_mesh_solution out;
    auto coarse_settings = settings;
    coarse_settings.nodes = mesh.coarse_nodes;
    out.coarse = solve_pseudospectral(problem, coarse_settings, coarse_warm);
    out.problem = problem;
    if (!out.coarse.converged) {
        out.result = out.coarse;
        return out;
    }
    const auto m = make_model(problem.model, problem.parameters);
    std::vector<std::vector<double>> knots;
    std::vector<std::vector<switch_point>> switches;
    for (const auto& ph : out.coarse.phases) {
        if (mesh.switch_knots == 0) {
            knots.push_back(equidistributed_knots(ph, mesh.segments));
            continue;
        }
        const double duration = ph.time(ph.time.size() - 1) - ph.time(0);
        auto& sw = switches.emplace_back();
        for (const double t : steering_switch_knots(*m, ph, mesh.switch_knots, settings.periodic_controls))
            sw.push_back(least_authority(*m, {ph}, t, switch_search_half_width * duration));
        knots.push_back(switch_times(sw));
    }
    out.fractions = knot_fractions(out.coarse, knots);
    out.problem = meshed(problem, out.fractions);
    const auto warm = split_result(out.coarse, knots, settings.nodes);
    auto solved = solve_pseudospectral(out.problem, settings, &warm);
    mesh_context c{*m, problem, settings, mesh, std::move(switches),
                   mesh_state{std::move(out.problem), std::move(solved), std::move(out.fractions)}, out};
    for (const auto& stage : stages)
        if (stage.applies(c)) stage.run(c);
    out.switches = std::move(c.switches);
    out.result = std::move(c.state.result);
    out.problem = std::move(c.state.problem);
    out.fractions = std::move(c.state.fractions);
    return out;
}

} // namespace ocpaudit::optimizer
