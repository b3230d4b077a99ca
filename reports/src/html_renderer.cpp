// The "html" format: one self-contained page (opens offline, fetches nothing),
// from the document alone, in this order: the verdict, the phases, the checks
// that failed or were inconclusive; the plots of audit_document::plots over the
// solution's time, every knot a dashed rule on every time axis (node states as
// points against each interpolant's propagation as lines, the interpolants
// selectable by clicking the legend; the propagated-minus-node error at the
// nodes on a log axis with the feasibility threshold; the controls with the
// steering law at the nodes and the bounds; H with the band the
// hamiltonian_spread threshold allows; the second-order quantity with its
// threshold; the trajectory in the ecliptic plane x-y with the bodies' orbits,
// and, when it leaves the plane, its x-z side view and a rotatable 3-D view
// (html_orbit_view.hpp)); every check with its reason; the thesis Table 8
// (MSE), Table 5 (swingbys), chained, Table 6 (cyclic) and attribution tables;
// provenance and settings; the text report.
//
// Charts are Vega-Lite specifications (the 3-D view a Vega one) drawn by
// vega-embed (SVG), the libraries inlined (html_assets.hpp). A
// Content-Security-Policy forbids every fetch and every string evaluated as
// code: Vega's expressions run in vega-interpreter (html_page.hpp). The page
// prints (@media print: charts to the page's width, never split, no controls,
// each main part on a new page). A script writes, once every chart has rendered,
// a JSON status into <pre id="render-status">: per chart the marks expected
// (the rows of its layers' data) and the marks found in its scenegraph, the
// console errors and warnings, the resources the page fetched, done = true;
// tests/reports reads it from headless Chromium. Without plot data (the audit
// ran without collect_plot_data) or on an error document the page has the
// tables and no chart. Non-finite figures print as "-" and are left out of
// the charts (as is a non-positive one on a log axis).

#include "html_assets.hpp"
#include "html_orbit_view.hpp"
#include "html_page.hpp"

#include "markup_escape.hpp"
#include "ocpaudit/reports/renderers.hpp"

#include "ocpaudit/core/units.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit {

std::string render_text(const audit_document& doc);

