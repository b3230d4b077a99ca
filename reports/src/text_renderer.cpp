// The "text" format: the report a person reads, from the document alone.

#include "ocpaudit/reports/renderers.hpp"

#include "ocpaudit/core/units.hpp"

#include <Eigen/Core>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <string>

namespace ocpaudit {

namespace {

using buffer = std::back_insert_iterator<std::string>;

std::string figure(double v) { return std::isnan(v) ? "-" : fmt::format("{:.3e}", v); }

std::string upper(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
    return s;
}

/// max |v_i|, as Eigen's cwiseAbs().maxCoeff() gives it (NaN handling included).
double max_abs(const std::vector<double>& v)
{
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())).cwiseAbs().maxCoeff();
}

void write_header(buffer out, const audit_document& doc)
{
    fmt::format_to(out, "ocpaudit {}: {}\n", doc.provenance.ocpaudit_version, doc.provenance.input_file);
    if (!doc.provenance.case_file.empty()) fmt::format_to(out, "case {}\n", doc.provenance.case_file);
    if (!doc.solution) return;
    const solution_summary& sol = *doc.solution;
    std::string params;
    for (const auto& [k, v] : sol.parameters) params += fmt::format("{}{} = {}", params.empty() ? "" : ", ", k, v);
    fmt::format_to(out, "model {} ({}), cost {}, {} phase(s)", sol.model, params, sol.cost, sol.phases.size());
    if (!sol.producer.empty()) fmt::format_to(out, ", producer \"{}\"", sol.producer);
    fmt::format_to(out, "\n");
    if (!sol.static_parameters.empty()) {
        std::string statics;
        for (const auto& [k, v] : sol.static_parameters)
            statics += fmt::format("{}{} = {:.10g}", statics.empty() ? "" : ", ", k, v);
        fmt::format_to(out, "static parameters: {}\n", statics);
    }
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        fmt::format_to(out, "phase {}{}: {} nodes, t = {:.6g} .. {:.6g} TU ({:.4f} years, {:.2f} days), costates: {}\n",
                       p, ph.name.empty() ? "" : " (" + ph.name + ")", ph.nodes, ph.t0, ph.tf,
                       units::tu_to_years(ph.tf - ph.t0), (ph.tf - ph.t0) * units::tu_days(),
                       ph.costates_source == "reconstructed" ? "reconstructed (--reconstruct-costates)"
                       : ph.costates                         ? "yes"
                                                             : "no");
        if (!ph.representation.empty()) fmt::format_to(out, "  interpolated as {}\n", ph.representation);
    }
}

void write_checks(buffer out, const audit_document& doc)
{
    fmt::format_to(out, "\nChecks\n  {:<28} {:<13} {:>11} {:>11}  {}\n", "check", "status", "value", "threshold", "where");
    for (const auto& c : doc.checks) {
        fmt::format_to(out, "  {:<28} {:<13} {:>11} {:>11}  {}\n", c.name, to_string(c.status), figure(c.value),
                       figure(c.threshold), c.where);
        std::string note = c.unit.empty() ? "" : "[" + c.unit + "]";
        if (!c.detail.empty()) note += (note.empty() ? "" : " ") + c.detail;
        if (!note.empty()) fmt::format_to(out, "  {:<28} {}\n", "", note);
    }
}

void write_mse_table(buffer out, const audit_document& doc)
{
    int last_phase = -1;
    for (const auto& r : doc.propagations) {
        if (r.phase != last_phase) {
            last_phase = r.phase;
            fmt::format_to(out, "\nMean-square error, propagated versus node states (thesis Table 8 form), phase {}\n",
                           r.phase);
            fmt::format_to(out, "  {:<34}", "integrator/interpolant");
            for (const auto& n : doc.state_names) fmt::format_to(out, " {:>11}", n);
            fmt::format_to(out, " {:>8} {:>9}  {}\n", "steps", "rhs", "max error (node)");
        }
        fmt::format_to(out, "  {:<34}", fmt::format("{}/{}", r.integrator, r.interpolant));
        for (double e : r.mean_square_error) fmt::format_to(out, " {:>11}", figure(e));
        fmt::format_to(out, " {:>8} {:>9}  ", r.steps, r.rhs_calls);
        if (!r.success) {
            fmt::format_to(out, "failed: {}\n", r.message);
            continue;
        }
        // NOTE: Eigen's maxCoeff, so the state named is the one it always named (first of equals).
        Eigen::Index s = 0;
        const double e = Eigen::Map<const Eigen::VectorXd>(r.max_error.data(), static_cast<Eigen::Index>(r.max_error.size()))
                             .maxCoeff(&s);
        const auto si = static_cast<std::size_t>(s);
        fmt::format_to(out, "{} {} ({})\n", figure(e), doc.state_names.at(si), r.max_error_node.at(si));
    }
    fmt::format_to(out, "  (units: DU, rad, DU/TU; 1 DU = {:.6g} km, 1 DU/TU = {:.4f} km/s)\n", units::du_km,
                   units::vu_km_s());
}

