// ocpaudit_optimize <problem> --nodes N --output FILE [options]
// Solves one of the thesis problems by the Legendre pseudospectral method with
// IPOPT and writes the solution (format version 1) with covector-mapped costates.

#include "ocpaudit/core/command_line.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/run_tool.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/importers/solution_writer.hpp"
#include "ocpaudit/optimizer/fixed_mesh.hpp"
#include "ocpaudit/optimizer/minimum_lightness.hpp"
#include "ocpaudit/optimizer/ps_problems.hpp"
#include "ocpaudit/optimizer/ps_segments.hpp"
#include "ocpaudit/optimizer/pseudospectral.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <map>

namespace {

void print_result(const ocpaudit::optimizer::ps_problem& problem, const ocpaudit::optimizer::ps_result& r,
                  int nodes)
{
    namespace units = ocpaudit::units;
    fmt::print("{} N={}: {} after {} iterations in {:.3f} s, objective {:.10f} TU ({:.6f} years)\n", problem.name,
               nodes, r.status, r.iterations, r.seconds, r.objective, units::tu_to_years(r.objective));
    for (std::size_t p = 0; p < r.phases.size(); ++p) {
        const auto& ph = r.phases[p];
        const auto last = ph.time.size() - 1;
        const auto& l0 = ph.costates.row(0);
        fmt::print("  phase {} '{}': t in [{:.10f}, {:.10f}] TU ({:.4f} d), theta {:.6f} -> {:.6f} rad\n", p,
                   problem.phases[p].name, ph.time(0), ph.time(last), units::tu_days() * (ph.time(last) - ph.time(0)),
                   ph.states(0, 1), ph.states(last, 1));
        std::vector<double> lambda0;
        for (Eigen::Index j = 0; j < l0.size(); ++j) lambda0.push_back(l0(j));
        fmt::print("    lambda(t0) = ({:.6f}), H in [{:.3e}, {:.3e}], Legendre tail {:.1e}\n",
                   fmt::join(lambda0, ", "), ph.hamiltonian.minCoeff(), ph.hamiltonian.maxCoeff(),
                   ocpaudit::optimizer::legendre_tail(ph));
    }
    fmt::print("  max constraint violation {:.2e}; closure residual {:.2e} (multiplier estimate {:.2e})\n",
               r.max_violation, r.closure_residual, r.closure_residual_multipliers);
}

void print_passes(const std::vector<ocpaudit::optimizer::node_refinement_pass>& passes, bool resolved)
{
    for (std::size_t i = 0; i < passes.size(); ++i) {
        const auto& ps = passes[i];
        fmt::print("  node refinement pass {}: {} after {} iterations in {:.3f} s, objective {:.10f}, nodes [{}], "
                   "worst Legendre tail {:.2e}\n",
                   i, ps.status, ps.iterations, ps.seconds, ps.objective, fmt::join(ps.nodes, ", "), ps.worst_tail);
    }
    fmt::print("node refinement: {}\n",
               resolved ? "every segment within the tolerance" : "NOT every segment within the tolerance");
}

} // namespace