namespace {

using nlohmann::json;

std::string escaped(std::string_view text) { return xml_escaped(text); }

std::string figure(double v, const char* format = "{:.3e}")
{
    return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : "-";
}

using detail::chart_rounded;

bool finite(double v) { return std::isfinite(v); }

using chart = detail::html_chart;

json time_axis(const std::string& field = "t")
{
    return {{"field", field}, {"type", "quantitative"}, {"title", "t (TU)"}, {"scale", {{"zero", false}, {"nice", false}}}};
}

json value_axis(const std::string& title, bool log = false)
{
    json y{{"field", "v"}, {"type", "quantitative"}, {"title", title}, {"scale", {{"zero", false}}}};
    if (log) y["scale"] = {{"type", "log"}};
    return y;
}

/// The dashed rules of the knots, on a time axis.
void add_knots(chart& c, const plot_section& plots)
{
    if (plots.knots.empty()) return;
    json rows = json::array();
    for (const auto& k : plots.knots)
        rows.push_back({{"t", k.time},
                        {"knot", fmt::format("knot {} ({}{}), t = {:.6g}", k.index, k.kind,
                                             k.body.empty() ? "" : ", " + k.body, k.time)}});
    c.layer(std::move(rows), {{"type", "rule"}, {"strokeDash", {6, 4}}, {"color", "#888"}},
            {{"x", time_axis()}, {"tooltip", {{"field", "knot"}, {"type", "nominal"}}}});
}

/// A horizontal rule at each of @p values (named by @p label), e.g. a threshold.
void add_levels(chart& c, const std::vector<std::pair<double, std::string>>& values, const char* color)
{
    json rows = json::array();
    for (const auto& [v, label] : values)
        if (finite(v)) rows.push_back({{"v", v}, {"label", label}});
    if (rows.empty()) return;
    c.layer(std::move(rows), {{"type", "rule"}, {"color", color}, {"strokeWidth", 1.5}},
            {{"y", {{"field", "v"}, {"type", "quantitative"}}}, {"tooltip", {{"field", "label"}, {"type", "nominal"}}}});
}

json interpolant_color()
{
    return {{"field", "k"}, {"type", "nominal"}, {"title", "interpolant"}};
}

json pick_param()
{
    return json::array({{{"name", "pick"}, {"select", {{"type", "point"}, {"fields", json::array({"k"})}}}, {"bind", "legend"}}});
}

json picked_opacity() { return {{"condition", {{"param", "pick"}, {"value", 1}}}, {"value", 0.12}}; }

double threshold_of(const audit_document& doc, const std::string& name)
{
    if (!doc.settings) return std::nan("");
    for (const auto& [n, v] : doc.settings->thresholds)
        if (n == name) return v;
    return std::nan("");
}

std::string reference_integrator(const plot_section& plots)
{
    for (const auto& ph : plots.phases)
        for (const auto& p : ph.paths) return p.integrator;
    return "";
}

std::vector<chart> state_charts(const audit_document& doc, const plot_section& plots)
{
    std::vector<chart> out;
    const std::string reference = reference_integrator(plots);
    const double feasibility = threshold_of(doc, "feasibility");
    for (std::size_t i = 0; i < doc.state_names.size(); ++i) {
        const std::string& name = doc.state_names[i];
        const std::string unit = i < plots.state_units.size() ? plots.state_units[i] : "";
        chart states{fmt::format("state-{}", i), fmt::format("{} ({}): node states and propagations", name, unit),
                     fmt::format("points: the file's nodes; lines: each interpolant's propagation from the phase's "
                                 "first node by {} (sampled); dashed: knots",
                                 reference)};
        chart errors{fmt::format("error-{}", i), fmt::format("|propagated - node| of {} at the nodes", name),
                     fmt::format("each interpolant's propagation by {}; red: the feasibility threshold ({:g}); "
                                 "dashed: knots. Where a line climbs, the propagation leaves the nodes.",
                                 reference, feasibility)};
        json lines = json::array(), nodes = json::array(), misses = json::array();
        for (const auto& ph : plots.phases) {
            for (std::size_t n = 0; n < ph.time.size(); ++n)
                if (finite(ph.states[n][i])) nodes.push_back({{"t", ph.time[n]}, {"v", ph.states[n][i]}, {"p", ph.phase}});
            for (const auto& path : ph.paths) {
                for (std::size_t s = 0; s < path.time.size(); ++s)
                    if (finite(path.states[s][i]))
                        lines.push_back({{"t", chart_rounded(path.time[s])}, {"v", chart_rounded(path.states[s][i])},
                                         {"k", path.interpolant}, {"p", ph.phase}});
                for (std::size_t n = 0; n < path.node_states.size() && n < ph.states.size(); ++n) {
                    const double e = std::abs(path.node_states[n][i] - ph.states[n][i]);
                    if (finite(e) && e > 0.0)
                        misses.push_back({{"t", ph.time[n]}, {"v", e}, {"k", path.interpolant}, {"p", ph.phase}, {"node", n}});
                }
            }
        }
        const json tip = json::array({{{"field", "t"}, {"type", "quantitative"}, {"format", ".6g"}},
                                      {{"field", "v"}, {"type", "quantitative"}, {"format", ".6g"}}});
        states.layer(std::move(lines), {{"type", "line"}, {"strokeWidth", 1.3}},
                     {{"x", time_axis()}, {"y", value_axis(fmt::format("{} ({})", name, unit))},
                      {"color", interpolant_color()}, {"detail", {{"field", "p"}, {"type", "nominal"}}},
                      {"opacity", picked_opacity()}},
                     pick_param());
        states.layer(std::move(nodes), {{"type", "point"}, {"filled", true}, {"size", 16}, {"color", "black"}},
                     {{"x", time_axis()}, {"y", {{"field", "v"}, {"type", "quantitative"}}}, {"tooltip", tip}});
        add_knots(states, plots);
        errors.layer(std::move(misses), {{"type", "line"}, {"point", false}, {"strokeWidth", 1.3}},
                     {{"x", time_axis()}, {"y", value_axis(fmt::format("|error| ({})", unit), true)},
                      {"color", interpolant_color()}, {"detail", {{"field", "p"}, {"type", "nominal"}}},
                      {"opacity", picked_opacity()},
                      {"tooltip", json::array({{{"field", "k"}, {"type", "nominal"}},
                                               {{"field", "node"}, {"type", "quantitative"}},
                                               {{"field", "v"}, {"type", "quantitative"}, {"format", ".3e"}}})}},
                     pick_param());
        add_levels(errors, {{feasibility, "feasibility threshold"}}, "#c00");
        add_knots(errors, plots);
        out.push_back(std::move(states));
        out.push_back(std::move(errors));
    }
    return out;
}

std::vector<chart> control_charts(const plot_section& plots)
{
    std::vector<chart> out;
    for (std::size_t j = 0; j < plots.control_names.size(); ++j) {
        const std::string& name = plots.control_names[j];
        const std::string unit = j < plots.control_units.size() ? plots.control_units[j] : "";
        // NOTE: angles in degrees, as the thesis plots them.
        const bool degrees = unit == "rad";
        const double scale = degrees ? 180.0 / std::numbers::pi : 1.0;
        chart c{fmt::format("control-{}", j),
                fmt::format("{} ({}): file controls, steering law, bounds", name, degrees ? "deg" : unit),
                "black: the file's controls at the nodes; red crosses: the model's steering law at each node's "
                "state and costates (the costates the checks read); blue: the bounds; dashed: knots"};
        json file = json::array(), law = json::array();
        bool any_law = false;
        for (const auto& ph : plots.phases) {
            for (std::size_t n = 0; n < ph.time.size(); ++n) {
                if (finite(ph.controls[n][j]))
                    file.push_back({{"t", ph.time[n]}, {"v", ph.controls[n][j] * scale}, {"p", ph.phase}});
                if (n < ph.steering_controls.size() && finite(ph.steering_controls[n][j])) {
                    law.push_back({{"t", ph.time[n]}, {"v", ph.steering_controls[n][j] * scale}, {"p", ph.phase}});
                    any_law = true;
                }
            }
        }
        const json y = value_axis(fmt::format("{} ({})", name, degrees ? "deg" : unit));
        json file_points = file;
        c.layer(std::move(file), {{"type", "line"}, {"color", "#333"}, {"strokeWidth", 1}},
                {{"x", time_axis()}, {"y", y}, {"detail", {{"field", "p"}, {"type", "nominal"}}}});
        c.layer(std::move(file_points), {{"type", "point"}, {"filled", true}, {"size", 16}, {"color", "black"}},
                {{"x", time_axis()}, {"y", {{"field", "v"}, {"type", "quantitative"}}}});
        if (any_law)
            c.layer(std::move(law), {{"type", "point"}, {"shape", "cross"}, {"size", 40}, {"color", "#d33"}},
                    {{"x", time_axis()}, {"y", {{"field", "v"}, {"type", "quantitative"}}}});
        else
            c.note += " (no costates: no steering law)";
        std::vector<std::pair<double, std::string>> bounds;
        if (j < plots.control_lower.size()) bounds.push_back({plots.control_lower[j] * scale, "lower bound"});
        if (j < plots.control_upper.size()) bounds.push_back({plots.control_upper[j] * scale, "upper bound"});
        add_levels(c, bounds, "#36c");
        add_knots(c, plots);
        out.push_back(std::move(c));
    }
    return out;
}

/// The costates the checks read (thesis Fig. 49): points at the nodes, lines
/// through the phase's polynomial of them between the nodes (what the steering
/// interpolant feeds the law), one colour per costate; none without costates.
std::vector<chart> costate_charts(const plot_section& plots)
{
    chart c{"costates", "Costates: the nodes and the polynomial the steering law reads",
            "points: the costates at the nodes (the file's or the reconstructed ones); lines: their polynomial between "
            "the nodes, per phase; dashed: knots"};
    json nodes = json::array(), curve = json::array();
    for (const auto& ph : plots.phases) {
        for (std::size_t n = 0; n < ph.costates.size(); ++n)
            for (std::size_t k = 0; k < ph.costates[n].size() && k < plots.costate_names.size(); ++k)
                if (finite(ph.costates[n][k]))
                    nodes.push_back({{"t", ph.time[n]}, {"v", ph.costates[n][k]}, {"p", ph.phase},
                                     {"k", plots.costate_names[k]}});
        for (std::size_t n = 0; n < ph.costate_curve.size(); ++n)
            for (std::size_t k = 0; k < ph.costate_curve[n].size() && k < plots.costate_names.size(); ++k)
                if (finite(ph.costate_curve[n][k]))
                    curve.push_back({{"t", ph.costate_times[n]}, {"v", ph.costate_curve[n][k]},
                                     {"s", fmt::format("{}:{}", ph.phase, plots.costate_names[k])},
                                     {"k", plots.costate_names[k]}});
    }
    if (nodes.empty()) return {};
    const json color{{"field", "k"}, {"type", "nominal"}, {"title", "costate"}};
    c.layer(std::move(curve), {{"type", "line"}, {"strokeWidth", 1}},
            {{"x", time_axis()}, {"y", value_axis("lambda")}, {"color", color},
             {"detail", {{"field", "s"}, {"type", "nominal"}}}});
    c.layer(std::move(nodes), {{"type", "point"}, {"filled", true}, {"size", 16}},
            {{"x", time_axis()}, {"y", {{"field", "v"}, {"type", "quantitative"}}}, {"color", color},
             {"tooltip", json::array({{{"field", "k"}, {"type", "nominal"}},
                                      {{"field", "t"}, {"type", "quantitative"}, {"format", ".6g"}},
                                      {{"field", "v"}, {"type", "quantitative"}, {"format", ".12g"}}})}});
    add_knots(c, plots);
    return {std::move(c)};
}

std::vector<chart> optimality_charts(const audit_document& doc, const plot_section& plots)
{
    std::vector<chart> out;
    const double spread = threshold_of(doc, "hamiltonian_spread");
    chart h{"hamiltonian", "H = F + lambda . f at the nodes",
            fmt::format("per phase; shaded: the band the hamiltonian_spread threshold ({:g} of max(|F|, max "
                        "|lambda . f|)) allows around the phase's mid-range; dashed: knots",
                        spread)};
    json values = json::array(), band = json::array();
    chart second{"second-order", "d2H/du2 (smallest eigenvalue) relative to the phase's largest |d2H/du2|",
                 fmt::format("at the nodes with every control off its bounds, as second_order judges it; red: its "
                             "threshold ({:g}); dashed: knots",
                             threshold_of(doc, "second_order"))};
    json second_values = json::array();
    for (const auto& ph : plots.phases) {
        double lo = INFINITY, hi = -INFINITY;
        for (std::size_t n = 0; n < ph.hamiltonian.size(); ++n) {
            if (!finite(ph.hamiltonian[n])) continue;
            values.push_back({{"t", ph.time[n]}, {"v", ph.hamiltonian[n]}, {"p", ph.phase}});
            lo = std::min(lo, ph.hamiltonian[n]);
            hi = std::max(hi, ph.hamiltonian[n]);
        }
        if (lo <= hi && finite(spread) && finite(ph.hamiltonian_scale)) {
            const double mid = 0.5 * (lo + hi), half = 0.5 * spread * ph.hamiltonian_scale;
            band.push_back({{"t", ph.time.front()}, {"t2", ph.time.back()}, {"v", mid - half}, {"v2", mid + half}});
        }
        for (std::size_t n = 0; n < ph.second_order.size(); ++n)
            if (finite(ph.second_order[n]))
                second_values.push_back({{"t", ph.time[n]}, {"v", ph.second_order[n]}, {"p", ph.phase}});
    }
    if (!values.empty()) {
        h.layer(std::move(band), {{"type", "rect"}, {"color", "#9c6"}, {"opacity", 0.35}},
                {{"x", time_axis()}, {"x2", {{"field", "t2"}}}, {"y", {{"field", "v"}, {"type", "quantitative"}}},
                 {"y2", {{"field", "v2"}}}});
        json points = values;
        h.layer(std::move(values), {{"type", "line"}, {"color", "#555"}, {"strokeWidth", 1}},
                {{"x", time_axis()}, {"y", value_axis("H")}, {"detail", {{"field", "p"}, {"type", "nominal"}}}});
        h.layer(std::move(points), {{"type", "point"}, {"filled", true}, {"size", 16}, {"color", "black"}},
                {{"x", time_axis()}, {"y", {{"field", "v"}, {"type", "quantitative"}}},
                 {"tooltip", json::array({{{"field", "t"}, {"type", "quantitative"}, {"format", ".6g"}},
                                          {{"field", "v"}, {"type", "quantitative"}, {"format", ".12g"}}})}});
        add_knots(h, plots);
        out.push_back(std::move(h));
    }
    if (!second_values.empty()) {
        second.layer(std::move(second_values), {{"type", "point"}, {"filled", true}, {"size", 18}, {"color", "black"}},
                     {{"x", time_axis()}, {"y", value_axis("relative d2H/du2")}});
        add_levels(second, {{threshold_of(doc, "second_order"), "second_order threshold"}}, "#c00");
        add_knots(second, plots);
        out.push_back(std::move(second));
    }
    return out;
}

/// The trajectory projected on axes @p a and @p b (0 x, 1 y, 2 z), both with
/// one scale per DU so the orbit keeps its shape.
chart trajectory_chart(const plot_section& plots, int a, int b)
{
    static const char* axis_names[] = {"x", "y", "z"};
    const bool ecliptic = a == 0 && b == 1;
    chart c{fmt::format("trajectory-{}{}", axis_names[a], axis_names[b]),
            ecliptic ? std::string("Trajectory in the ecliptic plane (x-y, DU)")
                     : fmt::format("Trajectory, side view ({}-{}, DU)", axis_names[a], axis_names[b]),
            "lines: each interpolant's propagation; points: the nodes; orange diamonds: the knots; grey dashed: the "
            "bodies' orbits; yellow: the Sun"};
    json lines = json::array(), nodes = json::array(), knots = json::array(), orbits = json::array();
    double reach = 0.0;
    for (const auto& body : plots.bodies)
        for (std::size_t s = 0; s < body.orbit.size(); ++s) {
            const auto& pos = body.orbit[s];
            if (!finite(pos[a]) || !finite(pos[b])) continue;
            orbits.push_back({{"a", chart_rounded(pos[a])}, {"b", chart_rounded(pos[b])}, {"body", body.name}, {"s", s}});
            reach = std::max({reach, std::abs(pos[a]), std::abs(pos[b])});
        }
    for (const auto& ph : plots.phases) {
        for (const auto& pos : ph.node_positions) {
            if (!finite(pos[a]) || !finite(pos[b])) continue;
            nodes.push_back({{"a", pos[a]}, {"b", pos[b]}, {"p", ph.phase}});
            reach = std::max({reach, std::abs(pos[a]), std::abs(pos[b])});
        }
        for (const auto& path : ph.paths)
            for (std::size_t s = 0; s < path.positions.size(); ++s) {
                const auto& pos = path.positions[s];
                if (!finite(pos[a]) || !finite(pos[b])) continue;
                lines.push_back({{"a", chart_rounded(pos[a])}, {"b", chart_rounded(pos[b])}, {"k", path.interpolant},
                                 {"p", ph.phase}, {"s", s}});
                reach = std::max({reach, std::abs(pos[a]), std::abs(pos[b])});
            }
    }
    for (const auto& k : plots.knots) {
        if (k.index >= plots.phases.size() || plots.phases[k.index].node_positions.empty()) continue;
        const auto& pos = plots.phases[k.index].node_positions.back();
        if (finite(pos[a]) && finite(pos[b]))
            knots.push_back({{"a", pos[a]}, {"b", pos[b]},
                             {"knot", fmt::format("knot {} ({}{})", k.index, k.kind, k.body.empty() ? "" : ", " + k.body)}});
    }
    const double r = reach > 0.0 ? 1.08 * reach : 1.0;
    const auto axis = [&](const char* field, int which) {
        return json{{"field", field}, {"type", "quantitative"}, {"title", fmt::format("{} (DU)", axis_names[which])},
                    {"scale", {{"domain", {-r, r}}, {"nice", false}}}};
    };
    if (!orbits.empty())
        c.layer(std::move(orbits), {{"type", "line"}, {"strokeWidth", 1}, {"strokeDash", {4, 3}}, {"color", "#999"}},
                {{"x", axis("a", a)}, {"y", axis("b", b)}, {"order", {{"field", "s"}, {"type", "quantitative"}}},
                 {"detail", {{"field", "body"}, {"type", "nominal"}}},
                 {"tooltip", {{"field", "body"}, {"type", "nominal"}}}});
    c.layer(std::move(lines), {{"type", "line"}, {"strokeWidth", 1.3}, {"clip", true}},
            {{"x", axis("a", a)}, {"y", axis("b", b)}, {"order", {{"field", "s"}, {"type", "quantitative"}}},
             {"color", interpolant_color()}, {"detail", {{"field", "p"}, {"type", "nominal"}}},
             {"opacity", picked_opacity()}},
            pick_param());
    c.layer(std::move(nodes), {{"type", "point"}, {"filled", true}, {"size", 14}, {"color", "black"}},
            {{"x", {{"field", "a"}, {"type", "quantitative"}}}, {"y", {{"field", "b"}, {"type", "quantitative"}}}});
    if (!knots.empty())
        c.layer(std::move(knots), {{"type", "point"}, {"shape", "diamond"}, {"filled", true}, {"size", 90}, {"color", "#e80"}},
                {{"x", {{"field", "a"}, {"type", "quantitative"}}}, {"y", {{"field", "b"}, {"type", "quantitative"}}},
                 {"tooltip", {{"field", "knot"}, {"type", "nominal"}}}});
    c.layer(json::array({{{"a", 0.0}, {"b", 0.0}}}),
            {{"type", "point"}, {"shape", "diamond"}, {"filled", true}, {"size", 120}, {"color", "#fb0"}},
            {{"x", {{"field", "a"}, {"type", "quantitative"}}}, {"y", {{"field", "b"}, {"type", "quantitative"}}}});
    c.extra = {{"width", 420}, {"height", 420}};
    return c;
}

std::vector<chart> trajectory_charts(const plot_section& plots)
{
    std::vector<chart> out;
    if (!plots.geometry) return out;
    out.push_back(trajectory_chart(plots, 0, 1));
    // NOTE: the side view and the 3-D view only for a path that leaves the
    // ecliptic (a 3-D model's states at phi != 0); the side view stays beside the
    // 3-D one as the fixed projection a printed page shows at its true scale.
    bool out_of_plane = false;
    for (const auto& ph : plots.phases)
        for (const auto& pos : ph.node_positions) out_of_plane = out_of_plane || (finite(pos[2]) && std::abs(pos[2]) > 1e-12);
    if (out_of_plane) {
        out.push_back(trajectory_chart(plots, 0, 2));
        out.push_back(detail::orbit_view_chart(plots));
    }
    return out;
}

const char* status_class(check_status s)
{
    switch (s) {
    case check_status::pass: return "pass";
    case check_status::fail: return "fail";
    case check_status::inconclusive: return "inconclusive";
    case check_status::skipped: return "skipped";
    }
    return "";
}

void write_summary(std::string& out, const audit_document& doc)
{
    fmt::format_to(std::back_inserter(out), "<header class=\"verdict {0}\"><h1>ocpaudit: {0}</h1><p>{1}</p></header>\n",
                   escaped(doc.verdict_name()), escaped(doc.provenance.input_file));
    if (doc.error) fmt::format_to(std::back_inserter(out), "<p class=\"error\">Input error: {}</p>\n", escaped(*doc.error));
    if (!doc.solution) return;
    const solution_summary& sol = *doc.solution;
    std::string params;
    for (const auto& [k, v] : sol.parameters) params += fmt::format("{}{} = {:g}", params.empty() ? "" : ", ", k, v);
    fmt::format_to(std::back_inserter(out),
                   "<p>model <b>{}</b> ({}), cost {}, {} phase(s){}; verdict interpolant <b>{}</b>; costates {}</p>\n",
                   escaped(sol.model), escaped(params), escaped(sol.cost), sol.phases.size(),
                   sol.producer.empty() ? "" : ", producer &ldquo;" + escaped(sol.producer) + "&rdquo;",
                   escaped(doc.interpolant), escaped(sol.costates));
    out += "<table><thead><tr><th>phase</th><th>name</th><th>nodes</th><th>t0 (TU)</th><th>tf (TU)</th><th>days</th>"
           "<th>costates</th><th>interpolated as</th></tr></thead><tbody>\n";
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        fmt::format_to(std::back_inserter(out),
                       "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.6g}</td><td>{:.6g}</td><td>{:.2f}</td><td>{}</td>"
                       "<td>{}</td></tr>\n",
                       p, escaped(ph.name), ph.nodes, ph.t0, ph.tf, (ph.tf - ph.t0) * units::tu_days(),
                       escaped(ph.costates_source), escaped(ph.representation));
    }
    out += "</tbody></table>\n";
}

