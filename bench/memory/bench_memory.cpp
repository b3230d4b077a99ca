// Memory of one audit (issue 21, item 5): the peak resident set of the
// sandboxed reader process and of the auditing process, for one file, each
// measured by the kernel (getrusage ru_maxrss) in a process that did nothing
// else. bench/memory/run_memory.sh runs it over 16 to 5000 nodes and 1 to 100
// phases and prints the table of README.md.
//
//   bench_memory measure FILE
//       one line: nodes phases reader_peak_kib audit_process_baseline_kib audit_process_peak_kib seconds verdict
//   bench_memory make-kepler OUT --phases P --nodes N
//       a P-phase circular Kepler orbit (sail2d-polar, beta = 0: exact node
//       states), N LGL nodes per phase, continuous knots, no costates.

#include "ocpaudit/audit/audit.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/importers/solution_reader.hpp"
#include "ocpaudit/importers/solution_writer.hpp"
#include "ocpaudit/reports/renderers.hpp"

#include <fmt/format.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>

namespace {

using namespace ocpaudit;

long rss_now_kib()
{
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    return -1;
}

long peak_kib(int who)
{
    rusage r{};
    getrusage(who, &r);
    return r.ru_maxrss;
}

int measure(const std::string& file)
{
    const long baseline = rss_now_kib();
    const auto start = std::chrono::steady_clock::now();
    const solution sol = read_solution(file);
    // NOTE: the reader is this process's only child, so the children's peak is its.
    const long reader = peak_kib(RUSAGE_CHILDREN);
    const auto m = make_model(sol.model, sol.parameters);
    const audit_document doc = audit(sol, *m, nullptr, default_audit_settings());
    const std::string json = render("json", doc);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    long nodes = 0;
    for (const auto& ph : sol.phases) nodes += ph.nodes();
    fmt::print("{} {} {} {} {} {:.3f} {}\n", nodes, sol.phases.size(), reader, baseline, peak_kib(RUSAGE_SELF),
               seconds, doc.verdict_name());
    return 0;
}

int make_kepler(const std::string& out, int phases, int nodes)
{
    // NOTE: radius 1 and a tenth of an orbit per phase; r = 1, theta = t, u = 0,
    // v = 1 solves the equations of motion exactly at beta = 0, mu = 1.
    const double span = 2.0 * std::numbers::pi / 10.0;
    solution sol;
    sol.model = sail2d_polar::model_id;
    sol.cost = cost_kind::mayer;
    sol.producer = "bench_memory make-kepler";
    sol.parameters = {{"beta", 0.0}, {"mu", 1.0}};
    for (int p = 0; p < phases; ++p) {
        phase ph;
        ph.time = lgl_times(nodes, p * span, (p + 1) * span);
        ph.states.resize(nodes, 4);
        for (int i = 0; i < nodes; ++i) ph.states.row(i) << 1.0, ph.time(i), 0.0, 1.0;
        ph.controls = Eigen::MatrixXd::Constant(nodes, 1, 0.3);
        sol.phases.push_back(std::move(ph));
        if (p > 0) sol.knots.push_back({});
    }
    write_solution(out, sol);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    const std::string usage =
        "usage: bench_memory measure FILE | bench_memory make-kepler OUT --phases P --nodes N\n";
    try {
        if (argc == 3 && std::string(argv[1]) == "measure") return measure(argv[2]);
        if (argc == 7 && std::string(argv[1]) == "make-kepler" && std::string(argv[3]) == "--phases"
            && std::string(argv[5]) == "--nodes")
            return make_kepler(argv[2], std::stoi(argv[4]), std::stoi(argv[6]));
    } catch (const std::exception& e) {
        std::cerr << "bench_memory: " << e.what() << '\n';
        return 2;
    }
    std::cerr << usage;
    return 2;
}
