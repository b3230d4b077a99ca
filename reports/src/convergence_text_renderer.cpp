// The "text" convergence format: the problem, one line per file (N, tf, the
// final state, feasibility with its status, H spread, steering-law error,
// verdict), one line per series with both fits and their residuals and which
// fits better, the limit of tf and how it was obtained, the notes.

#include "ocpaudit/reports/convergence_study.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ocpaudit {

namespace {

std::string figure(double v, const char* format = "{:.4e}")
{
    return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : "-";
}

} // namespace

std::string render_convergence_text(const convergence_study& s)
{
    std::string out;
    auto to = std::back_inserter(out);
    fmt::format_to(to, "Convergence study: model {}, cost {}, {} phase(s){}\n\n", s.model, s.cost, s.phases,
                   s.case_file.empty() ? "" : ", case " + s.case_file);
    fmt::format_to(to, "  {:>6} {:>16}", "N", "tf (TU)");
    for (std::size_t i = 0; i < s.state_names.size(); ++i)
        fmt::format_to(to, " {:>18}", fmt::format("{}_f ({})", s.state_names[i], i < s.state_units.size() ? s.state_units[i] : ""));
    fmt::format_to(to, " {:>11} {:>6} {:>11} {:>11}  {:<12} {}\n", "feasibility", "", "H spread", "steer deg", "verdict", "file");
    for (const auto& p : s.points) {
        fmt::format_to(to, "  {:>6} {:>16}", p.nodes, figure(p.tf, "{:.12g}"));
        for (double x : p.final_state) fmt::format_to(to, " {:>18}", figure(x, "{:.12g}"));
        fmt::format_to(to, " {:>11} {:>6} {:>11} {:>11}  {:<12} {}\n", figure(p.feasibility), p.feasibility_status,
                       figure(p.hamiltonian_spread), figure(p.steering_law), p.verdict, p.input_file);
    }
    out += "\nObserved rates (least squares in log e; spectral: log e = c - k N; algebraic: log e = c - p log N; "
           "residual: RMS in log e)\n";
    for (const auto& r : s.series) {
        fmt::format_to(to, "  {} ({}):", r.quantity, r.unit);
        if (!r.spectral) {
            fmt::format_to(to, " {}\n", r.note);
            continue;
        }
        fmt::format_to(to, " spectral k = {:.6g} per node (residual {:.3g}); algebraic p = {:.6g} (residual {:.3g}); "
                           "better: {}; {}\n",
                       r.spectral->rate, r.spectral->rms_residual, r.algebraic->rate, r.algebraic->rms_residual,
                       r.better, r.note);
    }
    if (s.tf_limit.available)
        fmt::format_to(to, "\nLimit of tf: {:.12g} TU ({}); spectral {:.12g}, algebraic {:.12g}\n", s.tf_limit.value,
                       s.tf_limit.method, s.tf_limit.spectral, s.tf_limit.algebraic);
    else
        fmt::format_to(to, "\nLimit of tf: {}\n", s.tf_limit.method);
    for (const auto& n : s.notes) fmt::format_to(to, "Note: {}\n", n);
    return out;
}

} // namespace ocpaudit
