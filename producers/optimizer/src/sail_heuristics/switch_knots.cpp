#include "ocpaudit/optimizer/switch_knots.hpp"

#include "transcription/states_and_costates.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <Eigen/QR>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace ocpaudit::optimizer {

namespace {

// NOTE: samples per phase for the detection (the steering law's turn rate) and per
// search window for least_authority. On the coarse cycler the outbound turn is
// ~0.3 TU wide (nodes 14 - 16 of 40), ~300 samples of a 4.1 TU leg; on the mesh
// solutions it narrows to tau = 1e-3 TU, which the +-2 % window (0.16 TU) samples
// every 4e-5 TU. The cost is one interpolation and one optimal_control (and 65 H
// evaluations for the authority) per sample: milliseconds.
constexpr int switch_samples = 4000;
// NOTE: knots closer than 2 % of the duration to each other or to a phase end
// would give segments of a few LGL spacings; the turns they would resolve are
// another knot's (the rate peak is one hump, its neighbours are its flanks).
constexpr double switch_knot_separation = 0.02;

// NOTE: grid points per control for control_authority, an odd count so that the
// middle of the bounds (alpha = 0, the sail facing the Sun) is on it with both
// bounds. The sail's H(alpha) is a trigonometric polynomial of degree 3: 65 points
// find its maximum to ~(pi/64)^2 / 2 = 1.2e-3 of the range in general and exactly
// for a radial primer (maximum at 0 or at the edge-on bounds), the case of a primer
// crossing zero; only the argmin of the authority in time is used.
constexpr int authority_grid = 65;

// NOTE: the local refit of least_authority's parabola: over +- local_fit_widths tau
// around the last vertex (the turn and its flanks, where lambda_v is still close to
// linear), and at least +- local_fit_samples sample intervals (when the primer passes
// the origin closer than one sample), at most local_fit_passes times.
constexpr double local_fit_widths = 4.0;
constexpr double local_fit_samples = 16.0;
constexpr int local_fit_passes = 10;

// NOTE: bisection steps for a wrap crossing: 60 halvings of a sample interval
// (~1e-4 of a phase) reach rounding of the time.
constexpr int wrap_bisection_steps = 60;

/// The steering law along consecutive segments of one phase: states and costates
/// interpolated in the segment holding each time (the left one at a knot).
class steering_along {
public:
    steering_along(const model& m, const std::vector<ps_phase_result>& segments) : m_(m)
    {
        const int nx = m.nx();
        for (const auto& seg : segments) {
            const Eigen::Index n = seg.time.size();
            if (seg.costates.rows() != n || seg.costates.cols() != nx)
                throw_input_error("steering law along segments", "a segment without costates",
                                  "states and costates per node");
            ends_.push_back(seg.time(n - 1));
            interpolants_.push_back(states_and_costates(seg));
        }
        at_.resize(static_cast<std::size_t>(2 * nx));
    }

    void control(double t, std::span<double> u)
    {
        sample(t);
        m_.optimal_control(states(), costates(), u);
    }

    /// The control's authority over H at t (control_authority).
    double authority(double t)
    {
        sample(t);
        return control_authority(m_, states(), costates());
    }

private:
    void sample(double t)
    {
        std::size_t j = 0;
        while (j + 1 < ends_.size() && t > ends_[j]) ++j;
        interpolants_[j].evaluate(t, at_);
    }
    std::span<const double> states() const { return std::span<const double>(at_).first(static_cast<std::size_t>(m_.nx())); }
    std::span<const double> costates() const
    {
        return std::span<const double>(at_).subspan(static_cast<std::size_t>(m_.nx()), static_cast<std::size_t>(m_.nx()));
    }

    const model& m_;
    std::vector<double> ends_;
    std::vector<barycentric_lagrange> interpolants_;
    std::vector<double> at_;
};

} // namespace

double control_authority(const model& m, std::span<const double> x, std::span<const double> lambda)
{
    const int nu = m.nu();
    if (nu > 2) throw_input_error(fmt::format("model '{}'", m.id()), fmt::format("{} controls", nu), "1 or 2 for the authority grid");
    std::vector<double> lo(static_cast<std::size_t>(nu)), hi(lo.size()), u(lo.size());
    m.control_bounds(lo, hi);
    m.optimal_control(x, lambda, u);
    const double h_min = m.hamiltonian(x, u, lambda, 0.0);
    double h_max = h_min;
    const int points = nu == 1 ? authority_grid : authority_grid * authority_grid;
    for (int i = 0; i < points; ++i) {
        for (int c = 0, rest = i; c < nu; ++c, rest /= authority_grid) {
            const auto ci = static_cast<std::size_t>(c);
            u[ci] = lo[ci] + (hi[ci] - lo[ci]) * (rest % authority_grid) / (authority_grid - 1.0);
        }
        h_max = std::max(h_max, m.hamiltonian(x, u, lambda, 0.0));
    }
    return h_max - h_min;
}