std::string opt_figure(const std::optional<double>& v) { return v ? fmt::format("{:.4g}", *v) : "-"; }

void write_mission(buffer out, const mission_section& mission)
{
    if (!mission.encounters.empty()) {
        fmt::format_to(out, "\nEncounters (thesis Table 5 form)\n  {:>4} {:<8} {:>12} {:>14} {:>10} {:>14}  {}\n",
                       "knot", "body", "V_inf km/s", "r_p (radii)", "turn deg", "time (months)", "note");
        for (const auto& e : mission.encounters)
            fmt::format_to(out, "  {:>4} {:<8} {:>12.4f} {:>14.4f} {:>10.3f} {:>14.3f}  {}\n", e.knot, e.body,
                           e.vinf_km_s, e.periapsis_body_radii, e.turn_angle_deg, e.time_to_body_months, e.detail);
    }
    for (const auto& c : mission.chained) {
        fmt::format_to(out, "\nChained propagation, jumps by {}: one initial state through every knot\n", c.mode);
        if (!c.applicable) {
            fmt::format_to(out, "  not applicable: {}\n", c.message);
            continue;
        }
        if (!c.message.empty()) fmt::format_to(out, "  failed: {}\n", c.message);
        fmt::format_to(out, "  {:>4} {:<8} {:>11} {:>11} {:>9} {:>12} {:>12} {:>9}  {}\n", "knot", "body", "miss DU",
                       "miss km", "radii", "closest t", "closest km", "radii", "rule");
        for (std::size_t k = 0; k < c.misses.size(); ++k) {
            const auto& m = c.misses[k];
            const std::string rule = k < c.knots.size() ? c.knots[k].rule : "";
            if (!m.success) {
                fmt::format_to(out, "  {:>4} {:<8} failed: {}\n", m.knot, m.body, m.message);
                continue;
            }
            fmt::format_to(out, "  {:>4} {:<8} {:>11} {:>11.4g} {:>9} {:>12.6f} {:>12.4g} {:>9}  {}\n", m.knot, m.body,
                           figure(m.distance_du), m.distance_km, opt_figure(m.distance_body_radii),
                           m.closest_approach_time, m.closest_approach_km, opt_figure(m.closest_approach_body_radii),
                           rule);
        }
        fmt::format_to(out, "  final drift: max |propagated - node| at the last node = {}\n", figure(c.final_error));
    }
    if (!mission.cyclic.empty()) {
        fmt::format_to(out,
                       "\nCyclic errors of the chained propagation (thesis Table 6 form)\n  {:<3} {:<5} {:>14} {:>14} "
                       "{:>14} {:>12} {:>9}\n",
                       "", "unit", "initial", "final (file)", "final (prop.)", "error", "% error");
        for (const auto& r : mission.cyclic)
            fmt::format_to(out, "  {:<3} {:<5} {:>14.8g} {:>14.8g} {:>14.8g} {:>12.4e} {:>9}\n", r.name, r.unit,
                           r.initial, r.final_solution, r.final_propagated, r.error,
                           std::isnan(r.percent) ? "-" : fmt::format("{:.4f}", r.percent));
    }
    if (mission.attribution && mission.attribution->success) {
        const auto& a = *mission.attribution;
        fmt::format_to(out, "\nAttribution of the chained final miss (state-transition matrices, first order)\n");
        fmt::format_to(out, "  actual |miss|_inf {}   predicted {}\n", figure(max_abs(a.actual)),
                       figure(max_abs(a.predicted)));
        for (std::size_t k = 0; k < a.phase_contributions.size(); ++k)
            fmt::format_to(out, "  phase {} own error        {}\n", k, figure(max_abs(a.phase_contributions[k])));
        for (std::size_t k = 0; k < a.knot_contributions.size(); ++k)
            fmt::format_to(out, "  knot {} jump error        {}\n", k, figure(max_abs(a.knot_contributions[k])));
    } else if (mission.attribution) {
        fmt::format_to(out, "\nAttribution of the chained final miss: not available: {}\n", mission.attribution->message);
    }
}

} // namespace

std::string render_text(const audit_document& doc)
{
    std::string text;
    const buffer out(text);
    write_header(out, doc);
    if (doc.error) {
        fmt::format_to(out, "\nError: {}\n\nVerdict: ERROR\n", *doc.error);
        return text;
    }
    write_checks(out, doc);
    write_mse_table(out, doc);
    if (doc.mission) write_mission(out, *doc.mission);
    fmt::format_to(out, "\nVerdict: {}\n", upper(doc.verdict_name()));
    return text;
}

} // namespace ocpaudit
