#include "ocpaudit/optimizer/fixed_mesh.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/optimizer/switch_knots.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include "states_and_costates.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

namespace ocpaudit::optimizer {

namespace {

// NOTE: a knot moves within this fraction of its phase's duration per pass (the
// switch_knot_separation of the detection): a move beyond it would be onto another
// switch.
constexpr double switch_search_half_width = 0.02;

// NOTE: knots closer than this fraction of their phase to each other or to a phase's
// end are not made (a segment of 1e-4 of a 1.3 TU leg holds 30 LGL nodes 3e-7 TU
// apart); the closest seen, the cycler's outbound crossing, is 1.4e-3 of its leg
// before the switch.
constexpr double wrap_merge_fraction = 1e-4;

// NOTE: no wrap knot where the control's authority is below this fraction of its
// phase's largest: such a crossing lies inside a jump of the steering law at a primer
// null, where the control hardly acts and a knot only adds a segment whose controls
// the NLP barely sees. Measured: the cycler's outbound crossing is at 4.6e-5 (a knot
// there, 1.85e-3 TU before the switch knot, sent the solve from 0.1208754 to 0.12107
// VU), its return crossing at 6.9e-3 and the double rendezvous's (beta = 0.300176) at
// 4.7e-2.
constexpr double wrap_min_authority = 1e-3;

// NOTE: a wrap re-solve whose objective is worse than the solution it would replace
// by more than this fraction of |objective| is not kept (see its use). Measured on the
// double rendezvous with a free stay (20 nodes, brackets): at beta = 0.300124975861 the
// wrap knots took the total time from 13.4119569223 to 13.4119568498 TU (-5.4e-9 of it,
// the same optimum), at 0.300124977110 from 13.4119569109 to 13.4119945649 TU (+2.8e-6,
// another local optimum); 1e-7 is about their geometric mean (18x and 28x from each).
constexpr double wrap_objective_tolerance = 1e-7;

/// @p knots and @p wraps together, ascending; none when two of them, or one and an
/// end of [t0, tf], are closer than wrap_merge_fraction of it.
std::optional<std::vector<double>> merged_knots(std::vector<double> knots, const std::vector<double>& wraps,
                                                double t0, double tf)
{
    knots.insert(knots.end(), wraps.begin(), wraps.end());
    std::sort(knots.begin(), knots.end());
    const double gap = wrap_merge_fraction * (tf - t0);
    double last = t0;
    for (const double t : knots) {
        if (!(t - last > gap)) return std::nullopt;
        last = t;
    }
    if (!(tf - last > gap)) return std::nullopt;
    return knots;
}

/// The segments of @p r (meshed numbering, fractions[p].size() + 1 per phase) of phase @p p.
std::vector<ps_phase_result> phase_segments(const ps_result& r, const std::vector<std::vector<double>>& fractions,
                                            std::size_t p)
{
    std::size_t first = 0;
    for (std::size_t q = 0; q < p; ++q) first += fractions[q].size() + 1;
    return {r.phases.begin() + static_cast<std::ptrdiff_t>(first),
            r.phases.begin() + static_cast<std::ptrdiff_t>(first + fractions[p].size() + 1)};
}

/// The first and last time of consecutive segments.
std::pair<double, double> span_of(const std::vector<ps_phase_result>& segs)
{
    return {segs.front().time(0), segs.back().time(segs.back().time.size() - 1)};
}

/// The fractions of [t0, tf] at which @p knots lie.
std::vector<double> fractions_of(const std::vector<double>& knots, double t0, double tf)
{
    std::vector<double> f;
    for (const double t : knots) f.push_back((t - t0) / (tf - t0));
    return f;
}

/// States and controls (by interpolate_phase) and, when the segments have them,
/// costates (barycentric Lagrange of states and costates) of consecutive segments
/// @p segs at @p times, each time interpolated in the segment that holds it.
/// NOTE: one time at a time, in these two column groups, as the warm starts were
/// built when the committed files were made: evaluating all of a segment's times
/// at once changes the products' rounding (the cycler file then moved by 2.2e-9 and
/// its bracketed solve at tol 1e-10 ended at the acceptable level instead of
/// Solve_Succeeded).
ps_phase_result sample_segments(const std::vector<ps_phase_result>& segs, const Eigen::VectorXd& times)
{
    const auto nx = segs.front().states.cols(), nu = segs.front().controls.cols();
    const bool costates = segs.front().costates.rows() == segs.front().time.size();
    ps_phase_result out;
    out.time = times;
    out.states.resize(times.size(), nx);
    out.controls.resize(times.size(), nu);
    std::vector<barycentric_lagrange> with_costates;
    if (costates) {
        out.costates.resize(times.size(), nx);
        for (const auto& seg : segs) with_costates.push_back(states_and_costates(seg));
    }
    for (Eigen::Index k = 0; k < times.size(); ++k) {
        std::size_t j = 0;
        while (j + 1 < segs.size() && times(k) > segs[j].time(segs[j].time.size() - 1)) ++j;
        const Eigen::VectorXd at = Eigen::VectorXd::Constant(1, times(k));
        const auto v = interpolate_phase(segs[j], at);
        out.states.row(k) = v.states.row(0);
        out.controls.row(k) = v.controls.row(0);
        if (costates) out.costates.row(k) = with_costates[j].evaluate_many(at).rightCols(nx);
    }
    return out;
}

/// A warm start on a new mesh (knot times @p knots per phase) from @p old on the mesh
/// @p old_fractions: each new segment's LGL times (nodes[i] of them for segment i,
/// meshed numbering) interpolated in the old segment that holds them (costates too,
/// when @p old has them).
ps_result remesh(const ps_result& old, const std::vector<std::vector<double>>& old_fractions,
                 const std::vector<std::vector<double>>& knots, const std::vector<int>& nodes)
{
    ps_result out = old;
    out.phases.clear();
    for (std::size_t p = 0; p < knots.size(); ++p) {
        const auto segs = phase_segments(old, old_fractions, p);
        const auto [t0, tf] = span_of(segs);
        std::vector<double> edges{t0};
        edges.insert(edges.end(), knots[p].begin(), knots[p].end());
        edges.push_back(tf);
        for (std::size_t s = 0; s + 1 < edges.size(); ++s)
            out.phases.push_back(sample_segments(segs, lgl_times(nodes.at(out.phases.size()), edges[s], edges[s + 1])));
    }
    return out;
}

/// remesh() with @p nodes on every segment.
ps_result remesh(const ps_result& old, const std::vector<std::vector<double>>& old_fractions,
                 const std::vector<std::vector<double>>& knots, int nodes)
{
    std::size_t segments = 0;
    for (const auto& k : knots) segments += k.size() + 1;
    return remesh(old, old_fractions, knots, std::vector<int>(segments, nodes));
}

/// Marks the segments of @p meshed_problem (meshed() on @p knots per phase) that
/// begin or end at one of @p wraps (the same phase's wrap knots) as on a fixed branch.
void mark_fixed_branches(ps_problem& meshed_problem, const std::vector<std::vector<double>>& knots,
                         const std::vector<std::vector<double>>& wraps)
{
    std::size_t first = 0;
    for (std::size_t p = 0; p < knots.size(); ++p) {
        const auto is_wrap = [&](double t) { return std::find(wraps[p].begin(), wraps[p].end(), t) != wraps[p].end(); };
        for (std::size_t k = 0; k < knots[p].size(); ++k)
            if (is_wrap(knots[p][k])) {
                meshed_problem.phases[first + k].fixed_branch = true;
                meshed_problem.phases[first + k + 1].fixed_branch = true;
            }
        first += knots[p].size() + 1;
    }
}

/// The times of @p switches.
std::vector<double> switch_times(const std::vector<switch_point>& switches)
{
    std::vector<double> t;
    for (const auto& x : switches) t.push_back(x.time);
    return t;
}

/// The knots of @p switches in [t0, tf]: each switch's time and, for a turn wider
/// than @p min_width of the phase, t* -+ factor tau (each at most halfway to the
/// next switch or the phase's end).
std::vector<double> bracketed_knots(const std::vector<switch_point>& switches, double t0, double tf, double factor,
                                    double min_width)
{
    std::vector<double> knots;
    for (std::size_t i = 0; i < switches.size(); ++i) {
        const double t = switches[i].time, tau = switches[i].width;
        const double left = i == 0 ? t0 : switches[i - 1].time;
        const double right = i + 1 == switches.size() ? tf : switches[i + 1].time;
        const bool wide = factor > 0.0 && tau > min_width * (tf - t0);
        const double reach = std::min({factor * tau, 0.5 * (t - left), 0.5 * (right - t)});
        if (wide) knots.push_back(t - reach);
        knots.push_back(t);
        if (wide) knots.push_back(t + reach);
    }
    return knots;
}

/// remesh() with every node's control replaced by the steering law of the old
/// solution's interpolated states and costates (on the branch nearest the
/// interpolated control when the controls are periodic): the costates are smooth
/// across a turn whose controls the old mesh did not resolve.
ps_result steering_remesh(const model& m, const ps_result& old, const std::vector<std::vector<double>>& old_fractions,
                          const std::vector<std::vector<double>>& knots, int nodes, bool periodic)
{
    auto out = remesh(old, old_fractions, knots, nodes);
    const int nx = m.nx(), nu = m.nu();
    std::vector<double> lo(static_cast<std::size_t>(nu)), hi(lo.size()), u(lo.size());
    m.control_bounds(lo, hi);
    for (auto& seg : out.phases)
        for (Eigen::Index i = 0; i < seg.time.size(); ++i) {
            const Eigen::VectorXd x = seg.states.row(i).transpose(), lambda = seg.costates.row(i).transpose();
            m.optimal_control({x.data(), static_cast<std::size_t>(nx)}, {lambda.data(), static_cast<std::size_t>(nx)}, u);
            for (int c = 0; c < nu; ++c) {
                const auto ci = static_cast<std::size_t>(c);
                seg.controls(i, c) = periodic ? nearest_branch(u[ci], seg.controls(i, c), lo[ci], hi[ci]) : u[ci];
            }
        }
    return out;
}

/// The node count of each phase of @p r.
std::vector<int> node_counts(const ps_result& r)
{
    std::vector<int> n;
    for (const auto& ph : r.phases) n.push_back(static_cast<int>(ph.time.size()));
    return n;
}

/// The warm start for @p old on the same segments with their knots moved to @p knots
/// (per phase, as many as before): each segment of @p old evaluated at its own new
/// LGL times (as many nodes as before), extrapolated across a knot that moved outward.
/// NOTE: not remesh(), which samples each new time in the old segment that holds it: a
/// moved switch knot then puts a segment's last nodes on the other side of the old
/// knot, where the control jumps and the states' derivative kinks, and the spectral
/// derivative of those samples misses the dynamics. Measured on the cycler: the knot
/// moves started 3.8e-2 - 9.6e-2 infeasible (radial-velocity defects of the end nodes
/// beside the switch knots) and took 48 - 220 IPOPT iterations, one ending at the
/// acceptable level (dropped); extrapolated, the first four (moves of 2.1e-3 .. 5.5e-5 of
/// the phase) start 4.4e-3, 2.2e-3, 8.5e-4 and 2.4e-4 infeasible, and all take 17 - 66,
/// Solve_Succeeded, to the same objectives (to 1e-10).
ps_result moved_warm_start(const ps_result& old, const std::vector<std::vector<double>>& knots)
{
    ps_result out = old;
    std::size_t i = 0;
    for (const auto& k : knots) {
        const double t0 = old.phases[i].time(0);
        const auto& last = old.phases[i + k.size()];
        const double tf = last.time(last.time.size() - 1);
        std::vector<double> edges{t0};
        edges.insert(edges.end(), k.begin(), k.end());
        edges.push_back(tf);
        for (std::size_t s = 0; s + 1 < edges.size(); ++s, ++i) {
            const auto& seg = old.phases[i];
            const Eigen::VectorXd t = lgl_times(static_cast<int>(seg.time.size()), edges[s], edges[s + 1]);
            auto moved = interpolate_phase(seg, t);
            if (seg.costates.rows() == seg.time.size())
                moved.costates = states_and_costates(seg).evaluate_many(t).rightCols(seg.states.cols());
            out.phases[i] = std::move(moved);
        }
    }
    return out;
}

/// A solve on a fixed mesh: the meshed problem (segments with their node counts and
/// branches), its solution, and its knots' fractions per phase.
struct mesh_state {
    ps_problem problem;
    ps_result result;
    std::vector<std::vector<double>> fractions;
};

/// Moves each switch knot of @p state (the knot nearest each of @p switches, the other
/// knots staying) to the least control authority of its solution and solves again on
/// the moved mesh, each segment keeping its node count and branch, until no knot moves
/// by more than mesh.switch_move_tolerance of its phase (at most mesh.switch_passes
/// solves; a solve that does not converge, or with @p succeeded_only does not end in
/// Solve_Succeeded, ends it, the last one that did stands). Each solve is appended to
/// @p moves; false when none was made.
bool settle_switches(const model& m, const ps_problem& problem, const ps_settings& settings,
                     const fixed_mesh_settings& mesh, std::vector<std::vector<switch_point>>& switches,
                     mesh_state& state, std::vector<knot_move>& moves, bool succeeded_only)
{
    bool solved = false;
    for (int pass = 0; state.result.converged && pass < mesh.switch_passes; ++pass) {
        std::vector<std::vector<double>> moved_knots, fractions;
        auto moved_switches = switches;
        double largest = 0.0;
        for (std::size_t p = 0; p < switches.size(); ++p) {
            const auto segs = phase_segments(state.result, state.fractions, p);
            const auto [t0, tf] = span_of(segs);
            auto& k = moved_knots.emplace_back();
            for (const double f : state.fractions[p]) k.push_back(t0 + f * (tf - t0));
            for (auto& sw : moved_switches[p]) {
                const auto to = least_authority(m, segs, sw.time, switch_search_half_width * (tf - t0));
                const auto nearest = std::min_element(k.begin(), k.end(), [&](double a, double b) {
                    return std::abs(a - sw.time) < std::abs(b - sw.time);
                });
                largest = std::max(largest, std::abs(to.time - *nearest) / (tf - t0));
                *nearest = to.time;
                sw = to;
            }
            if (!std::is_sorted(k.begin(), k.end())) return solved; // a switch moved past another knot
            fractions.push_back(fractions_of(k, t0, tf));
        }
        if (largest <= mesh.switch_move_tolerance) break;
        auto problem_moved = meshed(problem, fractions);
        for (std::size_t i = 0; i < problem_moved.phases.size(); ++i) {
            problem_moved.phases[i].nodes = state.problem.phases[i].nodes;
            problem_moved.phases[i].fixed_branch = state.problem.phases[i].fixed_branch;
        }
        const auto warm_moved = moved_warm_start(state.result, moved_knots);
        auto next = solve_pseudospectral(problem_moved, settings, &warm_moved);
        const bool kept = next.converged && (!succeeded_only || next.status == "Solve_Succeeded");
        moves.push_back({largest, next.status, next.iterations, next.objective, kept});
        solved = true;
        if (!kept) break;
        switches = std::move(moved_switches);
        state = {std::move(problem_moved), std::move(next), std::move(fractions)};
    }
    return solved;
}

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
    out.switches = switches;
    out.fractions = knot_fractions(out.coarse, knots);
    out.problem = meshed(problem, out.fractions);
    const auto warm = split_result(out.coarse, knots, settings.nodes);
    auto solved = solve_pseudospectral(out.problem, settings, &warm);
    mesh_state state{std::move(out.problem), std::move(solved), std::move(out.fractions)};
    if (mesh.switch_knots > 0) settle_switches(*m, problem, settings, mesh, switches, state, out.switch_moves, false);
    out.switches = switches;
    out.problem = std::move(state.problem);
    out.fractions = std::move(state.fractions);
    auto first = std::move(state.result);
    if (mesh.switch_knots > 0 && first.converged && mesh.bracket_factor > 0.0) {
        std::vector<std::vector<double>> knots_b, fractions_b;
        bool any = false;
        for (std::size_t p = 0; p < switches.size(); ++p) {
            const auto [t0, tf] = span_of(phase_segments(first, out.fractions, p));
            knots_b.push_back(bracketed_knots(switches[p], t0, tf, mesh.bracket_factor, mesh.bracket_min_width));
            any = any || knots_b.back().size() > switches[p].size();
            fractions_b.push_back(fractions_of(knots_b.back(), t0, tf));
        }
        if (any) {
            auto problem_b = meshed(problem, fractions_b);
            // Two starts: the last solution interpolated (its controls on one branch), and,
            // when that does not succeed, every node's control from the steering law of its
            // costates. NOTE: measured with wrap knots, 20 nodes: the double rendezvous at
            // beta = 0.297 succeeds from the first (46 iterations) and ends at the
            // acceptable level from the second (35); at 0.300 the second succeeds (27).
            const auto interpolated = remesh(first, out.fractions, knots_b, settings.nodes);
            auto bracketed = solve_pseudospectral(problem_b, settings, &interpolated);
            if (bracketed.status != "Solve_Succeeded") {
                const auto warm_b =
                    steering_remesh(*m, first, out.fractions, knots_b, settings.nodes, settings.periodic_controls);
                auto second = solve_pseudospectral(problem_b, settings, &warm_b);
                second.iterations += bracketed.iterations;
                second.seconds += bracketed.seconds;
                bracketed = std::move(second);
            }
            out.bracket_pass = {{}, 0.0, bracketed.status, bracketed.iterations, bracketed.seconds, bracketed.objective};
            // NOTE: only Solve_Succeeded is kept, as in refine_nodes: with tol 1e-11 the
            // cycler's bracketed solve ended at IPOPT's acceptable level after 1157
            // iterations on a worse point (0.1209030 VU against 0.1208753).
            if (bracketed.status == "Solve_Succeeded") {
                first = std::move(bracketed);
                out.fractions = std::move(fractions_b);
                out.problem = std::move(problem_b);
            }
        }
    }
    // Wrap knots, once the switches (and their brackets) have settled: the crossings of
    // the last solution, then moved to each new solution's crossing; the other knots stay.
    // NOTE: after the brackets because the crossing comes from the costates: on the
    // unbracketed double rendezvous (closure residual 9e-5) the wrap knots wandered by
    // 1.4e-4 .. 8.4e-4 of the leg from pass to pass.
    std::vector<std::vector<double>> wraps(switches.size()), settled(switches.size());
    for (std::size_t p = 0; p < settled.size(); ++p) {
        const auto [t0, tf] = span_of(phase_segments(first, out.fractions, p));
        for (const double f : out.fractions[p]) settled[p].push_back(t0 + f * (tf - t0));
    }
    bool wrapped = mesh.wrap_knots && first.converged;
    for (int pass = 0; wrapped && pass <= mesh.switch_passes; ++pass) {
        std::vector<std::vector<double>> moved_knots, fractions;
        auto moved = wraps;
        double largest = 0.0;
        for (std::size_t p = 0; p < switches.size(); ++p) {
            const auto segs = phase_segments(first, out.fractions, p);
            const auto [t0, tf] = span_of(segs);
            if (pass == 0) {
                const double margin = wrap_merge_fraction * (tf - t0);
                const auto crossings = wrap_crossings(*m, segs, t0 + margin, tf - margin);
                const auto authority = authority_fractions(*m, segs, crossings);
                moved[p].clear();
                for (std::size_t i = 0; i < crossings.size(); ++i)
                    if (authority[i] >= wrap_min_authority) moved[p].push_back(crossings[i]);
                if (!moved[p].empty()) largest = 1.0;
            }
            for (std::size_t i = 0; pass > 0 && i < moved[p].size(); ++i) {
                double& w = moved[p][i];
                const double hw = switch_search_half_width * (tf - t0);
                const auto found = wrap_crossings(*m, segs, std::max(t0, w - hw), std::min(tf, w + hw));
                if (found.empty()) continue;
                const double to = *std::min_element(found.begin(), found.end(), [&](double a, double b) {
                    return std::abs(a - w) < std::abs(b - w);
                });
                largest = std::max(largest, std::abs(to - w) / (tf - t0));
                w = to;
            }
            auto k = merged_knots(settled[p], moved[p], t0, tf);
            if (!k) {
                wrapped = false; // two knots within wrap_merge_fraction: no further mesh
                break;
            }
            fractions.push_back(fractions_of(*k, t0, tf));
            moved_knots.push_back(std::move(*k));
        }
        if (!wrapped || largest <= mesh.wrap_move_tolerance) break;
        auto problem_moved = meshed(problem, fractions);
        mark_fixed_branches(problem_moved, moved_knots, moved);
        const auto warm_moved = remesh(first, out.fractions, moved_knots, settings.nodes);
        auto next = solve_pseudospectral(problem_moved, settings, &warm_moved);
        // A wrap knot refines the mesh where the dynamics are only C^1: it must not move
        // the optimum by more than the discretisation error, so a re-solve worse by more
        // than wrap_objective_tolerance fell into another local optimum.
        const bool worse = next.objective - first.objective > wrap_objective_tolerance * std::abs(first.objective);
        out.wrap_moves.push_back({largest, next.status, next.iterations, next.objective,
                                  next.status == "Solve_Succeeded" && !worse});
        if (!out.wrap_moves.back().kept) break;
        wraps = std::move(moved);
        out.wraps = wraps;
        first = std::move(next);
        out.fractions = std::move(fractions);
        out.problem = std::move(problem_moved);
    }
    if (!first.converged || mesh.refinement.max_passes == 0) {
        out.passes.push_back({{}, 0.0, first.status, first.iterations, first.seconds, first.objective});
        out.result = std::move(first);
        return out;
    }
    // p refinement; with switch knots, each refinement that grew a segment moves the
    // switch knots to the refined solution's switches (their node counts kept) and is
    // refined again, until the knots stay or no segment grows.
    // NOTE: a switch narrower than the LGL spacing moves with the resolution: on the
    // cycler (outbound tau = 1.4e-4 TU) the 30-node switch knot sat 6.6e-5 TU after
    // the primer null of the 68-node solution, which left 1.1e-5 in the propagated
    // velocity and d2H/du2 < 0 at the knot node.
    state = mesh_state{std::move(out.problem), std::move(first), std::move(out.fractions)};
    for (int round = 0;; ++round) {
        const auto before = node_counts(state.result);
        auto refined = refine_nodes(state.problem, settings, std::move(state.result), mesh.refinement);
        out.passes.insert(out.passes.end(), refined.passes.begin(), refined.passes.end());
        out.resolved = refined.resolved;
        state.result = std::move(refined.result);
        if (mesh.switch_knots == 0 || node_counts(state.result) == before || round == mesh.refinement.max_passes) break;
        // NOTE: only Solve_Succeeded, as in refine_nodes: on the cycler refined to 68 - 90
        // nodes the moved solves ended at the acceptable level (90 - 708 iterations).
        if (!settle_switches(*m, problem, settings, mesh, switches, state, out.switch_moves, true)) break;
        out.switches = switches;
    }
    out.result = std::move(state.result);
    out.problem = std::move(state.problem);
    out.fractions = std::move(state.fractions);
    return out;
}

} // namespace ocpaudit::optimizer