switch_point least_authority(const model& m, const std::vector<ps_phase_result>& segments, double around,
                             double half_width)
{
    const int nx = m.nx();
    std::vector<double> ts, as;
    std::vector<double> x(static_cast<std::size_t>(nx)), lambda(x.size());
    for (const auto& seg : segments) {
        const Eigen::Index n = seg.time.size();
        const double a = std::max(seg.time(0), around - half_width), b = std::min(seg.time(n - 1), around + half_width);
        if (!(b > a)) continue;
        if (seg.costates.rows() != n || seg.costates.cols() != nx)
            throw_input_error("least authority time", "a segment without costates", "states and costates per node");
        const int samples = std::max(8, static_cast<int>(std::ceil(switch_samples * (b - a) / (2.0 * half_width))));
        const Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(samples + 1, a, b);
        const Eigen::MatrixXd at = states_and_costates(seg).evaluate_many(times);
        for (int i = 0; i <= samples; ++i) {
            for (int j = 0; j < nx; ++j) {
                x[static_cast<std::size_t>(j)] = at(i, j);
                lambda[static_cast<std::size_t>(j)] = at(i, nx + j);
            }
            ts.push_back(times(i));
            as.push_back(control_authority(m, x, lambda));
        }
    }
    if (ts.empty()) return {around, 0.0};
    const auto k = static_cast<std::size_t>(std::min_element(as.begin(), as.end()) - as.begin());
    // NOTE: near a primer null lambda_v(t) is close to linear, so the authority
    // A ~ |lambda_v| beta / r^2 obeys A^2 = s^2 ((t - t*)^2 + tau^2): a parabola in t
    // whose vertex is the switch and whose value there over s^2 is tau^2. Fitted by
    // least squares over the samples within @p reach of @p centre (centred there for
    // conditioning); false when fewer than 5 samples or no minimum.
    struct fit_result {
        double vertex = 0.0, tau2 = 0.0;
    };
    const auto fit = [&](double centre, double reach) -> std::optional<fit_result> {
        std::vector<std::size_t> in;
        for (std::size_t i = 0; i < ts.size(); ++i)
            if (std::abs(ts[i] - centre) <= reach) in.push_back(i);
        if (in.size() < 5) return std::nullopt;
        Eigen::MatrixXd design(static_cast<Eigen::Index>(in.size()), 3);
        Eigen::VectorXd rhs(design.rows());
        for (Eigen::Index r = 0; r < design.rows(); ++r) {
            const std::size_t i = in[static_cast<std::size_t>(r)];
            const double d = ts[i] - centre;
            design.row(r) << d * d, d, 1.0;
            rhs(r) = as[i] * as[i];
        }
        const Eigen::Vector3d c = design.colPivHouseholderQr().solve(rhs);
        if (!(c(0) > 0.0)) return std::nullopt;
        return fit_result{centre - c(1) / (2.0 * c(0)), (c(2) - c(1) * c(1) / (4.0 * c(0))) / c(0)};
    };
    // NOTE: the parabola holds only while lambda_v is close to linear, within a few tau
    // of t*: over the whole window its curvature biases the fit. Measured on the
    // committed cycler's outbound switch (tau ~ 1e-3 TU in a +-0.08 TU window): the
    // whole-window vertex sat 2.1e-3 TU after the primer's closest approach (2e-5,
    // against 4.7e-4 at the vertex), between the last two nodes of the segment, and
    // the knot converged there. So the fit starts from the smallest sample within
    // local_fit_samples intervals, and is repeated around each vertex within
    // local_fit_widths tau (local_fit_samples intervals at least) until the vertex
    // moves by less than a thousandth of a sample interval.
    const double spacing = 2.0 * half_width / switch_samples;
    double centre = ts[k], reach = local_fit_samples * spacing;
    std::optional<fit_result> best;
    for (int pass = 0; pass < local_fit_passes; ++pass) {
        const auto local = fit(centre, reach);
        if (!local || !(std::abs(local->vertex - ts[k]) <= half_width)) break;
        best = local;
        const double tau = local->tau2 > 0.0 ? std::sqrt(local->tau2) : 0.0;
        const double next_reach = std::max(local_fit_widths * tau, local_fit_samples * spacing);
        const bool settled = std::abs(local->vertex - centre) < 1e-3 * spacing && next_reach <= reach;
        centre = local->vertex;
        reach = next_reach;
        if (settled) break;
    }
    if (!best) return {ts[k], 0.0};
    return {best->vertex, best->tau2 > 0.0 ? std::sqrt(best->tau2) : 0.0};
}

