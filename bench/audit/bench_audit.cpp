// Whole audit of a single-phase file: every integrator, every check, as
// `ocpaudit check` runs it, minus the file read. Goal (issue 2): under 1 ms of
// compute for a 40-node planar sail solution. The baseline in the same run is
// the same audit restricted to the reference integrator.

#include "ocpaudit/testing/extremal.hpp"

#include "ocpaudit/audit/audit.hpp"
#include "ocpaudit/checks/audit.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/reports/renderers.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace ocpaudit;

void run(benchmark::State& state, audit_settings settings)
{
    const solution sol = testing::flyby_extremal(static_cast<int>(state.range(0)));
    const auto m = make_model(sol.model, sol.parameters);
    long rhs = 0;
    std::size_t propagations = 0;
    for (auto _ : state) {
        const audit_report r = run_audit(sol, *m, settings);
        benchmark::DoNotOptimize(r.verdict);
        rhs = 0;
        for (const auto& p : r.propagations) rhs += p.stats.rhs_calls;
        propagations = r.propagations.size();
    }
    // NOTE: the adjoint propagation is not in r.propagations (nor in rhs_calls).
    state.counters["rhs_calls"] = static_cast<double>(rhs);
    state.counters["propagations"] = static_cast<double>(propagations);
}

void whole_audit(benchmark::State& state) { run(state, default_audit_settings()); }

void reference_integrator_only(benchmark::State& state)
{
    audit_settings s = default_audit_settings();
    s.integrators.resize(1);
    s.compared_interpolants = {};
    run(state, s);
}

/// The pipeline as `ocpaudit check FILE --json OUT` runs it, minus the file read
/// and the writes: audit() (run_audit, no mission audit for one phase, no case)
/// and both renderers of its document.
void pipeline_and_reports(benchmark::State& state)
{
    const solution sol = testing::flyby_extremal(static_cast<int>(state.range(0)));
    const auto m = make_model(sol.model, sol.parameters);
    const audit_settings settings = default_audit_settings();
    std::size_t bytes = 0;
    for (auto _ : state) {
        const audit_document doc = audit(sol, *m, nullptr, settings);
        const std::string text = render("text", doc), json = render("json", doc);
        benchmark::DoNotOptimize(doc.verdict);
        bytes = text.size() + json.size();
    }
    state.counters["report_bytes"] = static_cast<double>(bytes);
}

BENCHMARK(whole_audit)->Arg(16)->Arg(40)->Unit(benchmark::kMicrosecond);
BENCHMARK(reference_integrator_only)->Arg(16)->Arg(40)->Unit(benchmark::kMicrosecond);
BENCHMARK(pipeline_and_reports)->Arg(16)->Arg(40)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