void write_check_rows(std::string& out, const audit_document& doc, bool only_not_passed)
{
    out += "<table class=\"checks\"><thead><tr><th>check</th><th>status</th><th>value</th><th>threshold</th>"
           "<th>unit</th><th>where</th><th>reason</th></tr></thead><tbody>\n";
    for (const auto& c : doc.checks)
        if (!only_not_passed || c.status == check_status::fail || c.status == check_status::inconclusive)
            fmt::format_to(std::back_inserter(out),
                           "<tr class=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                           status_class(c.status), escaped(c.name), to_string(c.status), figure(c.value),
                           figure(c.threshold), escaped(c.unit), escaped(c.where), escaped(c.detail));
    out += "</tbody></table>\n";
}

/// The counts, and the checks that failed or were inconclusive, before the plots.
void write_check_summary(std::string& out, const audit_document& doc)
{
    if (doc.checks.empty()) return;
    int counts[4] = {0, 0, 0, 0};
    for (const auto& c : doc.checks) ++counts[static_cast<int>(c.status)];
    fmt::format_to(std::back_inserter(out),
                   "<p><b>{} checks</b>: {} pass, {} fail, {} inconclusive, {} skipped (<a href=\"#checks\">every "
                   "check</a>)</p>\n",
                   doc.checks.size(), counts[0], counts[1], counts[2], counts[3]);
    if (counts[1] + counts[2] == 0) return;
    out += "<h2 id=\"not-passed\">Checks that failed or were inconclusive</h2>\n";
    write_check_rows(out, doc, true);
}

