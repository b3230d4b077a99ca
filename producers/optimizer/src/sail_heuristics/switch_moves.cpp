#include "sail_heuristics/mesh_stages.hpp"

#include "ocpaudit/optimizer/acceptance.hpp"
#include "ocpaudit/optimizer/ps_segments.hpp"
#include "ocpaudit/optimizer/switch_knots.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ocpaudit::optimizer {

namespace {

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

} // namespace

bool move_switch_knots(mesh_context& c)
{
    const auto& m = c.m;
    const auto& mesh = c.mesh;
    auto& state = c.state;
    bool solved = false;
    for (int pass = 0; state.result.converged && pass < mesh.switch_passes; ++pass) {
        std::vector<std::vector<double>> moved_knots, fractions;
        auto moved_switches = c.switches;
        double largest = 0.0;
        for (std::size_t p = 0; p < c.switches.size(); ++p) {
            const auto segs = phase_segments(state.result, state.fractions, p);
            const auto [t0, tf] = span_of(segs);
            auto& k = moved_knots.emplace_back(times_of(state.fractions[p], t0, tf));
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
        auto problem_moved = meshed(c.problem, fractions);
        for (std::size_t i = 0; i < problem_moved.phases.size(); ++i) {
            problem_moved.phases[i].nodes = state.problem.phases[i].nodes;
            carry_branch(state.problem.phases[i], problem_moved.phases[i]);
        }
        const auto warm_moved = moved_warm_start(state.result, moved_knots);
        auto next = solve_pseudospectral(problem_moved, c.settings, &warm_moved);
        knot_move record{largest, next.status, next.iterations, next.objective, false};
        const bool kept = c.offer(std::move(problem_moved), std::move(next), std::move(fractions));
        record.kept = kept;
        c.out.switch_moves.push_back(std::move(record));
        solved = true;
        if (!kept) break;
        c.switches = std::move(moved_switches);
    }
    return solved;
}

void add_turn_brackets(mesh_context& c)
{
    const auto& mesh = c.mesh;
    const auto& settings = c.settings;
    const auto& first = c.state.result;
    const auto& fractions = c.state.fractions;
    std::vector<std::vector<double>> knots_b, fractions_b;
    bool any = false;
    for (std::size_t p = 0; p < c.switches.size(); ++p) {
        const auto [t0, tf] = span_of(phase_segments(first, fractions, p));
        knots_b.push_back(bracketed_knots(c.switches[p], t0, tf, mesh.bracket_factor, mesh.bracket_min_width));
        any = any || knots_b.back().size() > c.switches[p].size();
        fractions_b.push_back(fractions_of(knots_b.back(), t0, tf));
    }
    if (!any) return;
    auto problem_b = meshed(c.problem, fractions_b);
    // Two starts: the last solution interpolated (its controls on one branch), and,
    // when that is not adoptable, every node's control from the steering law of its
    // costates (NOTE: NOTES.md, "Turn brackets", measured on the double rendezvous).
    const auto interpolated = remesh(first, fractions, knots_b, settings.nodes);
    auto bracketed = solve_pseudospectral(problem_b, settings, &interpolated);
    if (!adoptable(bracketed, first)) {
        const auto warm_b = steering_remesh(c.m, first, fractions, knots_b, settings.nodes, settings.periodic_controls);
        auto second = solve_pseudospectral(problem_b, settings, &warm_b);
        second.iterations += bracketed.iterations;
        second.seconds += bracketed.seconds;
        bracketed = std::move(second);
    }
    c.out.bracket_pass = {{}, 0.0, bracketed.status, bracketed.iterations, bracketed.seconds, bracketed.objective};
    c.out.bracket_kept = c.offer(std::move(problem_b), std::move(bracketed), std::move(fractions_b));
}

} // namespace ocpaudit::optimizer
