#include "sail_heuristics/mesh_stages.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/optimizer/acceptance.hpp"
#include "ocpaudit/optimizer/control_jacobians.hpp"
#include "ocpaudit/optimizer/ps_segments.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>

namespace ocpaudit::optimizer {

namespace {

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
/// @throws input_error for a model without a registered steering-law derivative (control_jacobians.hpp).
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
        if (!optimal_control_jacobian(m, span(xl), span(*lambda), du_dx, du_dl))
            throw_input_error(fmt::format("model '{}'", m.id()), "no derivative of the steering law at a switch knot",
                              "a model with a steering-law derivative (control_jacobians.hpp) for primer brackets");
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

} // namespace

void add_primer_brackets(mesh_context& c)
{
    const auto& m = c.m;
    const auto& mesh = c.mesh;
    const auto& settings = c.settings;
    const auto& switches = c.switches;
    auto& state = c.state;
    auto& out = c.out;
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

    auto problem_b = meshed(c.problem, fractions_b);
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
    // NOTE: the warm start is near feasible and near optimal, so the barrier starts at
    // near_optimum_mu_init (NOTES.md, "Primer brackets": IPOPT's default left it).
    auto bracket_settings = settings;
    bracket_settings.mu_init = near_optimum_mu_init;
    auto next = solve_pseudospectral(problem_b, bracket_settings, &warm);
    out.primer_pass = knot_move{0.0, next.status, next.iterations, next.objective, false};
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
    out.primer_pass->kept = c.offer(std::move(problem_b), std::move(next), std::move(fractions_b));
}

} // namespace ocpaudit::optimizer
