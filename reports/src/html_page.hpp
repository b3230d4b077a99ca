#pragma once
// The page every HTML format shares (internal to ocpaudit_reports): the head with
// its Content-Security-Policy, style and console monitor; Vega-Lite charts as data;
// the tail with the chart specifications, the inlined libraries (html_assets.hpp)
// and the driver that draws every chart and writes the render status that
// tests/reports reads from headless Chromium (html_renderer.cpp describes it).

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit::detail {

/// One Vega-Lite chart: its layers' data are inline, so the marks it must draw
/// are the rows of those data (expected).
struct html_chart {
    std::string id;
    std::string title;
    std::string note;
    nlohmann::json layers = nlohmann::json::array();
    std::size_t expected = 0;
    nlohmann::json extra = nlohmann::json::object(); ///< top-level spec entries (width, height, resolve)

    void layer(nlohmann::json rows, nlohmann::json mark, nlohmann::json encoding, nlohmann::json params = nullptr)
    {
        expected += rows.size();
        nlohmann::json l{{"data", {{"values", std::move(rows)}}}, {"mark", std::move(mark)}, {"encoding", std::move(encoding)}};
        if (!params.is_null()) l["params"] = std::move(params);
        layers.push_back(std::move(l));
    }

    [[nodiscard]] nlohmann::json spec() const
    {
        nlohmann::json s{{"width", 450}, {"height", 200}, {"layer", layers}, {"config", {{"view", {{"stroke", "#ccc"}}}}}};
        for (const auto& [k, v] : extra.items()) s[k] = v;
        return s;
    }
};


/// "<!DOCTYPE html>" through "<body>": the policy that forbids every fetch, the
/// style, the console monitor; @p title is escaped here.
[[nodiscard]] std::string html_page_begin(std::string_view title);

/// One <figure> per chart, in a grid, each with its title and note.
[[nodiscard]] std::string html_chart_grid(const std::vector<html_chart>& charts);

/// The render status, the charts' specifications, the libraries (when there is
/// a chart) and the driver, through "</html>".
[[nodiscard]] std::string html_page_end(const std::vector<html_chart>& charts);

} // namespace ocpaudit::detail
