// The "html" table format: one self-contained page (html_page.hpp: the same
// policy, libraries, monitor and render status as the single-file page): the
// counts, per state a chart of its MSE across the files (one point per file x
// phase x integrator x interpolant with a finite, positive MSE, log axis, the
// files in the order given; click a legend entry to pick one combination), the
// verdicts table and the Table 8 rows (4 significant digits; the csv and markdown
// formats carry every digit).

#include "html_page.hpp"
#include "markup_escape.hpp"
#include "table_rows.hpp"

#include <cmath>
#include <cstdlib>

namespace ocpaudit {

namespace {

using nlohmann::json;

std::vector<detail::html_chart> mse_charts(const mse_table& t)
{
    std::vector<detail::html_chart> out;
    json order = json::array();
    for (const auto& f : t.files) order.push_back(f.input_file);
    for (std::size_t i = 0; i < t.state_names.size(); ++i) {
        const std::string& name = t.state_names[i];
        const std::string unit = t.state_units[i].empty() ? "-" : t.state_units[i];
        json rows = json::array();
        for (const auto& f : t.files) {
            const auto j = static_cast<std::size_t>(std::find(f.state_names.begin(), f.state_names.end(), name) -
                                                    f.state_names.begin());
            if (j >= f.state_names.size()) continue;
            for (const auto& r : f.propagations) {
                const double v = j < r.mean_square_error.size() ? r.mean_square_error[j] : NAN;
                if (!std::isfinite(v) || v <= 0.0) continue;
                rows.push_back({{"file", f.input_file}, {"v", v}, {"k", r.integrator + "/" + r.interpolant},
                                {"p", r.phase}, {"verdict", f.verdict}});
            }
        }
        if (rows.empty()) continue;
        detail::html_chart c{fmt::format("mse-{}", i), fmt::format("MSE of {} ({}^2) across the files", name, unit),
                             "one point per file x phase x integrator/interpolant; log axis; click a legend entry to "
                             "pick it, shift-click for more"};
        c.layer(std::move(rows), {{"type", "point"}, {"filled", true}, {"size", 40}},
                {{"x", {{"field", "file"}, {"type", "ordinal"}, {"sort", order}, {"title", "file"},
                        {"axis", {{"labelAngle", -30}, {"labelLimit", 200},
                                  // NOTE: a path's end tells the files of a sweep apart; its start rarely does.
                                  {"labelExpr", "length(datum.label) > 36 ? '...' + slice(datum.label, -33) : datum.label"}}}}},
                 {"y", {{"field", "v"}, {"type", "quantitative"}, {"title", fmt::format("MSE {} ({}^2)", name, unit)},
                        {"scale", {{"type", "log"}}}}},
                 {"color", {{"field", "k"}, {"type", "nominal"}, {"title", "integrator/interpolant"}}},
                 {"shape", {{"field", "p"}, {"type", "nominal"}, {"title", "phase"}}},
                 {"opacity", {{"condition", {{"param", "pick"}, {"value", 1}}}, {"value", 0.12}}},
                 {"tooltip", json::array({{{"field", "file"}, {"type", "nominal"}},
                                          {{"field", "k"}, {"type", "nominal"}},
                                          {{"field", "p"}, {"type", "quantitative"}},
                                          {{"field", "v"}, {"type", "quantitative"}, {"format", ".6e"}}})}},
                json::array({{{"name", "pick"}, {"select", {{"type", "point"}, {"fields", json::array({"k"})}}},
                              {"bind", "legend"}}}));
        // NOTE: 380 px leaves the legend room in a grid column of a laptop screen.
        c.extra = {{"width", 380}, {"height", 240}};
        out.push_back(std::move(c));
    }
    return out;
}

void write_table(std::string& out, const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                 const std::vector<std::string>& classes)
{
    out += "<table><thead><tr>";
    for (const auto& h : header) out += "<th>" + xml_escaped(h) + "</th>";
    out += "</tr></thead><tbody>\n";
    for (std::size_t r = 0; r < rows.size(); ++r) {
        out += classes[r].empty() ? "<tr>" : "<tr class=\"" + classes[r] + "\">";
        for (const auto& c : rows[r]) out += "<td>" + xml_escaped(c) + "</td>";
        out += "</tr>\n";
    }
    out += "</tbody></table>\n";
}

} // namespace

std::string render_table_html(const mse_table& t)
{
    const auto charts = mse_charts(t);
    const std::string verdict = t.worst_status() == 0 ? "pass" : t.worst_status() == 2 ? "error" : "fail";
    std::string out = detail::html_page_begin(fmt::format("ocpaudit report: {} file(s)", t.files.size()));
    auto to = std::back_inserter(out);
    fmt::format_to(to, "<nav><a href=\"#plots\">plots</a><a href=\"#verdicts\">verdicts</a><a href=\"#mse\">Table 8</a></nav>\n"
                       "<header class=\"verdict {}\"><h1>ocpaudit report: {} file(s)</h1><p>{} pass, {} fail, {} "
                       "inconclusive, {} error</p></header>\n",
                   verdict, t.files.size(), t.count("pass"), t.count("fail"), t.count("inconclusive"), t.count("error"));
    fmt::format_to(to, "<p>States in canonical units ({}); each MSE in its state's unit squared.</p>\n",
                   xml_escaped(detail::units_sentence(t)));
    const auto settings = t.distinct_settings();
    if (settings.size() > 1)
        fmt::format_to(to, "<p class=\"error\">The files ran with {} different settings (column settings of the "
                           "verdicts): their rows are not comparable.</p>\n",
                       settings.size());
    out += "<h2 id=\"plots\">Mean-square error across the files</h2>\n";
    out += detail::html_chart_grid(charts);
    out += "<h2 id=\"verdicts\">Verdicts</h2>\n";
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> classes;
    for (const auto& f : t.files) {
        const std::size_t n = t.settings_number(f);
        rows.push_back({f.input_file, f.verdict, f.failing, f.source, fmt::format("{}", fmt::join(f.duplicates, "; ")),
                        n ? fmt::format("{}", n) : ""});
        classes.push_back(f.verdict == "pass" ? "" : f.verdict == "error" ? "fail" : f.verdict);
    }
    write_table(out, {"file", "verdict", "failing checks or error", "source", "duplicates", "settings"}, rows, classes);
    out += "<h3>Settings</h3><ol>\n";
    for (const auto& s : settings) out += "<li>" + xml_escaped(s) + "</li>\n";
    out += "</ol>\n";
    out += "<h2 id=\"mse\">Mean-square error, propagated versus node states (thesis Table 8 form)</h2>\n";
    auto header = detail::row_head_columns();
    for (auto& c : detail::state_columns(t)) header.push_back(std::move(c));
    rows.clear();
    classes.clear();
    const std::size_t first_number = detail::row_head_columns().size();
    for (const auto& f : t.files)
        for (auto& row : detail::file_rows(t, f)) {
            // NOTE: 4 digits on the page; the csv and markdown formats carry every digit.
            for (std::size_t i = first_number; i < row.size(); ++i)
                if (!row[i].empty()) row[i] = fmt::format("{:.4e}", std::strtod(row[i].c_str(), nullptr));
            rows.push_back(std::move(row));
            classes.push_back(f.verdict == "pass" ? "" : f.verdict == "error" ? "fail" : f.verdict);
        }
    write_table(out, header, rows, classes);
    out += detail::html_page_end(charts);
    return out;
}

} // namespace ocpaudit
