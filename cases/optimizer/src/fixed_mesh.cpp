#include "ocpaudit/optimizer/fixed_mesh.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <string>
#include <utility>

namespace ocpaudit::optimizer {

fixed_mesh_solution solve_on_fixed_mesh(const ps_problem& problem, const ps_settings& settings,
                                        const fixed_mesh_settings& mesh, const ps_result* coarse_warm)
{
    if (mesh.segments < 1) throw_input_error("segments", std::to_string(mesh.segments), "at least 1");
    fixed_mesh_solution out;
    auto coarse_settings = settings;
    coarse_settings.nodes = mesh.coarse_nodes;
    out.coarse = solve_pseudospectral(problem, coarse_settings, coarse_warm);
    out.problem = problem;
    if (!out.coarse.converged) {
        out.result = out.coarse;
        return out;
    }
    std::vector<std::vector<double>> knots;
    for (const auto& ph : out.coarse.phases) knots.push_back(equidistributed_knots(ph, mesh.segments));
    out.fractions = knot_fractions(out.coarse, knots);
    out.problem = meshed(problem, out.fractions);
    const auto warm = split_result(out.coarse, knots, settings.nodes);
    auto first = solve_pseudospectral(out.problem, settings, &warm);
    if (!first.converged || mesh.refinement.max_passes == 0) {
        out.passes.push_back({{}, 0.0, first.status, first.iterations, first.seconds, first.objective});
        out.result = std::move(first);
        return out;
    }
    auto refined = refine_nodes(out.problem, settings, std::move(first), mesh.refinement);
    out.result = std::move(refined.result);
    out.passes = std::move(refined.passes);
    out.resolved = refined.resolved;
    return out;
}

} // namespace ocpaudit::optimizer