void write_checks(std::string& out, const audit_document& doc)
{
    if (doc.checks.empty()) return;
    out += "<h2 id=\"checks\">Checks</h2>\n";
    write_check_rows(out, doc, false);
}

void write_mse(std::string& out, const audit_document& doc)
{
    if (doc.propagations.empty()) return;
    out += "<h2 id=\"mse\">Mean-square error, propagated versus node states (thesis Table 8 form)</h2>\n"
           "<table><thead><tr><th>phase</th><th>integrator</th><th>interpolant</th>";
    for (const auto& n : doc.state_names) fmt::format_to(std::back_inserter(out), "<th>MSE {}</th>", escaped(n));
    for (const auto& n : doc.state_names) fmt::format_to(std::back_inserter(out), "<th>max {} (node)</th>", escaped(n));
    out += "<th>steps</th><th>rhs</th><th>outcome</th></tr></thead><tbody>\n";
    for (const auto& r : doc.propagations) {
        fmt::format_to(std::back_inserter(out), "<tr><td>{}</td><td>{}</td><td>{}</td>", r.phase, escaped(r.integrator),
                       escaped(r.interpolant));
        for (double e : r.mean_square_error) fmt::format_to(std::back_inserter(out), "<td>{}</td>", figure(e));
        for (std::size_t i = 0; i < r.max_error.size(); ++i)
            fmt::format_to(std::back_inserter(out), "<td>{} ({})</td>", figure(r.max_error[i]),
                           i < r.max_error_node.size() ? r.max_error_node[i] : -1);
        fmt::format_to(std::back_inserter(out), "<td>{}</td><td>{}</td><td>{}</td></tr>\n", r.steps, r.rhs_calls,
                       r.success ? "ok" : "failed: " + escaped(r.message));
    }
    fmt::format_to(std::back_inserter(out),
                   "</tbody></table><p class=\"note\">units: DU, rad, DU/TU; 1 DU = {:.6g} km, 1 DU/TU = {:.4f} km/s</p>\n",
                   units::du_km, units::vu_km_s());
}

