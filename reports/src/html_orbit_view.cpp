#include "html_orbit_view.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace ocpaudit::detail {

namespace {

using nlohmann::json;

bool finite(const std::vector<double>& pos)
{
    return pos.size() >= 3 && std::isfinite(pos[0]) && std::isfinite(pos[1]) && std::isfinite(pos[2]);
}

json at(const std::vector<double>& pos)
{
    return {{"x", chart_rounded(pos[0])}, {"y", chart_rounded(pos[1])}, {"z", chart_rounded(pos[2])}};
}

/// The projection of the header, on every row of a data set.
json projected()
{
    return json::array({{{"type", "formula"}, {"as", "h"}, {"expr", "datum.x * cos_az - datum.y * sin_az"}},
                        {{"type", "formula"}, {"as", "yr"}, {"expr", "datum.x * sin_az + datum.y * cos_az"}},
                        {{"type", "formula"}, {"as", "v"}, {"expr", "datum.z * cos_el + datum.yr * sin_el"}},
                        {{"type", "formula"}, {"as", "depth"}, {"expr", "datum.z * sin_el - datum.yr * cos_el"}}});
}

json screen(const char* field_h = "h", const char* field_v = "v")
{
    return {{"x", {{"scale", "sx"}, {"field", field_h}}}, {"y", {{"scale", "sy"}, {"field", field_v}}}};
}

/// One line per group of @p data's rows sharing @p groupby, in the rows' order.
json lines(const std::string& name, const std::string& data, json groupby, json style)
{
    json encode = screen();
    for (const auto& [k, v] : style.items()) encode[k] = v;
    return {{"type", "group"},
            {"name", name},
            {"from", {{"facet", {{"name", name + "_series"}, {"data", data}, {"groupby", std::move(groupby)}}}}},
            {"marks", json::array({{{"type", "line"}, {"from", {{"data", name + "_series"}}},
                                    {"encode", {{"update", std::move(encode)}}}}})}};
}

/// NOTE: named @p data + "_points" (a mark's name is a data set's too, and its
/// SVG group's class).
json symbols(const std::string& data, json style)
{
    json encode = screen();
    for (const auto& [k, v] : style.items()) encode[k] = v;
    return {{"type", "symbol"}, {"name", data + "_points"}, {"from", {{"data", data}}},
            {"encode", {{"update", std::move(encode)}}}};
}

} // namespace

