#include "sail_heuristics/mesh_stages.hpp"

#include "ocpaudit/optimizer/acceptance.hpp"
#include "ocpaudit/optimizer/ps_segments.hpp"
#include "ocpaudit/optimizer/switch_knots.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace ocpaudit::optimizer {

namespace {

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

/// The wrap crossings of @p segs (consecutive, spanning [t0, tf]) more than
/// wrap_merge_fraction of the span inside it, where the control's authority is at
/// least wrap_min_authority of the phase's largest: where wrap knots go.
std::vector<double> wrap_knot_crossings(const model& m, const std::vector<ps_phase_result>& segs, double t0, double tf)
{
    const double margin = wrap_merge_fraction * (tf - t0);
    const auto crossings = wrap_crossings(m, segs, t0 + margin, tf - margin);
    const auto authority = authority_fractions(m, segs, crossings);
    std::vector<double> out;
    for (std::size_t i = 0; i < crossings.size(); ++i)
        if (authority[i] >= wrap_min_authority) out.push_back(crossings[i]);
    return out;
}

/// Moves wrap knot @p w to the wrap crossing of @p segs (spanning [t0, tf]) nearest it
/// within switch_search_half_width of the span; returns the move as a fraction of the
/// span (0 when there is none, and @p w stays).
double move_to_crossing(const model& m, const std::vector<ps_phase_result>& segs, double t0, double tf, double& w)
{
    const double hw = switch_search_half_width * (tf - t0);
    const auto found = wrap_crossings(m, segs, std::max(t0, w - hw), std::min(tf, w + hw));
    if (found.empty()) return 0.0;
    const double to = *std::min_element(found.begin(), found.end(), [&](double a, double b) {
        return std::abs(a - w) < std::abs(b - w);
    });
    const double move = std::abs(to - w) / (tf - t0);
    w = to;
    return move;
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

} // namespace

// Wrap knots, once the switches (and their brackets) have settled: the crossings of
// the last solution, then moved to each new solution's crossing; the other knots stay.
// NOTE: after the brackets because the crossing comes from the costates (NOTES.md,
// "Wrap knots": on the unbracketed double rendezvous the knots wandered).
void add_early_wrap_knots(mesh_context& c)
{
    const auto& m = c.m;
    const auto& mesh = c.mesh;
    auto& state = c.state;
    auto& out = c.out;
    std::vector<std::vector<double>> wraps(c.switches.size()), settled(c.switches.size());
    for (std::size_t p = 0; p < settled.size(); ++p) {
        const auto [t0, tf] = span_of(phase_segments(state.result, state.fractions, p));
        settled[p] = times_of(state.fractions[p], t0, tf);
    }
    bool wrapped = true;
    for (int pass = 0; wrapped && pass <= mesh.switch_passes; ++pass) {
        std::vector<std::vector<double>> moved_knots, fractions;
        auto moved = wraps;
        double largest = 0.0;
        for (std::size_t p = 0; p < c.switches.size(); ++p) {
            const auto segs = phase_segments(state.result, state.fractions, p);
            const auto [t0, tf] = span_of(segs);
            if (pass == 0) {
                moved[p] = wrap_knot_crossings(m, segs, t0, tf);
                if (!moved[p].empty()) largest = 1.0;
            }
            for (std::size_t i = 0; pass > 0 && i < moved[p].size(); ++i)
                largest = std::max(largest, move_to_crossing(m, segs, t0, tf, moved[p][i]));
            auto k = merged_knots(settled[p], moved[p], t0, tf);
            if (!k) {
                wrapped = false; // two knots within wrap_merge_fraction: no further mesh
                break;
            }
            fractions.push_back(fractions_of(*k, t0, tf));
            moved_knots.push_back(std::move(*k));
        }
        if (!wrapped || largest <= mesh.wrap_move_tolerance) break;
        auto problem_moved = meshed(c.problem, fractions);
        mark_fixed_branches(problem_moved, moved_knots, moved);
        const auto warm_moved = remesh(state.result, state.fractions, moved_knots, c.settings.nodes);
        auto next = solve_pseudospectral(problem_moved, c.settings, &warm_moved);
        knot_move record{largest, next.status, next.iterations, next.objective, false};
        const bool kept = c.offer(std::move(problem_moved), std::move(next), std::move(fractions));
        record.kept = kept;
        out.wrap_moves.push_back(std::move(record));
        if (!kept) break;
        wraps = std::move(moved);
        out.wraps = wraps;
    }
}

void add_late_wrap_knots(mesh_context& c)
{
    const auto& m = c.m;
    const auto& mesh = c.mesh;
    const auto& settings = c.settings;
    auto& state = c.state;
    auto& out = c.out;
    const auto base_problem = state.problem;
    const auto base_fractions = state.fractions;
    const auto base_result = state.result;
    std::vector<std::vector<double>> wraps(base_fractions.size());
    bool any = false;
    std::size_t first = 0;
    for (std::size_t p = 0; p < base_fractions.size(); ++p) {
        const auto segs = phase_segments(base_result, base_fractions, p);
        const auto [t0, tf] = span_of(segs);
        std::vector<bool> split(segs.size(), false);
        for (const double c : wrap_knot_crossings(m, segs, t0, tf)) {
            const auto s = segment_holding(segs, c);
            const auto& spec = base_problem.phases[first + s];
            // NOTE: one knot per segment, none in a steering-line segment (its law passes
            // edge-on by itself) or next to a knot already on a branch.
            if (spec.steering || spec.fixed_branch || split[s]) continue;
            split[s] = true;
            wraps[p].push_back(c);
            any = true;
        }
        first += segs.size();
    }
    if (!any) return;
    double move = 1.0; // the largest move to the re-solve's knots (1: the first)
    for (int pass = 0; pass <= mesh.switch_passes; ++pass) {
        std::vector<std::vector<double>> knots, fractions;
        std::vector<int> nodes;
        std::vector<ps_phase> specs;
        first = 0;
        for (std::size_t p = 0; p < base_fractions.size(); ++p) {
            const auto base_segs = phase_segments(base_result, base_fractions, p);
            const auto [t0, tf] = span_of(base_segs);
            auto k = merged_knots(times_of(base_fractions[p], t0, tf), wraps[p], t0, tf);
            if (!k) return; // a crossing moved within wrap_merge_fraction of another knot
            std::vector<double> edges{t0};
            edges.insert(edges.end(), k->begin(), k->end());
            edges.push_back(tf);
            const auto is_wrap = [&](double t) { return std::find(wraps[p].begin(), wraps[p].end(), t) != wraps[p].end(); };
            const auto last_segs = phase_segments(state.result, state.fractions, p);
            for (std::size_t s = 0; s + 1 < edges.size(); ++s) {
                const double a = edges[s], b = edges[s + 1];
                const auto bs = segment_holding(base_segs, 0.5 * (a + b));
                auto spec = base_problem.phases[first + bs];
                const auto& seg = base_segs[bs];
                const double length = seg.time(seg.time.size() - 1) - seg.time(0);
                if (is_wrap(a) || is_wrap(b)) {
                    spec.fixed_branch = true;
                    spec.hold_first_control = is_wrap(a);
                    spec.hold_last_control = is_wrap(b);
                    if (2.0 * (b - a) < length) spec.nodes = mesh.wrap_piece_nodes;
                }
                if (spec.steering) {
                    // The line as last solved (its held slopes unchanged).
                    const auto& solved = last_segs[segment_holding(last_segs, 0.5 * (a + b))];
                    if (solved.line_value.size() == spec.steering->value.size()) spec.steering->value = solved.line_value;
                }
                nodes.push_back(spec.nodes > 0 ? spec.nodes : settings.nodes);
                specs.push_back(std::move(spec));
            }
            fractions.push_back(fractions_of(*k, t0, tf));
            knots.push_back(std::move(*k));
            first += base_segs.size();
        }
        auto problem_w = meshed(c.problem, fractions);
        for (std::size_t i = 0; i < specs.size(); ++i) {
            auto& to = problem_w.phases[i];
            to.nodes = specs[i].nodes;
            carry_branch(specs[i], to);
            to.steering = specs[i].steering;
        }
        const auto warm = remesh(state.result, state.fractions, knots, nodes);
        // NOTE: from the barrier of the primer brackets, for the same reason (NOTES.md,
        // "Late wrap knots": IPOPT's default mu_init left the optimum).
        auto wrap_settings = settings;
        wrap_settings.mu_init = near_optimum_mu_init;
        auto next = solve_pseudospectral(problem_w, wrap_settings, &warm);
        knot_move record{move, next.status, next.iterations, next.objective, false};
        const bool kept = c.offer(std::move(problem_w), std::move(next), std::move(fractions));
        record.kept = kept;
        out.wrap_moves.push_back(std::move(record));
        if (!kept) return;
        out.wraps = wraps;
        // The crossings of the new solution, nearest each knot.
        move = 0.0;
        for (std::size_t p = 0; p < wraps.size(); ++p) {
            const auto segs = phase_segments(state.result, state.fractions, p);
            const auto [t0, tf] = span_of(segs);
            for (double& w : wraps[p]) move = std::max(move, move_to_crossing(m, segs, t0, tf, w));
        }
        if (move <= mesh.wrap_move_tolerance) return;
    }
}

} // namespace ocpaudit::optimizer