std::string optional_figure(const std::optional<double>& v) { return v ? figure(*v, "{:.4g}") : "-"; }

void write_mission(std::string& out, const mission_section& mission)
{
    auto to = std::back_inserter(out);
    if (!mission.encounters.empty()) {
        out += "<h2 id=\"swingbys\">Encounters (thesis Table 5 form)</h2><table><thead><tr><th>knot</th><th>body</th>"
               "<th>V_inf km/s</th><th>V_inf- km/s</th><th>V_inf+ km/s</th><th>r_p (radii)</th><th>turn deg</th>"
               "<th>time (months)</th><th>note</th></tr></thead><tbody>\n";
        for (const auto& e : mission.encounters)
            fmt::format_to(to, "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
                               "<td>{}</td></tr>\n",
                           e.knot, escaped(e.body), figure(e.vinf_km_s, "{:.4f}"), figure(e.vinf_minus_km_s, "{:.4f}"),
                           figure(e.vinf_plus_km_s, "{:.4f}"), figure(e.periapsis_body_radii, "{:.4f}"),
                           figure(e.turn_angle_deg, "{:.3f}"), figure(e.time_to_body_months, "{:.3f}"), escaped(e.detail));
        out += "</tbody></table>\n";
    }
    for (const auto& c : mission.chained) {
        fmt::format_to(to, "<h2>Chained propagation, jumps by {}</h2>\n", escaped(c.mode));
        if (!c.applicable) {
            fmt::format_to(to, "<p>not applicable: {}</p>\n", escaped(c.message));
            continue;
        }
        if (!c.message.empty()) fmt::format_to(to, "<p class=\"error\">failed: {}</p>\n", escaped(c.message));
        out += "<table><thead><tr><th>knot</th><th>body</th><th>miss DU</th><th>miss km</th><th>radii</th>"
               "<th>closest t</th><th>closest km</th><th>radii</th><th>rule</th></tr></thead><tbody>\n";
        for (std::size_t k = 0; k < c.misses.size(); ++k) {
            const auto& m = c.misses[k];
            const std::string rule = k < c.knots.size() ? c.knots[k].rule : "";
            if (!m.success) {
                fmt::format_to(to, "<tr><td>{}</td><td>{}</td><td colspan=\"7\">failed: {}</td></tr>\n", m.knot,
                               escaped(m.body), escaped(m.message));
                continue;
            }
            fmt::format_to(to, "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
                               "<td>{}</td></tr>\n",
                           m.knot, escaped(m.body), figure(m.distance_du), figure(m.distance_km, "{:.4g}"),
                           optional_figure(m.distance_body_radii), figure(m.closest_approach_time, "{:.6f}"),
                           figure(m.closest_approach_km, "{:.4g}"), optional_figure(m.closest_approach_body_radii),
                           escaped(rule));
        }
        fmt::format_to(to, "</tbody></table><p>final drift: max |propagated - node| at the last node = {}; {} steps, {} "
                           "right-hand side calls</p>\n",
                       figure(c.final_error), c.steps, c.rhs_calls);
    }
    if (!mission.cyclic.empty()) {
        out += "<h2 id=\"cyclic\">Cyclic errors of the chained propagation (thesis Table 6 form)</h2><table><thead><tr>"
               "<th></th><th>unit</th><th>initial</th><th>final (file)</th><th>final (prop.)</th><th>error</th>"
               "<th>% error</th></tr></thead><tbody>\n";
        for (const auto& r : mission.cyclic)
            fmt::format_to(to, "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                           escaped(r.name), escaped(r.unit), figure(r.initial, "{:.8g}"), figure(r.final_solution, "{:.8g}"),
                           figure(r.final_propagated, "{:.8g}"), figure(r.error, "{:.4e}"), figure(r.percent, "{:.4f}"));
        out += "</tbody></table>\n";
    }
    if (mission.attribution) {
        const auto& a = *mission.attribution;
        out += "<h2 id=\"attribution\">Attribution of the chained final miss (state-transition matrices, first order)</h2>\n";
        if (!a.success) {
            fmt::format_to(to, "<p>not available: {}</p>\n", escaped(a.message));
            return;
        }
        const auto max_abs = [](const std::vector<double>& v) {
            double m = 0.0;
            for (double x : v) m = std::isnan(x) || std::isnan(m) ? std::nan("") : std::max(m, std::abs(x));
            return m;
        };
        fmt::format_to(to, "<p>actual |miss|<sub>inf</sub> {}, predicted {}</p><table><thead><tr><th>source</th>"
                           "<th>contribution |.|<sub>inf</sub></th></tr></thead><tbody>\n",
                       figure(max_abs(a.actual)), figure(max_abs(a.predicted)));
        for (std::size_t k = 0; k < a.phase_contributions.size(); ++k)
            fmt::format_to(to, "<tr><td>phase {} own error</td><td>{}</td></tr>\n", k, figure(max_abs(a.phase_contributions[k])));
        for (std::size_t k = 0; k < a.knot_contributions.size(); ++k)
            fmt::format_to(to, "<tr><td>knot {} jump error</td><td>{}</td></tr>\n", k, figure(max_abs(a.knot_contributions[k])));
        out += "</tbody></table>\n";
    }
}