int main(int argc, char** argv)
{
    namespace opt = ocpaudit::optimizer;
    CLI::App app{"Legendre pseudospectral optimizer (IPOPT) for the bundled thesis problems"};
    std::string problem_name, output;
    opt::ps_settings settings;
    int warm_nodes = 0;
    int segments = 1;
    int knot_nodes = 0;
    std::vector<double> knot_times;
    std::vector<double> mesh;
    bool fixed_knots = false;
    int switch_knots = 0;
    double beta = 0.0;
    double alpha_dot_max = 0.0;
    double bracket_factor = 0.0;
    double bracket_min_width = opt::fixed_mesh_settings{}.bracket_min_width;
    bool wrap_knots = false, wrap_after_refinement = false;
    int wrap_piece_nodes = opt::fixed_mesh_settings{}.wrap_piece_nodes;
    double primer_factor = 0.0;
    int primer_nodes = opt::fixed_mesh_settings{}.primer_bracket_nodes;
    std::vector<double> beta_range;
    opt::node_refinement refinement;
    refinement.tolerance = 0.0;
    bool lbfgs = false;
    std::string costates = "closure";
    app.add_option("problem", problem_name,
                   fmt::format("One of {}, or minimum-beta-cycler (bisection on beta)", fmt::join(opt::problem_names(), ", ")))
        ->required();
    app.add_option("--nodes", settings.nodes, "LGL nodes per phase")->check(CLI::Range(3, 400));
    app.add_option("--output", output, "Solution file to write")->required();
    app.add_option("--warm-start-nodes", warm_nodes,
                   "Solve first with this many nodes and start from that solution (continuation)")
        ->check(CLI::Range(3, 400));
    app.add_option("--segments", segments,
                   "Split every phase into this many segments joined by continuous knots at free times")
        ->check(CLI::Range(1, 50));
    app.add_option("--mesh", mesh,
                   "Split every phase on a fixed mesh: knots at these fractions of its duration (ascending, "
                   "inside (0, 1)); instead of --segments")
        ->excludes("--segments");
    app.add_option("--knot-from-nodes", knot_nodes,
                   "With --segments S: solve one segment with this many nodes first and put the knots where "
                   "the control variation is equidistributed (pseudospectral knotting)")
        ->check(CLI::Range(3, 400));
    app.add_flag("--fixed-knots", fixed_knots,
                 "With --segments S --knot-from-nodes M: keep the knots found at their fractions of each phase's "
                 "duration (a fixed mesh, solve_on_fixed_mesh) instead of free times")
        ->needs("--knot-from-nodes");
    app.add_option("--switch-knots", switch_knots,
                   "With --fixed-knots: this many knots per phase at the steering law's fastest turns (from the "
                   "coarse costates) instead of equidistributed ones")
        ->check(CLI::Range(1, 20))
        ->needs("--fixed-knots");
    app.add_option("--bracket-factor", bracket_factor,
                   "With --switch-knots: knots also at t* -+ F tau around a switch whose turn is wider than 1e-3 of "
                   "its phase, solved once more from the steering law (default 0: none; fragile, README)")
        ->check(CLI::Range(0.0, 100.0))
        ->needs("--switch-knots");
    app.add_option("--bracket-min-width", bracket_min_width,
                   "With --bracket-factor: bracket only the switches whose turn is wider than this fraction of "
                   "their phase; with --primer-brackets, only the narrower ones (default 1e-3)")
        ->check(CLI::PositiveNumber);
    app.add_option("--primer-brackets", primer_factor,
                   "With --switch-knots and --refine-nodes: after the refinement, replace each switch knot at a turn "
                   "narrower than --bracket-min-width (default 1e-3) of its phase by a segment over t* -+ F tau whose "
                   "controls follow the steering law of a costate line decided by the NLP (default 0: none)")
        ->check(CLI::Range(0.0, 1000.0))
        ->needs("--switch-knots");
    app.add_option("--primer-bracket-nodes", primer_nodes, "With --primer-brackets: LGL nodes of each bracket")
        ->check(CLI::Range(3, 400))
        ->needs("--primer-brackets");
    app.add_option("--refine-nodes", refinement.tolerance,
                   "p refinement: give the segments whose Legendre tail exceeds this more nodes and solve again")
        ->check(CLI::PositiveNumber);
    app.add_option("--refine-passes", refinement.max_passes, "Most solves of the p refinement")
        ->check(CLI::Range(1, 20));
    app.add_option("--refine-max-nodes", refinement.max_nodes, "Most nodes per segment in the p refinement")
        ->check(CLI::Range(3, 400));
    app.add_option("--knot-time", knot_times, "With --knot-from-nodes: these knot times (TU, S - 1 of them, single-phase problems)")
        ->excludes("--fixed-knots");
    app.add_option("--tol", settings.tolerance, "IPOPT tol")->check(CLI::PositiveNumber);
    app.add_option("--constr-viol-tol", settings.constraint_tolerance, "IPOPT constr_viol_tol")
        ->check(CLI::PositiveNumber);
    app.add_option("--beta", beta, "The sail's lightness number instead of the problem's (beta = 0.17)")
        ->check(CLI::Range(1e-3, 10.0));
    app.add_option("--alpha-dot-max", alpha_dot_max,
                   "The sail-angle rate bound (rad/TU) instead of the problem's, for a problem of model sail2d-rate")
        ->check(CLI::PositiveNumber);
    app.add_option("--beta-range", beta_range,
                   "minimum-beta-cycler with --fixed-knots: the bracket [LO, HI] of the root of T(beta) = S "
                   "(TOMS 748 on mesh solves; default 0.17 0.6)")
        ->expected(2)
        ->needs("--fixed-knots");
    app.add_flag("--periodic-controls", settings.periodic_controls,
                 "Controls are angles whose bounds span one period (the sail: alpha and alpha + pi are one sail): "
                 "unbounded in the NLP, wrapped for the model and the file; a cold solve starts bounded");
    app.add_flag("--wrap-knots", wrap_knots,
                 "With --switch-knots and --periodic-controls: knots also where the steering law crosses the "
                 "control's wrap boundary (the sail edge-on), placed once the switch knots settle and moved to each "
                 "new solution's crossing")
        ->needs("--switch-knots")
        ->needs("--periodic-controls");
    app.add_flag("--wrap-after-refinement", wrap_after_refinement,
                 "With --wrap-knots and --refine-nodes: the wrap knots after the refinement and the primer brackets, "
                 "each splitting its segment into two pieces on fixed branches whose controls at the knot are held "
                 "edge-on")
        ->needs("--wrap-knots")
        ->needs("--refine-nodes");
    app.add_option("--wrap-piece-nodes", wrap_piece_nodes,
                   "With --wrap-after-refinement: LGL nodes of the shorter piece of a split segment")
        ->check(CLI::Range(3, 400))
        ->needs("--wrap-after-refinement");
    app.add_flag("--limited-memory", lbfgs, "IPOPT's limited-memory Hessian instead of the Newton Hessian");
    app.add_option("--lbfgs-history", settings.lbfgs_history, "IPOPT limited_memory_max_history")
        ->check(CLI::Range(1, 1000));
    app.add_option("--costates", costates, "closure (default) or multipliers (lambda = -nu/w alone)")
        ->check(CLI::IsMember({"closure", "multipliers"}));
    app.add_option("--max-iterations", settings.max_iterations, "IPOPT max_iter")->check(CLI::Range(1, 100000));
    app.add_flag("--derivative-test", settings.derivative_test,
                 "Run IPOPT's derivative checker at the starting point (use with --print-level 4)");
    app.add_option("--print-level", settings.print_level, "IPOPT print_level")->check(CLI::Range(0, 12));
    app.callback([&] {
        if (app.count("--bracket-min-width") > 0 && app.count("--bracket-factor") == 0 && app.count("--primer-brackets") == 0)
            throw CLI::RequiresError("--bracket-min-width", "--bracket-factor or --primer-brackets");
    });
    if (const auto stop = ocpaudit::parse_command_line(app, argc, argv)) return *stop;
    settings.newton_hessian = !lbfgs;
    settings.costates = costates == "closure" ? opt::costate_estimate::closure : opt::costate_estimate::multipliers;
    const auto mesh_settings = [&] {
        opt::fixed_mesh_settings fm;
        fm.coarse_nodes = knot_nodes;
        fm.segments = segments;
        fm.switch_knots = switch_knots;
        fm.bracket_factor = bracket_factor;
        fm.bracket_min_width = bracket_min_width;
        fm.wrap_knots = wrap_knots;
        fm.wrap_after_refinement = wrap_after_refinement;
        fm.wrap_piece_nodes = wrap_piece_nodes;
        fm.primer_bracket_factor = primer_factor;
        fm.primer_bracket_nodes = primer_nodes;
        fm.refinement = refinement;
        if (!(refinement.tolerance > 0.0)) fm.refinement.max_passes = 0; // no --refine-nodes: no refinement
        return fm;
    };
    return ocpaudit::run_tool([&] {
        if (problem_name == "minimum-beta-cycler") {
            const auto m = fixed_knots ? opt::minimum_lightness_on_mesh(settings, mesh_settings(),
                                                                        beta_range.empty() ? 0.17 : beta_range[0],
                                                                        beta_range.empty() ? 0.6 : beta_range[1])
                                       : opt::minimum_lightness_cycler(settings);
            for (const auto& st : m.steps)
                fmt::print("  beta {:.12f}: {} total time {:.10f} TU ({} iterations)\n", st.beta,
                           st.converged ? "converged," : "NOT converged,", st.total_time, st.iterations);
            if (!m.converged) {
                fmt::print("minimum-beta-cycler: no bracket or a failed solve\n");
                return 1;
            }
            fmt::print("minimum beta {:.16g}: total time {:.10f} TU against the synodic period {:.10f} TU\n", m.beta,
                       m.solution.objective, m.synodic_period);
            print_result(m.problem, m.solution, settings.nodes);
            ocpaudit::write_solution(output, opt::to_solution(m.problem, settings, m.solution));
            return 0;
        }
        auto base = opt::problem_by_name(problem_name);
        if (beta > 0.0) base.parameters["beta"] = beta;
        if (alpha_dot_max > 0.0) {
            if (!base.parameters.contains("alpha_dot_max"))
                ocpaudit::throw_input_error("--alpha-dot-max", fmt::format("problem '{}' (model {})", base.name, base.model),
                                  "a problem of a model with the parameter alpha_dot_max (sail2d-rate)");
            base.parameters["alpha_dot_max"] = alpha_dot_max;
        }
        if (fixed_knots) {
            const auto m = opt::solve_on_fixed_mesh(base, settings, mesh_settings());
            print_result(base, m.coarse, knot_nodes);
            if (!m.coarse.converged) return 1;
            const auto print_moves = [](const char* which, const std::vector<opt::knot_move>& moves) {
                for (const auto& mv : moves)
                    fmt::print("  {} knots moved by {:.3e} of their phase: {} after {} iterations, objective {:.10f}{}\n",
                               which, mv.move, mv.status, mv.iterations, mv.objective, mv.kept ? "" : " (not kept)");
            };
            print_moves("switch", m.switch_moves);
            print_moves("wrap", m.wrap_moves);
            if (m.bracket_pass)
                fmt::print("  bracketed switches: {} after {} iterations in {:.3f} s, objective {:.10f}{}\n",
                           m.bracket_pass->status, m.bracket_pass->iterations, m.bracket_pass->seconds,
                           m.bracket_pass->objective,
                           m.bracket_kept ? "" : " (not kept)");
            for (const auto& b : m.primer_brackets)
                fmt::print("  primer bracket on phase {} knot {:.7f} TU: [{:.7f}, {:.7f}] TU; line from the knot's costates "
                           "passes zero at {:.7f} TU within {:.3e} (tau {:.3e} TU), on the solution at {:.7f} TU within "
                           "{:.3e} (tau {:.3e} TU)\n",
                           b.phase, b.knot, b.from, b.to, b.guess_center, b.guess_miss, b.guess_tau, b.center, b.miss, b.tau);
            if (m.primer_pass)
                fmt::print("  primer brackets: {} after {} iterations, objective {:.10f}{}\n", m.primer_pass->status,
                           m.primer_pass->iterations, m.primer_pass->objective, m.primer_pass->kept ? "" : " (not kept)");
            for (std::size_t p = 0; p < m.switches.size(); ++p)
                for (const auto& sw : m.switches[p])
                    fmt::print("  phase {} switch at t = {:.7f} TU (turn width {:.3e} TU)\n", p, sw.time, sw.width);
            for (std::size_t p = 0; p < m.wraps.size(); ++p)
                for (const double t : m.wraps[p]) fmt::print("  phase {} wrap crossing at t = {:.7f} TU\n", p, t);
            if (refinement.tolerance > 0.0) print_passes(m.passes, m.resolved);
            print_result(m.problem, m.result, settings.nodes);
            if (!m.result.converged || m.result.phases.empty()) return 1;
            ocpaudit::write_solution(output, opt::to_solution(m.problem, settings, m.result));
            return 0;
        }
        auto problem = mesh.empty()
                           ? opt::segmented(base, segments)
                           : opt::meshed(base, std::vector<std::vector<double>>(base.phases.size(), mesh));
        opt::ps_result warm;
        const bool warm_started = warm_nodes > 0 || knot_nodes > 0;
        if (knot_nodes > 0) {
            auto coarse_settings = settings;
            coarse_settings.nodes = knot_nodes;
            const auto coarse = opt::solve_pseudospectral(base, coarse_settings);
            print_result(base, coarse, knot_nodes);
            if (!coarse.converged) return 1;
            std::vector<std::vector<double>> knots;
            for (const auto& ph : coarse.phases) {
                if (!mesh.empty()) {
                    const double t0 = ph.time(0), tf = ph.time(ph.time.size() - 1);
                    auto& k = knots.emplace_back();
                    for (const double f : mesh) k.push_back(t0 + f * (tf - t0));
                } else {
                    knots.push_back(knot_times.empty() ? opt::equidistributed_knots(ph, segments) : knot_times);
                }
            }
            warm = opt::split_result(coarse, knots, settings.nodes);
        } else if (warm_nodes > 0) {
            auto coarse = settings;
            coarse.nodes = warm_nodes;
            warm = opt::solve_pseudospectral(problem, coarse);
            print_result(problem, warm, warm_nodes);
            if (!warm.converged) return 1;
        }
        auto r = opt::solve_pseudospectral(problem, settings, warm_started ? &warm : nullptr);
        if (refinement.tolerance > 0.0 && r.converged) {
            print_result(problem, r, settings.nodes);
            auto refined = opt::refine_nodes(problem, settings, std::move(r), refinement);
            print_passes(refined.passes, refined.resolved);
            r = std::move(refined.result);
        }
        print_result(problem, r, settings.nodes);
        if (!r.converged || r.phases.empty()) return 1;
        ocpaudit::write_solution(output, opt::to_solution(problem, settings, r));
        return 0;
    });
}
