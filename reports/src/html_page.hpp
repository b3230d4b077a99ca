#pragma once
// The page every HTML format shares (internal to ocpaudit_reports): the head with
// its Content-Security-Policy, style (screen and print) and console monitor;
// Vega-Lite (or Vega) charts as data; the tail with the chart specifications, the
// inlined libraries (html_assets.hpp) and the driver that draws every chart and
// writes the render status that tests/reports reads from headless Chromium
// (html_renderer.cpp describes it).
//
// NOTE: the policy allows no 'unsafe-eval': the driver has vega-embed parse with
// `ast: true` and evaluate every expression with vega-interpreter (Vega's
// CSP-safe interpreter, inlined), not Vega's default code generation through
// the Function constructor.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit::detail {

/// One chart: a Vega-Lite specification built from layers, or a whole Vega
/// specification (vega). Its data are inline, so the marks it must draw are the
/// rows of those data (expected; layer() counts them, a vega chart's builder sets it).
struct html_chart {
    std::string id;
    std::string title;
    std::string note;
    nlohmann::json layers = nlohmann::json::array();
    std::size_t expected = 0;
    nlohmann::json extra = nlohmann::json::object(); ///< top-level spec entries (width, height, resolve)
    nlohmann::json vega = nullptr; ///< a Vega specification drawn as is (layers and extra unused); null: Vega-Lite

    void layer(nlohmann::json rows, nlohmann::json mark, nlohmann::json encoding, nlohmann::json params = nullptr)
    {
        expected += rows.size();
        nlohmann::json l{{"data", {{"values", std::move(rows)}}}, {"mark", std::move(mark)}, {"encoding", std::move(encoding)}};
        if (!params.is_null()) l["params"] = std::move(params);
        layers.push_back(std::move(l));
    }

    [[nodiscard]] const char* mode() const { return vega.is_null() ? "vega-lite" : "vega"; }

    [[nodiscard]] nlohmann::json spec() const
    {
        if (!vega.is_null()) return vega;
        nlohmann::json s{{"width", 450}, {"height", 200}, {"layer", layers}, {"config", {{"view", {{"stroke", "#ccc"}}}}}};
        for (const auto& [k, v] : extra.items()) s[k] = v;
        return s;
    }
};

/// @p v rounded to 8 significant digits, so a sampled path's JSON stays short.
/// NOTE: 8 digits resolve 1e-8 of a state's range, below what a plot shows; the
/// errors at the nodes are computed before rounding.
[[nodiscard]] double chart_rounded(double v);

/// "<!DOCTYPE html>" through "<body>": the policy that forbids every fetch and
/// every evaluation of a string as code, the style, the console monitor; @p title
/// is escaped here.
[[nodiscard]] std::string html_page_begin(std::string_view title);

/// One <figure id="figure-ID"> per chart, in a grid, each with its title and note.
[[nodiscard]] std::string html_chart_grid(const std::vector<html_chart>& charts);

/// The render status, the charts' specifications, the libraries (when there is
/// a chart) and the driver, through "</html>".
[[nodiscard]] std::string html_page_end(const std::vector<html_chart>& charts);

} // namespace ocpaudit::detail
