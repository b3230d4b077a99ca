#include "ocpaudit/optimizer/ps_segments.hpp"

#include "ocpaudit/optimizer/acceptance.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace ocpaudit::optimizer {

namespace {

/// One list (of knots or fractions) per phase, or an input_error naming @p what.
template <class Lists>
void require_one_list_per_phase(const char* what, const char* kind, const Lists& lists, std::size_t phases)
{
    if (lists.size() != phases)
        throw_input_error(what, fmt::format("{} {} lists", lists.size(), kind), fmt::format("{} (one per phase)", phases));
}

/// segmented() and meshed(): phase p split at the fractions @p cuts[p] of its
/// duration (the guesses split there); with @p fixed the knots stay at those
/// fractions, otherwise their times are free.
ps_problem split_phases(const ps_problem& problem, const std::vector<std::vector<double>>& cuts, bool fixed)
{
    const int phases = static_cast<int>(problem.phases.size());
    const int nx = phases > 0 ? static_cast<int>(problem.phases[0].guess_x0.size()) : 0;
    std::vector<int> first(static_cast<std::size_t>(phases) + 1, 0); // first segment of each phase
    for (int p = 0; p < phases; ++p)
        first[static_cast<std::size_t>(p) + 1] = first[static_cast<std::size_t>(p)] +
                                                 static_cast<int>(cuts[static_cast<std::size_t>(p)].size()) + 1;
    if (first.back() == phases) return problem;
    ps_problem out = problem;
    out.phases.clear();
    out.knots.clear();
    for (int p = 0; p < phases; ++p) {
        const auto& ph = problem.phases[static_cast<std::size_t>(p)];
        std::vector<double> edges{0.0};
        edges.insert(edges.end(), cuts[static_cast<std::size_t>(p)].begin(), cuts[static_cast<std::size_t>(p)].end());
        edges.push_back(1.0);
        const int segments = static_cast<int>(edges.size()) - 1;
        for (int s = 0; s < segments; ++s) {
            ps_phase seg = ph;
            seg.name = segments == 1 ? ph.name : fmt::format("{}.{}", ph.name, s);
            const double a = edges[static_cast<std::size_t>(s)], b = edges[static_cast<std::size_t>(s) + 1];
            seg.guess_x0 = ph.guess_x0 + a * (ph.guess_xf - ph.guess_x0);
            seg.guess_xf = ph.guess_x0 + b * (ph.guess_xf - ph.guess_x0);
            seg.guess_t0 = ph.guess_t0 + a * (ph.guess_tf - ph.guess_t0);
            seg.guess_tf = ph.guess_t0 + b * (ph.guess_tf - ph.guess_t0);
            // NOTE: the phase's duration bounds move to an event over the whole
            // phase; a segment only has to keep a positive length (on a fixed
            // mesh its fraction keeps it).
            seg.duration_lower = fixed ? 0.0 : 1e-2;
            if (s > 0) {
                seg.t0_lower = ph.t0_lower;
                seg.t0_upper = ph.t0_upper + ph.duration_upper;
            }
            out.phases.push_back(std::move(seg));
            if (s + 1 < segments) out.knots.push_back(knot{knot_kind::continuous, {}, {}});
        }
        if (p + 1 < phases) out.knots.push_back(problem.knots[static_cast<std::size_t>(p)]);
    }
    for (int p = 0; p < phases; ++p) {
        const auto& ph = problem.phases[static_cast<std::size_t>(p)];
        out.constraints.push_back({fmt::format("duration_{}", ph.name), ph.duration_lower, ph.duration_upper});
        const int segments = first[static_cast<std::size_t>(p) + 1] - first[static_cast<std::size_t>(p)];
        for (int s = 0; s + 1 < segments; ++s) {
            for (int j = 0; j < nx; ++j)
                out.constraints.push_back({fmt::format("segment_{}_{}_x{}", ph.name, s, j), 0.0, 0.0});
            out.constraints.push_back({fmt::format("segment_{}_{}_t", ph.name, s), 0.0, 0.0});
            if (fixed) out.constraints.push_back({fmt::format("segment_{}_{}_fraction", ph.name, s), 0.0, 0.0});
        }
    }
    const int stride = 2 * nx + 2;
    // The original boundary vector: phase p's start from its first segment, its end
    // from its last, then the parameters.
    const auto original = [phases, first, nx, stride](const ad_boundary& z) {
        std::vector<ad_scalar> zo;
        zo.reserve(static_cast<std::size_t>(phases * stride));
        for (int p = 0; p < phases; ++p) {
            const int a = first[static_cast<std::size_t>(p)], last = first[static_cast<std::size_t>(p) + 1] - 1;
            for (int j = 0; j < nx; ++j) zo.push_back(z.x0(a, j));
            for (int j = 0; j < nx; ++j) zo.push_back(z.xf(last, j));
            zo.push_back(z.t0(a));
            zo.push_back(z.tf(last));
        }
        return zo;
    };
    const auto n_params = problem.free_parameters.size();
    out.events = [events = problem.events, original, phases, first, nx, n_params, cuts,
                  fixed](const ad_boundary& z) {
        auto zo = original(z);
        for (std::size_t i = 0; i < n_params; ++i) zo.push_back(z.parameter(static_cast<int>(i)));
        auto e = events ? events(ad_boundary(zo, phases, nx)) : std::vector<ad_scalar>{};
        for (int p = 0; p < phases; ++p) {
            const int a = first[static_cast<std::size_t>(p)], last = first[static_cast<std::size_t>(p) + 1] - 1;
            e.push_back(z.tf(last) - z.t0(a));
            for (int s = a; s < last; ++s) {
                for (int j = 0; j < nx; ++j) e.push_back(z.x0(s + 1, j) - z.xf(s, j));
                e.push_back(z.t0(s + 1) - z.tf(s));
                // A fixed mesh: the knot at its fraction of the phase's duration.
                if (fixed)
                    e.push_back(z.tf(s) - z.t0(a) -
                                cuts[static_cast<std::size_t>(p)][static_cast<std::size_t>(s - a)] *
                                    (z.tf(last) - z.t0(a)));
            }
        }
        return e;
    };
    out.objective = [objective = problem.objective, original, phases, nx, n_params](const ad_boundary& z) {
        auto zo = original(z);
        for (std::size_t i = 0; i < n_params; ++i) zo.push_back(z.parameter(static_cast<int>(i)));
        return objective(ad_boundary(zo, phases, nx));
    };
    return out;
}

} // namespace

