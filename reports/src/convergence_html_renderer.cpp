// The "html" convergence format: one self-contained page (html_page.hpp): the
// errors against N on a log axis (every series with positive values: points
// joined by lines, and each series' better fit, or the spectral one when
// undecided, evaluated at the same N, dashed), tf against N with its
// extrapolated limit as a rule, then the points, the rates and the limit as tables.

#include "html_page.hpp"
#include "markup_escape.hpp"
#include "ocpaudit/reports/convergence_study.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ocpaudit {

namespace {

using nlohmann::json;

std::string figure(double v, const char* format = "{:.4e}")
{
    return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : "-";
}

std::vector<detail::html_chart> charts_of(const convergence_study& s)
{
    std::vector<detail::html_chart> out;
    detail::html_chart errors{"errors", "Errors against N (log axis)",
                              "points and solid lines: each quantity per file; dashed: its fit (the better one, "
                              "spectral when undecided)"};
    json rows = json::array(), fits = json::array();
    for (const auto& r : s.series) {
        for (std::size_t i = 0; i < r.nodes.size(); ++i)
            rows.push_back({{"n", r.nodes[i]}, {"v", r.values[i]}, {"q", r.quantity}});
        if (!r.spectral) continue;
        const bool algebraic = r.better == "algebraic";
        const auto& f = algebraic ? *r.algebraic : *r.spectral;
        // NOTE: over the points the fit used (up to a floor, convergence_study.hpp).
        for (std::size_t i = 0; i < r.fitted && i < r.nodes.size(); ++i) {
            const double n = r.nodes[i];
            const double v = std::exp(f.log_constant - f.rate * (algebraic ? std::log(n) : n));
            if (std::isfinite(v) && v > 0.0) fits.push_back({{"n", n}, {"v", v}, {"q", r.quantity}});
        }
    }
    const json x{{"field", "n"}, {"type", "quantitative"}, {"title", "N (nodes)"}, {"scale", {{"zero", false}}}};
    const json y{{"field", "v"}, {"type", "quantitative"}, {"title", "error"}, {"scale", {{"type", "log"}}}};
    const json color{{"field", "q"}, {"type", "nominal"}, {"title", "quantity"}, {"legend", {{"labelLimit", 240}}}};
    json points = rows;
    errors.layer(std::move(rows), {{"type", "line"}, {"strokeWidth", 1.3}}, {{"x", x}, {"y", y}, {"color", color}});
    errors.layer(std::move(points), {{"type", "point"}, {"filled", true}, {"size", 50}},
                 {{"x", x}, {"y", y}, {"color", color},
                  {"tooltip", json::array({{{"field", "q"}, {"type", "nominal"}}, {{"field", "n"}, {"type", "quantitative"}},
                                           {{"field", "v"}, {"type", "quantitative"}, {"format", ".6e"}}})}});
    if (!fits.empty())
        errors.layer(std::move(fits), {{"type", "line"}, {"strokeDash", {5, 4}}, {"strokeWidth", 1}},
                     {{"x", x}, {"y", y}, {"color", color}});
    errors.extra = {{"width", 400}, {"height", 280}};
    out.push_back(std::move(errors));

    detail::html_chart tf{"tf", "Final time against N",
                          s.tf_limit.available ? fmt::format("red: the extrapolated limit {:.12g} TU", s.tf_limit.value)
                                               : std::string("no extrapolated limit")};
    json tfs = json::array();
    for (const auto& p : s.points)
        if (std::isfinite(p.tf)) tfs.push_back({{"n", p.nodes}, {"v", p.tf}, {"file", p.input_file}});
    const json ty{{"field", "v"}, {"type", "quantitative"}, {"title", "tf (TU)"}, {"scale", {{"zero", false}}}};
    json tf_points = tfs;
    tf.layer(std::move(tfs), {{"type", "line"}, {"color", "#333"}}, {{"x", x}, {"y", ty}});
    tf.layer(std::move(tf_points), {{"type", "point"}, {"filled", true}, {"size", 50}, {"color", "black"}},
             {{"x", x}, {"y", ty},
              {"tooltip", json::array({{{"field", "file"}, {"type", "nominal"}},
                                       {{"field", "v"}, {"type", "quantitative"}, {"format", ".12g"}}})}});
    if (s.tf_limit.available && std::isfinite(s.tf_limit.value))
        tf.layer(json::array({{{"v", s.tf_limit.value}}}), {{"type", "rule"}, {"color", "#c00"}},
                 {{"y", {{"field", "v"}, {"type", "quantitative"}}}});
    tf.extra = {{"width", 400}, {"height", 280}};
    out.push_back(std::move(tf));
    return out;
}

} // namespace