void write_provenance(std::string& out, const audit_document& doc)
{
    auto to = std::back_inserter(out);
    const report_provenance& p = doc.provenance;
    fmt::format_to(to, "<h2 id=\"provenance\">Provenance</h2><table><tbody><tr><th>ocpaudit</th><td>{}</td></tr>"
                       "<tr><th>input file</th><td>{}</td></tr><tr><th>input SHA-256</th><td><code>{}</code></td></tr>"
                       "<tr><th>case file</th><td>{}</td></tr>\n",
                   escaped(p.ocpaudit_version), escaped(p.input_file), p.input_sha256.empty() ? "not read" : escaped(p.input_sha256),
                   p.case_file.empty() ? "none" : escaped(p.case_file));
    for (const auto& s : detail::html_scripts())
        fmt::format_to(to, "<tr><th>charting</th><td>{} {} (inlined)</td></tr>\n", s.name, s.version);
    out += "</tbody></table>\n";
    if (!doc.settings) return;
    const settings_summary& s = *doc.settings;
    out += "<h3>Settings</h3><table><thead><tr><th>integrator</th><th>rtol</th><th>atol</th><th>max step</th>"
           "<th>stops at nodes</th></tr></thead><tbody>\n";
    for (const auto& i : s.integrators)
        fmt::format_to(to, "<tr><td>{}</td><td>{:g}</td><td>{:g}</td><td>{:g}</td><td>{}</td></tr>\n", escaped(i.kind),
                       i.rel_tol, i.abs_tol, i.max_step, i.node_to_node ? "yes" : "no");
    std::string compared;
    for (const auto& c : s.compared_interpolants) compared += (compared.empty() ? "" : ", ") + c;
    fmt::format_to(to,
                   "</tbody></table><p>interpolant {}; compared: {}; full matrix: {}; samples per interval {}; "
                   "time budget {}</p>\n",
                   escaped(s.interpolant), escaped(compared), s.full_matrix ? "yes" : "no", s.samples_per_interval,
                   time_budget_text(s.time_budget_seconds));
    out += "<table class=\"thresholds\"><thead><tr><th>threshold</th><th>value</th></tr></thead><tbody>\n";
    for (const auto& [name, value] : s.thresholds)
        fmt::format_to(to, "<tr><td>{}</td><td>{:g}</td></tr>\n", escaped(name), value);
    out += "</tbody></table>\n";
}

} // namespace