ps_problem segmented(const ps_problem& problem, int segments)
{
    if (segments < 1) throw_input_error("segments", std::to_string(segments), "at least 1");
    std::vector<double> uniform;
    for (int s = 1; s < segments; ++s) uniform.push_back(static_cast<double>(s) / segments);
    return split_phases(problem, std::vector<std::vector<double>>(problem.phases.size(), uniform), false);
}

ps_problem meshed(const ps_problem& problem, const std::vector<std::vector<double>>& fractions)
{
    require_one_list_per_phase("mesh", "fraction", fractions, problem.phases.size());
    for (std::size_t p = 0; p < fractions.size(); ++p)
        for (std::size_t i = 0; i < fractions[p].size(); ++i)
            if (!(fractions[p][i] > (i == 0 ? 0.0 : fractions[p][i - 1])) || !(fractions[p][i] < 1.0))
                throw_input_error(fmt::format("mesh of phase {}, fraction {}", p, i), fmt::format("{}", fractions[p][i]),
                                  "ascending fractions strictly inside (0, 1)");
    return split_phases(problem, fractions, true);
}

ps_phase_result interpolate_phase(const ps_phase_result& phase, const Eigen::VectorXd& times)
{
    const auto nx = phase.states.cols();
    Eigen::MatrixXd values(phase.time.size(), nx + phase.controls.cols());
    values << phase.states, phase.controls;
    const Eigen::MatrixXd at = barycentric_lagrange(phase.time, std::move(values)).evaluate_many(times);
    ps_phase_result out;
    out.time = times;
    out.states = at.leftCols(nx);
    out.controls = at.rightCols(at.cols() - nx);
    return out;
}

