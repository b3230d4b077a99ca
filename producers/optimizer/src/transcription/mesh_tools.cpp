#include "transcription/mesh_tools.hpp"

#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/optimizer/ps_segments.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include "transcription/states_and_costates.hpp"

#include <string>

namespace ocpaudit::optimizer {

std::vector<ps_phase_result> phase_segments(const ps_result& r, const std::vector<std::vector<double>>& fractions,
                                            std::size_t p)
{
    std::size_t first = 0;
    for (std::size_t q = 0; q < p; ++q) first += fractions[q].size() + 1;
    return {r.phases.begin() + static_cast<std::ptrdiff_t>(first),
            r.phases.begin() + static_cast<std::ptrdiff_t>(first + fractions[p].size() + 1)};
}

std::pair<double, double> span_of(const std::vector<ps_phase_result>& segs)
{
    return {segs.front().time(0), segs.back().time(segs.back().time.size() - 1)};
}

std::size_t segment_holding(const std::vector<ps_phase_result>& segs, double t)
{
    std::size_t j = 0;
    while (j + 1 < segs.size() && t > segs[j].time(segs[j].time.size() - 1)) ++j;
    return j;
}

// NOTE: one time at a time, in these two column groups, as the warm starts were
// built when the committed files were made: evaluating all of a segment's times
// at once changes the products' rounding (the cycler file then moved by 2.2e-9 and
// its bracketed solve at tol 1e-10 ended at the acceptable level instead of
// Solve_Succeeded).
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

ps_result remesh(const ps_result& old, const std::vector<std::vector<double>>& old_fractions,
                 const std::vector<std::vector<double>>& knots, int nodes)
{
    std::size_t segments = 0;
    for (const auto& k : knots) segments += k.size() + 1;
    return remesh(old, old_fractions, knots, std::vector<int>(segments, nodes));
}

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

std::vector<int> node_counts(const ps_result& r)
{
    std::vector<int> n;
    for (const auto& ph : r.phases) n.push_back(static_cast<int>(ph.time.size()));
    return n;
}

// NOTE: not remesh(), which samples each new time in the old segment that holds it: a
// moved switch knot then puts a segment's last nodes on the other side of the old
// knot, where the control jumps and the states' derivative kinks, and the spectral
// derivative of those samples misses the dynamics. Measured on the cycler: the knot
// moves started 3.8e-2 - 9.6e-2 infeasible (radial-velocity defects of the end nodes
// beside the switch knots) and took 48 - 220 IPOPT iterations, one ending at the
// acceptable level (dropped); extrapolated, the first four (moves of 2.1e-3 .. 5.5e-5 of
// the phase) start 4.4e-3, 2.2e-3, 8.5e-4 and 2.4e-4 infeasible, and all take 17 - 66,
// Solve_Succeeded, to the same objectives (to 1e-10).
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

void carry_branch(const ps_phase& from, ps_phase& to)
{
    to.fixed_branch = from.fixed_branch;
    to.hold_first_control = from.hold_first_control;
    to.hold_last_control = from.hold_last_control;
}

} // namespace ocpaudit::optimizer