html_chart orbit_view_chart(const plot_section& plots)
{
    html_chart c{"trajectory-3d", "Trajectory in 3-D (orthographic, DU): drag to rotate, or use the sliders",
                 "lines: each interpolant's propagation; points: the nodes (fainter the farther); orange diamonds: the "
                 "knots; grey dashed: the bodies' orbits; yellow: the Sun; elevation 90 is the x-y view, azimuth 0 "
                 "with elevation 0 the x-z view"};
    json paths = json::array(), nodes = json::array(), knots = json::array(), orbits = json::array(),
         labels = json::array();
    double reach = 0.0;
    const auto extend = [&](const std::vector<double>& pos) {
        reach = std::max(reach, std::sqrt(pos[0] * pos[0] + pos[1] * pos[1] + pos[2] * pos[2]));
    };
    for (const auto& ph : plots.phases) {
        for (std::size_t n = 0; n < ph.node_positions.size(); ++n) {
            const auto& pos = ph.node_positions[n];
            if (!finite(pos)) continue;
            json row = at(pos);
            row["p"] = ph.phase;
            row["node"] = n;
            nodes.push_back(std::move(row));
            extend(pos);
        }
        for (const auto& path : ph.paths)
            for (const auto& pos : path.positions) {
                if (!finite(pos)) continue;
                json row = at(pos);
                row["k"] = path.interpolant;
                row["p"] = ph.phase;
                paths.push_back(std::move(row));
                extend(pos);
            }
    }
    for (const auto& k : plots.knots) {
        if (k.index >= plots.phases.size() || plots.phases[k.index].node_positions.empty()) continue;
        const auto& pos = plots.phases[k.index].node_positions.back();
        if (!finite(pos)) continue;
        json row = at(pos);
        row["knot"] = fmt::format("knot {} ({}{})", k.index, k.kind, k.body.empty() ? "" : ", " + k.body);
        knots.push_back(std::move(row));
    }
    for (const auto& b : plots.bodies) {
        bool labelled = false;
        for (const auto& pos : b.orbit) {
            if (!finite(pos)) continue;
            json row = at(pos);
            row["body"] = b.name;
            orbits.push_back(row);
            extend(pos);
            if (!labelled) labels.push_back(std::move(row));
            labelled = true;
        }
    }
    const double r = reach > 0.0 ? 1.06 * reach : 1.0;
    const double arm = 0.25 * r;
    const json tripod = json::array({{{"x", arm}, {"y", 0.0}, {"z", 0.0}, {"axis", "x"}},
                                     {{"x", 0.0}, {"y", arm}, {"z", 0.0}, {"axis", "y"}},
                                     {{"x", 0.0}, {"y", 0.0}, {"z", arm}, {"axis", "z"}}});
    c.expected = paths.size() + nodes.size() + knots.size() + orbits.size() + labels.size() + 1 + 2 * tripod.size();

    const auto data = [](const char* name, json rows) {
        return json{{"name", name}, {"values", std::move(rows)}, {"transform", projected()}};
    };
    // NOTE: a drag turns the view by half a degree per pixel from where it
    // started (drag_from: the pointer and both angles at mousedown); azimuth wraps
    // to [-180, 180), elevation stops at the poles.
    const std::string dragging = "[mousedown, window:mouseup] > window:mousemove";
    json signals = json::array(
        {{{"name", "drag_from"},
          {"value", nullptr},
          {"on", json::array({{{"events", "mousedown"}, {"update", "[x(), y(), azimuth, elevation]"}},
                              {{"events", "window:mouseup"}, {"update", "null"}}})}},
         {{"name", "azimuth"},
          {"value", -35},
          {"bind", {{"input", "range"}, {"min", -180}, {"max", 180}, {"step", 1}, {"name", "azimuth (deg)"}}},
          {"on", json::array({{{"events", dragging},
                               {"update", "drag_from ? ((drag_from[2] + (x() - drag_from[0]) * 0.5 + 540) % 360) - 180 "
                                          ": azimuth"}}})}},
         {{"name", "elevation"},
          {"value", 30},
          {"bind", {{"input", "range"}, {"min", -90}, {"max", 90}, {"step", 1}, {"name", "elevation (deg)"}}},
          {"on", json::array({{{"events", dragging},
                               {"update", "drag_from ? clamp(drag_from[3] + (y() - drag_from[1]) * 0.5, -90, 90) "
                                          ": elevation"}}})}},
         {{"name", "cos_az"}, {"update", "cos(azimuth * PI / 180)"}},
         {{"name", "sin_az"}, {"update", "sin(azimuth * PI / 180)"}},
         {{"name", "cos_el"}, {"update", "cos(elevation * PI / 180)"}},
         {{"name", "sin_el"}, {"update", "sin(elevation * PI / 180)"}}});
    const json domain = json::array({-r, r});
    json scales = json::array(
        {{{"name", "sx"}, {"type", "linear"}, {"domain", domain}, {"range", "width"}, {"zero", false}, {"nice", false}},
         {{"name", "sy"}, {"type", "linear"}, {"domain", domain}, {"range", "height"}, {"zero", false}, {"nice", false}},
         {{"name", "near"}, {"type", "linear"}, {"domain", domain}, {"range", json::array({0.2, 1.0})}, {"clamp", true}},
         {{"name", "color"},
          {"type", "ordinal"},
          {"domain", {{"data", "paths"}, {"field", "k"}, {"sort", true}}},
          {"range", "category"}}});
    const json node_tip{{"signal", "{'phase': datum.p, 'node': datum.node, 'x': format(datum.x, '.5f'), "
                                   "'y': format(datum.y, '.5f'), 'z': format(datum.z, '.5f')}"}};
    json marks = json::array();
    marks.push_back(lines("orbit_lines", "orbits", json::array({"body"}),
                          {{"stroke", {{"value", "#999"}}}, {"strokeWidth", {{"value", 1}}},
                           {"strokeDash", {{"value", json::array({4, 3})}}}}));
    marks.push_back({{"type", "text"},
                     {"from", {{"data", "body_labels"}}},
                     {"encode", {{"update", {{"x", {{"scale", "sx"}, {"field", "h"}}},
                                             {"y", {{"scale", "sy"}, {"field", "v"}}},
                                             {"text", {{"field", "body"}}},
                                             {"dx", {{"value", 4}}},
                                             {"fill", {{"value", "#777"}}},
                                             {"fontSize", {{"value", 11}}}}}}}});
    marks.push_back({{"type", "rule"},
                     {"from", {{"data", "tripod"}}},
                     {"encode", {{"update", {{"x", {{"scale", "sx"}, {"value", 0}}},
                                             {"y", {{"scale", "sy"}, {"value", 0}}},
                                             {"x2", {{"scale", "sx"}, {"field", "h"}}},
                                             {"y2", {{"scale", "sy"}, {"field", "v"}}},
                                             {"stroke", {{"value", "#bbb"}}}}}}}});
    marks.push_back({{"type", "text"},
                     {"from", {{"data", "tripod"}}},
                     {"encode", {{"update", {{"x", {{"scale", "sx"}, {"field", "h"}}},
                                             {"y", {{"scale", "sy"}, {"field", "v"}}},
                                             {"text", {{"field", "axis"}}},
                                             {"align", {{"value", "center"}}},
                                             {"baseline", {{"value", "middle"}}},
                                             {"dy", {{"value", -6}}},
                                             {"fill", {{"value", "#888"}}},
                                             {"fontSize", {{"value", 11}}}}}}}});
    marks.push_back(symbols("sun", {{"shape", {{"value", "diamond"}}}, {"size", {{"value", 120}}},
                                    {"fill", {{"value", "#fb0"}}}}));
    marks.push_back(lines("path_lines", "paths", json::array({"k", "p"}),
                          {{"stroke", {{"scale", "color"}, {"field", "k"}}}, {"strokeWidth", {{"value", 1.3}}}}));
    marks.push_back(symbols("nodes", {{"size", {{"value", 14}}}, {"fill", {{"value", "black"}}},
                                      {"opacity", {{"scale", "near"}, {"field", "depth"}}}, {"tooltip", node_tip}}));
    marks.push_back(symbols("knots", {{"shape", {{"value", "diamond"}}}, {"size", {{"value", 90}}},
                                      {"fill", {{"value", "#e80"}}}, {"tooltip", {{"field", "knot"}}}}));
    c.vega = {{"width", 440},
              {"height", 440},
              {"padding", 5},
              {"autosize", "pad"},
              {"background", "white"},
              {"signals", std::move(signals)},
              {"data", json::array({data("paths", std::move(paths)), data("nodes", std::move(nodes)),
                                    data("knots", std::move(knots)), data("orbits", std::move(orbits)),
                                    data("body_labels", std::move(labels)),
                                    data("sun", json::array({{{"x", 0.0}, {"y", 0.0}, {"z", 0.0}}})),
                                    data("tripod", tripod)})},
              {"scales", std::move(scales)},
              {"legends", json::array({{{"stroke", "color"}, {"title", "interpolant"}, {"symbolType", "stroke"}}})},
              {"marks", std::move(marks)},
              {"encode", {{"update", {{"stroke", {{"value", "#ccc"}}}, {"cursor", {{"value", "grab"}}}}}}}};
    return c;
}

} // namespace ocpaudit::detail