std::vector<double> equidistributed_knots(const ps_phase_result& phase, int segments)
{
    const Eigen::Index n = phase.controls.rows();
    std::vector<double> cumulative{0.0};
    for (Eigen::Index k = 0; k + 1 < n; ++k)
        cumulative.push_back(cumulative.back() + (phase.controls.row(k + 1) - phase.controls.row(k)).norm());
    std::vector<double> knots;
    for (int s = 1; s < segments; ++s) {
        const double level = cumulative.back() * s / segments;
        Eigen::Index k = 0;
        while (k + 2 < n && cumulative[static_cast<std::size_t>(k + 1)] < level) ++k;
        const double c0 = cumulative[static_cast<std::size_t>(k)], c1 = cumulative[static_cast<std::size_t>(k + 1)];
        const double f = c1 > c0 ? (level - c0) / (c1 - c0) : 0.5;
        knots.push_back(phase.time(k) + f * (phase.time(k + 1) - phase.time(k)));
    }
    // NOTE: a control without variation (or equal levels) would give repeated
    // knots; spread those evenly instead.
    for (std::size_t i = 0; i < knots.size(); ++i)
        if (!(knots[i] > (i == 0 ? phase.time(0) : knots[i - 1])) || !(knots[i] < phase.time(n - 1)))
            for (std::size_t j = 0; j < knots.size(); ++j)
                knots[j] = phase.time(0) + (phase.time(n - 1) - phase.time(0)) * static_cast<double>(j + 1) / segments;
    return knots;
}

ps_result split_result(const ps_result& coarse, const std::vector<std::vector<double>>& knots, int nodes)
{
    require_one_list_per_phase("knots", "phase", knots, coarse.phases.size());
    ps_result out = coarse;
    out.phases.clear();
    for (std::size_t p = 0; p < coarse.phases.size(); ++p) {
        const auto& ph = coarse.phases[p];
        std::vector<double> edges{ph.time(0)};
        edges.insert(edges.end(), knots[p].begin(), knots[p].end());
        edges.push_back(ph.time(ph.time.size() - 1));
        for (std::size_t s = 0; s + 1 < edges.size(); ++s) {
            if (!(edges[s + 1] > edges[s]))
                throw_input_error(fmt::format("knots of phase {}", p), fmt::format("{} after {}", edges[s + 1], edges[s]),
                                  "ascending times inside the phase");
            out.phases.push_back(interpolate_phase(ph, lgl_times(nodes, edges[s], edges[s + 1])));
        }
    }
    return out;
}

std::vector<double> fractions_of(const std::vector<double>& knots, double t0, double tf)
{
    std::vector<double> f;
    for (const double t : knots) f.push_back((t - t0) / (tf - t0));
    return f;
}

std::vector<double> times_of(const std::vector<double>& fractions, double t0, double tf)
{
    std::vector<double> t;
    for (const double f : fractions) t.push_back(t0 + f * (tf - t0));
    return t;
}

std::vector<std::vector<double>> knot_fractions(const ps_result& coarse, const std::vector<std::vector<double>>& knots)
{
    require_one_list_per_phase("knots", "phase", knots, coarse.phases.size());
    std::vector<std::vector<double>> fractions;
    for (std::size_t p = 0; p < knots.size(); ++p) {
        const auto& ph = coarse.phases[p];
        fractions.push_back(fractions_of(knots[p], ph.time(0), ph.time(ph.time.size() - 1)));
    }
    return fractions;
}

