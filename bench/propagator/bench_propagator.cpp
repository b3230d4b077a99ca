// Cost of control reconstruction in re-propagation: every integrator
// propagates the 40-node planar sail flyby phase (beta = 0.17) with the
// Lagrange and the steering interpolants, against a baseline measured in the
// same benchmark: the same integrator with a constant control.
// Times are thread CPU times. Counters: us = time per propagation; ratio = time / baseline time;
// per_rhs_ratio = the same per rhs call (the trajectories differ, so step counts do too); steps and
// rhs_calls.

#include "sail_flyby_phase.hpp"

#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/propagator/propagate.hpp"

#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <ctime>
#include <optional>
#include <string>

namespace {

using namespace ocpaudit;

/// Thread CPU time: the machine is shared, so wall time would also count the
/// other developers' jobs.
double cpu_seconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// alpha(t) = const: the cheapest control a propagation can have.
class constant_control final : public control_interpolant {
public:
    explicit constant_control(double alpha) : m_alpha(alpha) {}
    [[nodiscard]] interpolant_kind kind() const override { return interpolant_kind::linear; }
    void evaluate(double, std::span<const double>, std::span<double> u) const override { u[0] = m_alpha; }

private:
    double m_alpha;
};

// NOTE: the mean control of the flyby phase, so the baseline flies a similar arc.
constexpr double baseline_alpha = 0.3;
// NOTE: the baseline is timed for at least this long to average out noise on
// a shared 2-core machine.
constexpr double baseline_seconds = 0.2;

struct fixture {
    sail2d_polar model{0.17, 1.0};
    phase ph = ocpaudit::testing::make_sail_flyby_phase(model, 40);
};

/// NOTE: with OCPAUDIT_BENCH_PHASE_CSV set, the phase is also written there
/// (t, r, theta, u, v, alpha; %.17g), so that bench/propagator/bench_scipy.py
/// propagates the very same nodes.
void write_phase_csv(const phase& ph)
{
    const char* path = std::getenv("OCPAUDIT_BENCH_PHASE_CSV");
    if (path == nullptr || *path == '\0') return;
    std::ofstream out(path);
    out << "t,r,theta,u,v,alpha\n";
    for (Eigen::Index i = 0; i < ph.nodes(); ++i) {
        out << fmt::format("{:.17g}", ph.time(i));
        for (Eigen::Index k = 0; k < ph.states.cols(); ++k) out << fmt::format(",{:.17g}", ph.states(i, k));
        out << fmt::format(",{:.17g}\n", ph.controls(i, 0));
    }
}

/// NOTE: with OCPAUDIT_BENCH_PHASE_CSV set, each propagation's states at the
/// nodes are written beside it too (PATH.NAME.csv, NAME the benchmark's with
/// '/' as '_'; r, theta, u, v; %.17g), so that bench_scipy.py measures every
/// propagation's error against one reference solution of the same problem.
void write_propagated_csv(const std::string& name, const phase_propagation& p)
{
    const char* path = std::getenv("OCPAUDIT_BENCH_PHASE_CSV");
    if (path == nullptr || *path == '\0') return;
    std::string file_name = name;
    std::replace(file_name.begin(), file_name.end(), '/', '_');
    std::ofstream out(std::string(path) + "." + file_name + ".csv");
    out << "r,theta,u,v\n";
    for (Eigen::Index i = 0; i < p.states.rows(); ++i)
        for (Eigen::Index k = 0; k < p.states.cols(); ++k)
            out << fmt::format("{:.17g}{}", p.states(i, k), k + 1 < p.states.cols() ? "," : "\n");
}

const fixture& shared_fixture()
{
    static const fixture f = [] {
        fixture made;
        write_phase_csv(made.ph);
        return made;
    }();
    return f;
}

struct timing {
    double seconds_per_run;
    phase_propagation last;
};

timing time_runs(const model& m, const phase& ph, const control_interpolant& u, const integrator& integ, double min_seconds)
{
    long runs = 0;
    phase_propagation last;
    const double start = cpu_seconds();
    double elapsed = 0.0;
    do {
        last = propagate_states(m, ph, u, integ);
        benchmark::DoNotOptimize(last.states.data());
        ++runs;
        elapsed = cpu_seconds() - start;
    } while (elapsed < min_seconds);
    return {elapsed / static_cast<double>(runs), std::move(last)};
}

void bm_propagate(benchmark::State& state, integrator_kind ikind, std::optional<interpolant_kind> ukind,
                  const std::string& name)
{
    const fixture& f = shared_fixture();
    integrator_settings s;
    s.kind = ikind;
    const auto integ = make_integrator(s);
    const constant_control constant(baseline_alpha);
    std::unique_ptr<control_interpolant> interp;
    if (ukind) interp = make_control_interpolant(*ukind, f.ph, f.model);
    const control_interpolant& u = ukind ? static_cast<const control_interpolant&>(*interp) : constant;

    const timing base = time_runs(f.model, f.ph, constant, *integ, baseline_seconds);
    phase_propagation last;
    const double start = cpu_seconds();
    for (auto _ : state) {
        last = propagate_states(f.model, f.ph, u, *integ);
        benchmark::DoNotOptimize(last.states.data());
    }
    const double per_run = (cpu_seconds() - start) / static_cast<double>(state.iterations());
    if (!last.success || !base.last.success) state.SkipWithError(("propagation failed: " + last.message).c_str());
    state.counters["ratio"] = per_run / base.seconds_per_run;
    state.counters["per_rhs_ratio"] = (per_run / static_cast<double>(last.stats.rhs_calls))
                                      / (base.seconds_per_run / static_cast<double>(base.last.stats.rhs_calls));
    state.counters["steps"] = static_cast<double>(last.stats.steps);
    state.counters["rhs_calls"] = static_cast<double>(last.stats.rhs_calls);
    // NOTE: the largest deviation from the node states over every node and state
    // (the interpolated control is not the law's, so it measures the propagation
    // and the reconstruction together, as scipy's run in bench_scipy.py does).
    state.counters["max_error"] = (last.states - f.ph.states).cwiseAbs().maxCoeff();
    state.counters["base_us"] = base.seconds_per_run * 1e6;
    state.counters["us"] = per_run * 1e6;
    write_propagated_csv(name, last);
}

void bm_evaluate(benchmark::State& state, interpolant_kind ukind)
{
    const fixture& f = shared_fixture();
    const auto u = make_control_interpolant(ukind, f.ph, f.model);
    const std::array<double, 4> x{1.2, 0.5, 0.05, 0.9};
    std::array<double, 1> out{};
    double t = 0.0;
    const double dt = f.ph.tf() / 1000.0;
    for (auto _ : state) {
        u->evaluate(t, x, out);
        benchmark::DoNotOptimize(out[0]);
        t = t + dt > f.ph.tf() ? 0.0 : t + dt;
    }
}

int register_all()
{
    for (const integrator_kind ikind : all_integrator_kinds()) {
        const std::string name = std::string("propagate/") + to_string(ikind);
        benchmark::RegisterBenchmark((name + "/constant").c_str(), bm_propagate, ikind, std::nullopt,
                                     name + "/constant")
            ->Unit(benchmark::kMicrosecond);
        for (const interpolant_kind ukind : {interpolant_kind::lagrange, interpolant_kind::steering}) {
            const std::string full = name + "/" + to_string(ukind);
            benchmark::RegisterBenchmark(full.c_str(), bm_propagate, ikind, std::optional<interpolant_kind>(ukind),
                                         full)
                ->Unit(benchmark::kMicrosecond);
        }
    }
    for (const interpolant_kind ukind : all_interpolant_kinds())
        benchmark::RegisterBenchmark((std::string("evaluate/") + to_string(ukind)).c_str(), bm_evaluate, ukind);
    return 0;
}

const int registered = register_all();

} // namespace

BENCHMARK_MAIN();
