#include "check_helpers.hpp"
#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

namespace ocpaudit {

using namespace detail;

check_result check_control_bounds(const solution& sol, const model& m, interpolant_kind kind, int samples,
                                  double threshold, interpolant_cache& cache)
{
    const char* name = "control_bounds";
    const char* unit = "rad beyond bound";
    const int nx = m.nx(), nu = m.nu();
    std::vector<double> lower(nu), upper(nu), uu(nu), xx(nx);
    m.control_bounds(lower, upper);
    auto excess = [&](std::span<const double> c) {
        double e = -std::numeric_limits<double>::infinity();
        for (int k = 0; k < nu; ++k) e = std::max({e, c[k] - upper[k], lower[k] - c[k]});
        return e;
    };
    double worst = -std::numeric_limits<double>::infinity();
    std::string where;
    row_buffer ub;
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        for (Eigen::Index i = 0; i < ph.nodes(); ++i) {
            const double e = excess(ub.of(ph.controls, i, nu));
            if (e > worst || std::isnan(e)) {
                worst = e;
                where = fmt::format("phase {}, node {} (file control)", p, i);
            }
        }
        // Between nodes: the reconstruction the propagation uses; the steering
        // law needs a state there, taken from the polynomials of the node states
        // (per mesh interval where the phase has one).
        const control_interpolant& controls = cache.get(ph, kind);
        // NOTE: only the steering law reads a state here, and only a model whose law
        // reads one needs it; otherwise the state is NaN, so that a model that reads
        // it after all gets NaN controls (a failing excess), never a silent pass.
        const bool law_reads_state = kind == interpolant_kind::steering && m.capabilities().control_law_reads_state;
        std::optional<phase_polynomial> states;
        if (law_reads_state) states.emplace(ph, ph.states);
        std::fill(xx.begin(), xx.end(), std::numeric_limits<double>::quiet_NaN());
        const Eigen::Index n = ph.nodes();
        Eigen::VectorXd t(samples * (n - 1));
        for (Eigen::Index i = 0; i + 1 < n; ++i)
            for (int s = 0; s < samples; ++s)
                t(i * samples + s) = ph.time(i) + (ph.time(i + 1) - ph.time(i)) * (s + 1.0) / (samples + 1.0);
        // NOTE: one sample at a time, not evaluate_many: its weight matrix is
        // samples (n - 1) x n, 3.2 GB for a 5000-node phase at 16 samples.
        for (Eigen::Index j = 0; j < t.size(); ++j) {
            if (states) states->evaluate(t(j), xx);
            controls.evaluate(t(j), xx, uu);
            const double e = excess(uu);
            if (e > worst || std::isnan(e)) {
                worst = e;
                where = fmt::format("phase {}, between nodes {} and {} at t = {:.6g} ({})", p, j / samples,
                                    j / samples + 1, t(j), to_string(kind));
            }
        }
    }
    const double value = std::max(worst, 0.0);
    return {name, judge_at_most(value, threshold), value, threshold, unit, where,
            fmt::format("at every node and {} points inside each node interval", samples)};
}

/// The registry entry (check_registry.cpp: CHECK(control_bounds)).
check_definition control_bounds_check()
{
    return node_check(
        "control_bounds", "rad beyond bound",
        "largest excess over the model's control bounds at the nodes and at --samples points per interval",
        member_threshold("control_bounds", &audit_thresholds::control_bounds, "rad",
                         "NLP solvers meet bounds to their constraint tolerance (~1e-8)"),
        [](const node_check_context& c) {
            return check_control_bounds(c.sol, c.m, c.interpolant, c.settings.samples_per_interval,
                                        c.settings.thresholds.control_bounds, c.controls);
        });
}

} // namespace ocpaudit