std::string render_html(const audit_document& doc)
{
    std::vector<chart> charts;
    if (doc.plots && !doc.error) {
        for (auto& c : state_charts(doc, *doc.plots)) charts.push_back(std::move(c));
        for (auto& c : control_charts(*doc.plots)) charts.push_back(std::move(c));
        for (auto& c : optimality_charts(doc, *doc.plots)) charts.push_back(std::move(c));
        for (auto& c : costate_charts(*doc.plots)) charts.push_back(std::move(c));
        for (auto& c : trajectory_charts(*doc.plots)) charts.push_back(std::move(c));
    }
    std::string out = detail::html_page_begin(fmt::format("ocpaudit {}: {}", doc.verdict_name(), doc.provenance.input_file));
    auto to = std::back_inserter(out);
    out += "<nav><a href=\"#checks\">checks</a><a href=\"#plots\">plots</a><a href=\"#mse\">Table 8</a>";
    if (doc.mission) out += "<a href=\"#swingbys\">Table 5</a><a href=\"#cyclic\">Table 6</a>";
    out += "<a href=\"#provenance\">provenance</a></nav>\n";
    write_summary(out, doc);
    write_check_summary(out, doc);
    if (!doc.error) {
        out += "<h2 id=\"plots\">Plots</h2>\n";
        if (!doc.plots)
            out += "<p>No plot data: the audit ran without collecting it (audit_settings::collect_plot_data).</p>\n";
        else
            out += "<p class=\"note\">Time in TU over the whole solution (each phase flown from its own first node, "
                   "the restart mode); click an interpolant in a legend to pick it, shift-click for more; hover for "
                   "values.</p>\n";
        out += detail::html_chart_grid(charts);
    }
    write_checks(out, doc);
    write_mse(out, doc);
    if (doc.mission) write_mission(out, *doc.mission);
    write_provenance(out, doc);
    fmt::format_to(to, "<details><summary>Text report</summary><pre>{}</pre></details>\n", escaped(render_text(doc)));
    out += detail::html_page_end(charts);
    return out;
}

} // namespace ocpaudit
