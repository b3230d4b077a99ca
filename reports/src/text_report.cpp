#include "ocpaudit/reports/text_report.hpp"

#include "ocpaudit/core/units.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cctype>
#include <string>

namespace ocpaudit {

namespace {

std::string figure(double v) { return std::isnan(v) ? "-" : fmt::format("{:.3e}", v); }

std::string upper(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
    return s;
}

void write_header(std::ostream& out, const report_context& ctx)
{
    fmt::print(out, "ocpaudit {}: {}\n", ctx.version, ctx.input_file);
    if (!ctx.case_file.empty()) fmt::print(out, "case {}\n", ctx.case_file);
    if (!ctx.sol) return;
    const solution& sol = *ctx.sol;
    std::string params;
    for (const auto& [k, v] : sol.parameters) params += fmt::format("{}{} = {}", params.empty() ? "" : ", ", k, v);
    fmt::print(out, "model {} ({}), cost {}, {} phase(s)", sol.model, params, to_string(sol.cost), sol.phases.size());
    if (!sol.producer.empty()) fmt::print(out, ", producer \"{}\"", sol.producer);
    fmt::print(out, "\n");
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        fmt::print(out, "phase {}{}: {} nodes, t = {:.6g} .. {:.6g} TU ({:.4f} years, {:.2f} days), costates: {}\n", p,
                   ph.name.empty() ? "" : " (" + ph.name + ")", ph.nodes(), ph.t0(), ph.tf(),
                   units::tu_to_years(ph.tf() - ph.t0()), (ph.tf() - ph.t0()) * units::tu_days(),
                   ph.costates ? "yes" : "no");
    }
}

void write_checks(std::ostream& out, const audit_report& report)
{
    fmt::print(out, "\nChecks\n  {:<28} {:<13} {:>11} {:>11}  {}\n", "check", "status", "value", "threshold", "where");
    for (const auto& c : report.checks) {
        fmt::print(out, "  {:<28} {:<13} {:>11} {:>11}  {}\n", c.name, to_string(c.status), figure(c.value),
                   figure(c.threshold), c.where);
        std::string note = c.unit.empty() ? "" : "[" + c.unit + "]";
        if (!c.detail.empty()) note += (note.empty() ? "" : " ") + c.detail;
        if (!note.empty()) fmt::print(out, "  {:<28} {}\n", "", note);
    }
}

void write_mse_table(std::ostream& out, const audit_report& report)
{
    int last_phase = -1;
    for (const auto& r : report.propagations) {
        if (r.phase != last_phase) {
            last_phase = r.phase;
            fmt::print(out, "\nMean-square error, propagated versus node states (thesis Table 8 form), phase {}\n",
                       r.phase);
            fmt::print(out, "  {:<34}", "integrator/interpolant");
            for (const auto& n : report.state_names) fmt::print(out, " {:>11}", n);
            fmt::print(out, " {:>8} {:>9}  {}\n", "steps", "rhs", "max error (node)");
        }
        fmt::print(out, "  {:<34}", fmt::format("{}/{}", to_string(r.integrator.kind), to_string(r.interpolant)));
        for (Eigen::Index j = 0; j < r.mean_square_error.size(); ++j) fmt::print(out, " {:>11}", figure(r.mean_square_error(j)));
        fmt::print(out, " {:>8} {:>9}  ", r.stats.steps, r.stats.rhs_calls);
        if (!r.success) {
            fmt::print(out, "failed: {}\n", r.message);
            continue;
        }
        Eigen::Index s = 0;
        const double e = r.max_error.maxCoeff(&s);
        fmt::print(out, "{} {} ({})\n", figure(e), report.state_names.at(static_cast<std::size_t>(s)), r.max_error_node(s));
    }
    const double km = units::du_km;
    fmt::print(out, "  (units: DU, rad, DU/TU; 1 DU = {:.6g} km, 1 DU/TU = {:.4f} km/s)\n", km, units::vu_km_s());
}

std::string opt_figure(const std::optional<double>& v) { return v ? fmt::format("{:.4g}", *v) : "-"; }

void write_mission(std::ostream& out, const mission_audit& mission)
{
    if (!mission.encounters.empty()) {
        fmt::print(out, "\nEncounters (thesis Table 5 form)\n  {:>4} {:<8} {:>12} {:>14} {:>10} {:>14}  {}\n", "knot",
                   "body", "V_inf km/s", "r_p (radii)", "turn deg", "time (months)", "note");
        for (const auto& e : mission.encounters)
            fmt::print(out, "  {:>4} {:<8} {:>12.4f} {:>14.4f} {:>10.3f} {:>14.3f}  {}\n", e.knot, e.body, e.vinf_km_s,
                       e.periapsis_body_radii, e.turn_angle_deg, e.time_to_body_months, e.detail);
    }
    for (const auto& c : mission.chained) {
        fmt::print(out, "\nChained propagation, jumps by {}: one initial state through every knot\n", to_string(c.mode));
        if (!c.applicable) {
            fmt::print(out, "  not applicable: {}\n", c.message);
            continue;
        }
        if (!c.message.empty()) fmt::print(out, "  failed: {}\n", c.message);
        fmt::print(out, "  {:>4} {:<8} {:>11} {:>11} {:>9} {:>12} {:>12} {:>9}  {}\n", "knot", "body", "miss DU",
                   "miss km", "radii", "closest t", "closest km", "radii", "rule");
        for (std::size_t k = 0; k < c.misses.size(); ++k) {
            const auto& m = c.misses[k];
            const std::string rule = k < c.result.knots.size() ? c.result.knots[k].rule : "";
            if (!m.success) {
                fmt::print(out, "  {:>4} {:<8} failed: {}\n", m.knot, m.body, m.message);
                continue;
            }
            fmt::print(out, "  {:>4} {:<8} {:>11} {:>11.4g} {:>9} {:>12.6f} {:>12.4g} {:>9}  {}\n", m.knot, m.body,
                       figure(m.distance_du), m.distance_km, opt_figure(m.distance_body_radii), m.closest_approach_time,
                       m.closest_approach_km, opt_figure(m.closest_approach_body_radii), rule);
        }
        fmt::print(out, "  final drift: max |propagated - node| at the last node = {}\n", figure(c.final_error));
    }
    if (!mission.cyclic.empty()) {
        fmt::print(out, "\nCyclic errors of the chained propagation (thesis Table 6 form)\n  {:<3} {:<5} {:>14} {:>14} {:>14} {:>12} {:>9}\n",
                   "", "unit", "initial", "final (file)", "final (prop.)", "error", "% error");
        for (const auto& r : mission.cyclic)
            fmt::print(out, "  {:<3} {:<5} {:>14.8g} {:>14.8g} {:>14.8g} {:>12.4e} {:>9}\n", r.name, r.unit, r.initial,
                       r.final_solution, r.final_propagated, r.error,
                       std::isnan(r.percent) ? "-" : fmt::format("{:.4f}", r.percent));
    }
    if (mission.attribution && mission.attribution->success) {
        const auto& a = *mission.attribution;
        fmt::print(out, "\nAttribution of the chained final miss (state-transition matrices, first order)\n");
        fmt::print(out, "  actual |miss|_inf {}   predicted {}\n", figure(a.actual.cwiseAbs().maxCoeff()),
                   figure(a.predicted.cwiseAbs().maxCoeff()));
        for (std::size_t k = 0; k < a.phase_contributions.size(); ++k)
            fmt::print(out, "  phase {} own error        {}\n", k, figure(a.phase_contributions[k].cwiseAbs().maxCoeff()));
        for (std::size_t k = 0; k < a.knot_contributions.size(); ++k)
            fmt::print(out, "  knot {} jump error        {}\n", k, figure(a.knot_contributions[k].cwiseAbs().maxCoeff()));
    } else if (mission.attribution) {
        fmt::print(out, "\nAttribution of the chained final miss: not available: {}\n", mission.attribution->message);
    }
}

} // namespace

void write_text_report(std::ostream& out, const audit_report& report, const report_context& context)
{
    write_header(out, context);
    write_checks(out, report);
    write_mse_table(out, report);
    if (context.mission) write_mission(out, *context.mission);
    fmt::print(out, "\nVerdict: {}\n", upper(to_string(report.verdict)));
}

} // namespace ocpaudit