double legendre_tail(const ps_phase_result& segment)
{
    const int n = static_cast<int>(segment.time.size());
    if (n < 3) throw_input_error("segment", fmt::format("{} nodes", n), "at least 3 for a Legendre tail");
    const Eigen::VectorXd tau = lgl_nodes(n);
    const Eigen::VectorXd w = lgl_weights(n);
    // Discrete Legendre coefficients of the interpolant: c_k = sum_i w_i v_i P_k(tau_i) / g_k
    // with g_k = 2 / (2k + 1), and g_{n-1} = 2 / (n - 1) for the last one (its LGL
    // quadrature norm).
    Eigen::VectorXd p_last(n), p_before(n);
    for (int i = 0; i < n; ++i) {
        p_last(i) = w(i) * legendre(n - 1, tau(i)) * (n - 1) / 2.0;
        p_before(i) = w(i) * legendre(n - 2, tau(i)) * (2.0 * (n - 2) + 1.0) / 2.0;
    }
    double worst = 0.0;
    const auto measure = [&](const Eigen::MatrixXd& values) {
        for (Eigen::Index j = 0; j < values.cols(); ++j) {
            const double scale = std::max(1.0, values.col(j).cwiseAbs().maxCoeff());
            const double tail = std::abs(p_last.dot(values.col(j))) + std::abs(p_before.dot(values.col(j)));
            worst = std::max(worst, tail / scale);
        }
    };
    measure(segment.states);
    measure(segment.controls);
    return worst;
}

node_refinement_result refine_nodes(ps_problem& problem, const ps_settings& settings, ps_result solved,
                                    const node_refinement& refinement)
{
    if (!(refinement.tolerance > 0.0))
        throw_input_error("node refinement tolerance", fmt::format("{}", refinement.tolerance), "a positive number");
    if (!(refinement.growth > 1.0))
        throw_input_error("node refinement growth", fmt::format("{}", refinement.growth), "more than 1");
    if (solved.phases.size() != problem.phases.size())
        throw_input_error("node refinement", fmt::format("a solution of {} phases", solved.phases.size()),
                          fmt::format("{} (the problem's)", problem.phases.size()));
    node_refinement_result out;
    out.result = std::move(solved);
    // The phases keep the node counts of the solution returned.
    const auto keep_result_nodes = [&] {
        for (std::size_t p = 0; p < out.result.phases.size(); ++p)
            problem.phases[p].nodes = static_cast<int>(out.result.phases[p].time.size());
    };
    for (int pass = 0;; ++pass) {
        node_refinement_pass record{{}, 0.0, out.result.status, out.result.iterations, out.result.seconds,
                                    out.result.objective};
        bool grown = false, over = false;
        for (std::size_t p = 0; p < out.result.phases.size(); ++p) {
            const auto& ph = out.result.phases[p];
            const int n = static_cast<int>(ph.time.size());
            record.nodes.push_back(n);
            const double tail = legendre_tail(ph);
            record.worst_tail = std::max(record.worst_tail, tail);
            auto& spec = problem.phases[p];
            spec.nodes = n;
            if (tail > refinement.tolerance) {
                over = true;
                const int more = std::min(refinement.max_nodes, static_cast<int>(std::ceil(refinement.growth * n)));
                if (more > n) {
                    spec.nodes = more;
                    grown = true;
                }
            }
        }
        out.passes.push_back(std::move(record));
        out.resolved = out.result.converged && !over;
        if (!out.result.converged || !over || !grown || pass == refinement.max_passes) {
            keep_result_nodes();
            return out;
        }
        auto next = solve_pseudospectral(problem, settings, &out.result);
        if (!adoptable(next, out.result)) {
            // NOTE: a solve the shared rule does not adopt (acceptance.hpp) ends the
            // refinement with the last solution (NOTES.md: the double rendezvous's
            // 68-node swing segments).
            out.passes.push_back({{}, 0.0, next.status, next.iterations, next.seconds, next.objective});
            keep_result_nodes();
            out.resolved = false;
            return out;
        }
        out.result = std::move(next);
    }
}

} // namespace ocpaudit::optimizer