std::string render_convergence_html(const convergence_study& s)
{
    const auto charts = charts_of(s);
    std::string out = detail::html_page_begin(fmt::format("ocpaudit converge: {}, {} files", s.model, s.points.size()));
    auto to = std::back_inserter(out);
    fmt::format_to(to, "<header class=\"verdict pass\"><h1>ocpaudit converge: {} file(s)</h1><p>model {}, cost {}, {} "
                       "phase(s){}</p></header>\n",
                   s.points.size(), xml_escaped(s.model), xml_escaped(s.cost), s.phases,
                   s.case_file.empty() ? "" : ", case " + xml_escaped(s.case_file));
    out += detail::html_chart_grid(charts);
    out += "<h2>Files</h2><table><thead><tr><th>N</th><th>tf (TU)</th>";
    for (std::size_t i = 0; i < s.state_names.size(); ++i)
        fmt::format_to(to, "<th>{}_f ({})</th>", xml_escaped(s.state_names[i]),
                       i < s.state_units.size() ? xml_escaped(s.state_units[i]) : "");
    out += "<th>feasibility</th><th>H spread</th><th>steering deg</th><th>verdict</th><th>file</th></tr></thead><tbody>\n";
    for (const auto& p : s.points) {
        fmt::format_to(to, "<tr><td>{}</td><td>{}</td>", p.nodes, figure(p.tf, "{:.12g}"));
        for (double v : p.final_state) fmt::format_to(to, "<td>{}</td>", figure(v, "{:.12g}"));
        fmt::format_to(to, "<td>{} ({})</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", figure(p.feasibility),
                       xml_escaped(p.feasibility_status), figure(p.hamiltonian_spread), figure(p.steering_law),
                       xml_escaped(p.verdict), xml_escaped(p.input_file));
    }
    out += "</tbody></table>\n<h2>Observed rates</h2><p class=\"note\">least squares in log e; spectral: log e = c - k N; "
           "algebraic: log e = c - p log N; residual: RMS in log e</p><table><thead><tr><th>quantity</th><th>unit</th>"
           "<th>k</th><th>residual</th><th>p</th><th>residual</th><th>better</th><th>note</th></tr></thead><tbody>\n";
    for (const auto& r : s.series) {
        if (!r.spectral) {
            fmt::format_to(to, "<tr><td>{}</td><td>{}</td><td colspan=\"5\">-</td><td>{}</td></tr>\n", xml_escaped(r.quantity),
                           xml_escaped(r.unit), xml_escaped(r.note));
            continue;
        }
        fmt::format_to(to, "<tr><td>{}</td><td>{}</td><td>{:.6g}</td><td>{:.3g}</td><td>{:.6g}</td><td>{:.3g}</td><td>{}</td>"
                           "<td>{}</td></tr>\n",
                       xml_escaped(r.quantity), xml_escaped(r.unit), r.spectral->rate, r.spectral->rms_residual,
                       r.algebraic->rate, r.algebraic->rms_residual, xml_escaped(r.better), xml_escaped(r.note));
    }
    out += "</tbody></table>\n";
    if (s.tf_limit.available)
        fmt::format_to(to, "<h2>Limit of tf</h2><p>{:.12g} TU: {}; spectral {:.12g}, algebraic {:.12g}</p>\n", s.tf_limit.value,
                       xml_escaped(s.tf_limit.method), s.tf_limit.spectral, s.tf_limit.algebraic);
    else
        fmt::format_to(to, "<h2>Limit of tf</h2><p>{}</p>\n", xml_escaped(s.tf_limit.method));
    for (const auto& n : s.notes) fmt::format_to(to, "<p class=\"note\">Note: {}</p>\n", xml_escaped(n));
    out += detail::html_page_end(charts);
    return out;
}

} // namespace ocpaudit
