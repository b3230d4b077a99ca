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
#include <span>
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

// IPOPT mu_init for the primer-bracket solve (see its use).
constexpr double primer_bracket_mu_init = 1e-9;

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

/// The index, in @p segs (consecutive), of the segment whose span holds @p t.
std::size_t segment_holding(const std::vector<ps_phase_result>& segs, double t)
{
    std::size_t j = 0;
    while (j + 1 < segs.size() && t > segs[j].time(segs[j].time.size() - 1)) ++j;
    return j;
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
        const std::size_t j = segment_holding(segs, times(k));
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

/// A segment's branch marks carried to the segment that replaces it on a new mesh.
void carry_branch(const ps_phase& from, ps_phase& to)
{
    to.fixed_branch = from.fixed_branch;
    to.hold_first_control = from.hold_first_control;
    to.hold_last_control = from.hold_last_control;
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
        auto problem_moved = meshed(problem, fractions);
        for (std::size_t i = 0; i < problem_moved.phases.size(); ++i) {
            problem_moved.phases[i].nodes = state.problem.phases[i].nodes;
            carry_branch(state.problem.phases[i], problem_moved.phases[i]);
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

/// The closest approach to zero of the line value + (t - t_ref) slope: its time, the
/// distance, and that distance over |slope| (the turn's time scale).
struct approach {
    double center = 0.0, miss = 0.0, tau = 0.0;
};

approach closest_approach(const Eigen::VectorXd& value, const Eigen::VectorXd& slope, double t_ref)
{
    const double s2 = slope.squaredNorm(), dt = -value.dot(slope) / s2, miss = (value + dt * slope).norm();
    return {t_ref + dt, miss, miss / std::sqrt(s2)};
}

/// The steering line at knot time @p t between segments @p left and @p right: the
/// costate averaged over the knot's two nodes, its slope from the costate equation
/// (averaged over the two sides' controls), on the components the steering law sees
/// there (nonzero du*/dlambda at either node).
/// @throws input_error for a model without optimal_control_jacobian.
steering_line knot_line(const model& m, const ps_phase_result& left, const ps_phase_result& right, double t)
{
    const int nx = m.nx(), nu = m.nu();
    const auto last = left.time.size() - 1;
    const Eigen::VectorXd xl = left.states.row(last).transpose(), xr = right.states.row(0).transpose(),
                          ul = left.controls.row(last).transpose(), ur = right.controls.row(0).transpose(),
                          ll = left.costates.row(last).transpose(), lr = right.costates.row(0).transpose();
    const auto span = [](const Eigen::VectorXd& v) { return std::span<const double>(v.data(), static_cast<std::size_t>(v.size())); };
    Eigen::VectorXd dl(nx), dr(nx);
    m.costate_dynamics(span(xl), span(ul), span(ll), {dl.data(), static_cast<std::size_t>(nx)});
    m.costate_dynamics(span(xr), span(ur), span(lr), {dr.data(), static_cast<std::size_t>(nx)});
    steering_line line;
    line.costate = 0.5 * (ll + lr);
    const Eigen::VectorXd slope = 0.5 * (dl + dr);
    std::vector<double> du_dx(static_cast<std::size_t>(nu * nx)), du_dl(du_dx.size());
    std::vector<bool> seen(static_cast<std::size_t>(nx), false);
    for (const auto* lambda : {&ll, &lr}) {
        if (!m.optimal_control_jacobian(span(xl), span(*lambda), du_dx, du_dl))
            throw_input_error(fmt::format("model '{}'", m.id()), "no derivative of the steering law at a switch knot",
                              "a model with an analytic optimal_control_jacobian for primer brackets");
        for (int c = 0; c < nu; ++c)
            for (int j = 0; j < nx; ++j)
                if (du_dl[static_cast<std::size_t>(c * nx + j)] != 0.0) seen[static_cast<std::size_t>(j)] = true;
    }
    for (int j = 0; j < nx; ++j)
        if (seen[static_cast<std::size_t>(j)]) line.components.push_back(j);
    const auto n = static_cast<Eigen::Index>(line.components.size());
    line.value.resize(n);
    line.slope.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        line.value(i) = line.costate(line.components[static_cast<std::size_t>(i)]);
        line.slope(i) = slope(line.components[static_cast<std::size_t>(i)]);
    }
    line.t_ref = t;
    return line;
}

/// The primer brackets of fixed_mesh_settings::primer_bracket_factor on @p state
/// (each narrow switch's knot replaced by a steering-line segment), solved once from
/// the last solution; @p state becomes the bracketed mesh when the solve is kept.
void add_primer_brackets(const model& m, const ps_problem& problem, const ps_settings& settings,
                         const fixed_mesh_settings& mesh, const std::vector<std::vector<switch_point>>& switches,
                         mesh_state& state, fixed_mesh_solution& out)
{
    std::vector<std::vector<double>> knots_b, fractions_b;
    // Per new segment: the old segment it continues (meshed numbering), or -1 - b for bracket b.
    std::vector<int> origin;
    std::vector<steering_line> lines;
    std::vector<std::pair<std::size_t, std::size_t>> sides; // per bracket: old left and right segment
    int old_first = 0;
    for (std::size_t p = 0; p < state.fractions.size(); ++p) {
        const auto segs = phase_segments(state.result, state.fractions, p);
        const auto [t0, tf] = span_of(segs);
        const auto k = times_of(state.fractions[p], t0, tf);
        std::vector<int> bracket_of(k.size(), -1);
        for (const auto& sw : p < switches.size() ? switches[p] : std::vector<switch_point>{}) {
            if (!(sw.width < mesh.bracket_min_width * (tf - t0)) || k.empty()) continue;
            const auto i = static_cast<std::size_t>(std::min_element(k.begin(), k.end(), [&](double a, double b) {
                                                        return std::abs(a - sw.time) < std::abs(b - sw.time);
                                                    }) - k.begin());
            if (bracket_of[i] >= 0) continue;
            auto line = knot_line(m, segs[i], segs[i + 1], k[i]);
            if (line.components.empty()) continue;
            const auto guess = closest_approach(line.value, line.slope, k[i]);
            const double before = i == 0 ? t0 : k[i - 1], after = i + 1 == k.size() ? tf : k[i + 1];
            // NOTE: the bracket holds the knot (the old segments' values on either side are
            // interpolated inside them, never extrapolated) and stays within half the way
            // to the neighbouring knots.
            const double half = std::min({std::max(mesh.primer_bracket_factor * guess.tau, 2.0 * std::abs(guess.center - k[i])),
                                          0.5 * (k[i] - before), 0.5 * (after - k[i])});
            const double center = std::clamp(guess.center, k[i] - 0.5 * half, k[i] + 0.5 * half);
            line.value += (center - k[i]) * line.slope;
            line.t_ref = center;
            // NOTE: both slopes held at the knot's costate equation: measured on the
            // cycler with only the gauge held, the NLP's slope direction (the law on
            // either side of the turn, weakly tied to the cost) left the line's costates
            // 1.7 % off the neighbours' Hamiltonian.
            line.held.clear();
            for (std::size_t c = 0; c < line.components.size(); ++c)
                line.held.push_back(static_cast<int>(line.components.size() + c));
            bracket_of[i] = static_cast<int>(lines.size());
            lines.push_back(std::move(line));
            sides.emplace_back(static_cast<std::size_t>(old_first) + i, static_cast<std::size_t>(old_first) + i + 1);
            out.primer_brackets.push_back({p, k[i], center - half, center + half, guess.center, guess.miss, guess.tau});
        }
        auto& kb = knots_b.emplace_back();
        for (std::size_t i = 0; i <= k.size(); ++i) {
            origin.push_back(old_first + static_cast<int>(i));
            if (i == k.size()) break;
            if (bracket_of[i] < 0) {
                kb.push_back(k[i]);
                continue;
            }
            const auto& b = out.primer_brackets[static_cast<std::size_t>(bracket_of[i])];
            kb.push_back(b.from);
            kb.push_back(b.to);
            origin.push_back(-1 - bracket_of[i]);
        }
        fractions_b.push_back(fractions_of(kb, t0, tf));
        old_first += static_cast<int>(k.size()) + 1;
    }
    if (lines.empty()) return;

    auto problem_b = meshed(problem, fractions_b);
    ps_result warm = state.result;
    warm.phases.clear();
    std::vector<double> lo(static_cast<std::size_t>(m.nu())), hi(lo.size()), u(lo.size());
    m.control_bounds(lo, hi);
    std::size_t i = 0;
    for (const auto& kb : knots_b) {
        for (std::size_t s = 0; s <= kb.size(); ++s, ++i) {
            auto& spec = problem_b.phases[i];
            const int o = origin[i];
            if (o >= 0) {
                const auto& old = state.result.phases[static_cast<std::size_t>(o)];
                spec.nodes = state.problem.phases[static_cast<std::size_t>(o)].nodes;
                carry_branch(state.problem.phases[static_cast<std::size_t>(o)], spec);
                const double a = s == 0 ? old.time(0) : kb[s - 1];
                const double b = s == kb.size() ? old.time(old.time.size() - 1) : kb[s];
                warm.phases.push_back(interpolate_phase(old, lgl_times(static_cast<int>(old.time.size()), a, b)));
                continue;
            }
            const auto bi = static_cast<std::size_t>(-1 - o);
            const auto& line = lines[bi];
            const auto& left = state.result.phases[sides[bi].first];
            const auto& right = state.result.phases[sides[bi].second];
            const double knot = out.primer_brackets[bi].knot;
            spec.nodes = mesh.primer_bracket_nodes;
            spec.steering = line;
            const Eigen::VectorXd t = lgl_times(mesh.primer_bracket_nodes, kb[s - 1], kb[s]);
            auto seg = interpolate_phase(left, t);
            const auto from_right = interpolate_phase(right, t);
            // Periodic controls on the branch nearest the node before (the left segment's last first).
            Eigen::VectorXd reference = left.controls.row(left.controls.rows() - 1).transpose();
            for (Eigen::Index n = 0; n < t.size(); ++n) {
                if (t(n) > knot) seg.states.row(n) = from_right.states.row(n);
                const Eigen::VectorXd lambda = line.costate_at(t(n));
                const Eigen::VectorXd x = seg.states.row(n).transpose();
                m.optimal_control({x.data(), static_cast<std::size_t>(x.size())},
                                  {lambda.data(), static_cast<std::size_t>(lambda.size())}, u);
                for (int c = 0; c < m.nu(); ++c) {
                    const auto ci = static_cast<std::size_t>(c);
                    seg.controls(n, c) = settings.periodic_controls ? nearest_branch(u[ci], reference(c), lo[ci], hi[ci]) : u[ci];
                }
                reference = seg.controls.row(n).transpose();
            }
            warm.phases.push_back(std::move(seg));
        }
    }
    // NOTE: IPOPT's default mu_init (0.1) moved the warm start far off at once (the
    // cycler: first step 0.29 long, objective 0.1208753 -> 0.1218, Restoration_Failed
    // after 64 iterations); the warm start is 4.2e-5 from feasible and near optimal, so
    // the barrier starts at primer_bracket_mu_init (Solve_Succeeded in 22 - 36).
    auto bracket_settings = settings;
    bracket_settings.mu_init = primer_bracket_mu_init;
    auto next = solve_pseudospectral(problem_b, bracket_settings, &warm);
    out.primer_pass = knot_move{0.0, next.status, next.iterations, next.objective, adoptable(next, state.result)};
    std::size_t b = 0;
    for (std::size_t n = 0; n < origin.size() && next.converged; ++n) {
        if (origin[n] >= 0) continue;
        const auto& ph = next.phases[n];
        const auto a = closest_approach(ph.line_value, ph.line_slope, lines[b].t_ref);
        out.primer_brackets[b].center = a.center;
        out.primer_brackets[b].miss = a.miss;
        out.primer_brackets[b].tau = a.tau;
        ++b;
    }
    if (out.primer_pass->kept) state = {std::move(problem_b), std::move(next), std::move(fractions_b)};
}

/// The wrap knots of fixed_mesh_settings::wrap_after_refinement on @p state (refined,
/// its primer brackets solved): a knot at each wrap crossing of the last solution's
/// costates that lies in a segment of free controls, the segment split there into two
/// pieces on fixed branches whose end controls at the knot are held at edge-on
/// (ps_phase::hold_first_control), the longer piece keeping the segment's nodes and the
/// shorter getting wrap_piece_nodes; then moved to each new solution's crossing as the
/// early wrap knots are. @p state becomes each re-solve that is adoptable.
void add_late_wrap_knots(const model& m, const ps_problem& problem, const ps_settings& settings,
                         const fixed_mesh_settings& mesh, mesh_state& state, fixed_mesh_solution& out)
{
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
        auto problem_w = meshed(problem, fractions);
        for (std::size_t i = 0; i < specs.size(); ++i) {
            auto& to = problem_w.phases[i];
            to.nodes = specs[i].nodes;
            carry_branch(specs[i], to);
            to.steering = specs[i].steering;
        }
        const auto warm = remesh(state.result, state.fractions, knots, nodes);
        // NOTE: from the barrier of the primer brackets, for the same reason: measured on
        // the cycler, with IPOPT's default mu_init the first step was 4.1 long and the
        // solve left the optimum (0.137 VU after 40 iterations).
        auto wrap_settings = settings;
        wrap_settings.mu_init = primer_bracket_mu_init;
        auto next = solve_pseudospectral(problem_w, wrap_settings, &warm);
        out.wrap_moves.push_back({move, next.status, next.iterations, next.objective, adoptable(next, state.result)});
        if (!out.wrap_moves.back().kept) return;
        state = {std::move(problem_w), std::move(next), std::move(fractions)};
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

} // namespace

bool adoptable(const ps_result& next, const ps_result& current)
{
    const bool worse = next.objective - current.objective > wrap_objective_tolerance * std::abs(current.objective);
    return next.status == "Solve_Succeeded" && !worse;
}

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
        settled[p] = times_of(out.fractions[p], t0, tf);
    }
    bool wrapped = mesh.wrap_knots && !mesh.wrap_after_refinement && first.converged;
    for (int pass = 0; wrapped && pass <= mesh.switch_passes; ++pass) {
        std::vector<std::vector<double>> moved_knots, fractions;
        auto moved = wraps;
        double largest = 0.0;
        for (std::size_t p = 0; p < switches.size(); ++p) {
            const auto segs = phase_segments(first, out.fractions, p);
            const auto [t0, tf] = span_of(segs);
            if (pass == 0) {
                moved[p] = wrap_knot_crossings(*m, segs, t0, tf);
                if (!moved[p].empty()) largest = 1.0;
            }
            for (std::size_t i = 0; pass > 0 && i < moved[p].size(); ++i)
                largest = std::max(largest, move_to_crossing(*m, segs, t0, tf, moved[p][i]));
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
        // A wrap knot refines the mesh where the dynamics are only C^1 (adoptable).
        out.wrap_moves.push_back({largest, next.status, next.iterations, next.objective, adoptable(next, first)});
        if (!out.wrap_moves.back().kept) break;
        wraps = std::move(moved);
        out.wraps = wraps;
        first = std::move(next);
        out.fractions = std::move(fractions);
        out.problem = std::move(problem_moved);
    }
    const bool primer = mesh.switch_knots > 0 && mesh.primer_bracket_factor > 0.0;
    if (!first.converged || mesh.refinement.max_passes == 0) {
        out.passes.push_back({{}, 0.0, first.status, first.iterations, first.seconds, first.objective});
        state = mesh_state{std::move(out.problem), std::move(first), std::move(out.fractions)};
        if (primer && state.result.converged) add_primer_brackets(*m, problem, settings, mesh, switches, state, out);
        out.result = std::move(state.result);
        out.problem = std::move(state.problem);
        out.fractions = std::move(state.fractions);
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
    if (primer && state.result.converged)
        add_primer_brackets(*m, problem, settings, mesh, switches, state, out);
    if (mesh.wrap_knots && mesh.wrap_after_refinement && state.result.converged)
        add_late_wrap_knots(*m, problem, settings, mesh, state, out);
    out.result = std::move(state.result);
    out.problem = std::move(state.problem);
    out.fractions = std::move(state.fractions);
    return out;
}

} // namespace ocpaudit::optimizer