std::vector<double> steering_switch_knots(const model& m, const ps_phase_result& phase, int count, bool periodic)
{
    if (count < 0) throw_input_error("switch knots", std::to_string(count), "0 or more per phase");
    const Eigen::Index n = phase.time.size();
    const int nx = m.nx(), nu = m.nu();
    if (n < 3 || phase.states.rows() != n || phase.costates.rows() != n || phase.states.cols() != nx ||
        phase.costates.cols() != nx)
        throw_input_error("steering switch knots", fmt::format("a phase of {} nodes, {} x {} costates", n,
                                                               phase.costates.rows(), phase.costates.cols()),
                          fmt::format("3 or more nodes with {} states and costates each", nx));
    std::vector<double> knots;
    if (count == 0) return knots;
    const double t0 = phase.time(0), tf = phase.time(n - 1);
    const Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(switch_samples + 1, t0, tf);
    const Eigen::MatrixXd at = states_and_costates(phase).evaluate_many(times);
    std::vector<double> lo(static_cast<std::size_t>(nu)), hi(lo.size()), x(static_cast<std::size_t>(nx)),
        lambda(x.size()), u(lo.size());
    m.control_bounds(lo, hi);
    Eigen::MatrixXd steering(switch_samples + 1, nu);
    for (int i = 0; i <= switch_samples; ++i) {
        for (int j = 0; j < nx; ++j) {
            x[static_cast<std::size_t>(j)] = at(i, j);
            lambda[static_cast<std::size_t>(j)] = at(i, nx + j);
        }
        m.optimal_control(x, lambda, u);
        for (int c = 0; c < nu; ++c) {
            const auto ci = static_cast<std::size_t>(c);
            steering(i, c) = periodic && i > 0 ? nearest_branch(u[ci], steering(i - 1, c), lo[ci], hi[ci]) : u[ci];
        }
    }
    // Turn per sample interval (uniform in time, so proportional to the rate).
    std::vector<double> turn(static_cast<std::size_t>(switch_samples));
    for (int i = 0; i < switch_samples; ++i) turn[static_cast<std::size_t>(i)] = (steering.row(i + 1) - steering.row(i)).norm();
    const auto gap = static_cast<int>(std::ceil(switch_knot_separation * switch_samples));
    std::vector<bool> blocked(turn.size(), false);
    for (int i = 0; i < switch_samples; ++i) blocked[static_cast<std::size_t>(i)] = i < gap || i >= switch_samples - gap;
    while (static_cast<int>(knots.size()) < count) {
        int best = -1;
        for (int i = 0; i < switch_samples; ++i) {
            const auto k = static_cast<std::size_t>(i);
            // A local maximum of the rate, not a flank of a blocked one.
            const bool peak = i > 0 && i + 1 < switch_samples && turn[k] >= turn[k - 1] && turn[k] >= turn[k + 1];
            if (!blocked[k] && peak && (best < 0 || turn[k] > turn[static_cast<std::size_t>(best)])) best = i;
        }
        if (best < 0 || !(turn[static_cast<std::size_t>(best)] > 0.0)) break;
        knots.push_back(0.5 * (times(best) + times(best + 1)));
        for (int i = std::max(0, best - gap); i < std::min(switch_samples, best + gap + 1); ++i)
            blocked[static_cast<std::size_t>(i)] = true;
    }
    std::sort(knots.begin(), knots.end());
    return knots;
}

std::vector<double> wrap_crossings(const model& m, const std::vector<ps_phase_result>& segments, double from,
                                   double to)
{
    std::vector<double> out;
    if (segments.empty() || !(to > from)) return out;
    const int nu = m.nu();
    std::vector<double> lo(static_cast<std::size_t>(nu)), hi(lo.size()), ua(lo.size()), ub(lo.size()),
        um(lo.size());
    m.control_bounds(lo, hi);
    steering_along law(m, segments);
    const double step = (to - from) / switch_samples;
    law.control(from, ua);
    for (int i = 1; i <= switch_samples; ++i) {
        const double tb = i == switch_samples ? to : from + i * step, ta = from + (i - 1) * step;
        law.control(tb, ub);
        for (int c = 0; c < nu; ++c) {
            const auto ci = static_cast<std::size_t>(c);
            // u* on the branch of the last sample: outside [lo, hi] when a bound was crossed.
            const double next = nearest_branch(ub[ci], ua[ci], lo[ci], hi[ci]);
            if (next <= hi[ci] && next >= lo[ci]) continue;
            const bool upward = next > hi[ci];
            double left = ta, right = tb, reference = ua[ci];
            for (int k = 0; k < wrap_bisection_steps && right - left > 0.0; ++k) {
                const double mid = 0.5 * (left + right);
                if (!(mid > left && mid < right)) break;
                law.control(mid, um);
                const double v = nearest_branch(um[ci], reference, lo[ci], hi[ci]);
                if (upward ? v <= hi[ci] : v >= lo[ci]) {
                    left = mid;
                    reference = v;
                } else {
                    right = mid;
                }
            }
            out.push_back(0.5 * (left + right));
        }
        ua = ub;
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<double> authority_fractions(const model& m, const std::vector<ps_phase_result>& segments,
                                        const std::vector<double>& times)
{
    std::vector<double> out(times.size(), 0.0);
    if (segments.empty()) return out;
    steering_along law(m, segments);
    const double t0 = segments.front().time(0), tf = segments.back().time(segments.back().time.size() - 1);
    double largest = 0.0;
    for (int i = 0; i <= switch_samples; ++i) largest = std::max(largest, law.authority(t0 + (tf - t0) * i / switch_samples));
    if (largest > 0.0)
        for (std::size_t i = 0; i < times.size(); ++i) out[i] = law.authority(times[i]) / largest;
    return out;
}

} // namespace ocpaudit::optimizer
