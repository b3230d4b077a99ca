#include "ocpaudit/core/solution.hpp"

namespace ocpaudit {

double running_cost(cost_kind cost) { return cost == cost_kind::minimum_time ? 1.0 : 0.0; }

const char* to_string(cost_kind cost) { return cost == cost_kind::minimum_time ? "minimum-time" : "mayer"; }

const char* to_string(knot_kind kind)
{
    switch (kind) {
    case knot_kind::continuous: return "continuous";
    case knot_kind::swingby: return "swingby";
    case knot_kind::impulse: return "impulse";
    case knot_kind::stay: return "stay";
    }
    return "?";
}

std::optional<cost_kind> cost_kind_from_string(const std::string& text)
{
    if (text == "minimum-time") return cost_kind::minimum_time;
    if (text == "mayer") return cost_kind::mayer;
    return std::nullopt;
}

std::optional<knot_kind> knot_kind_from_string(const std::string& text)
{
    for (auto k : {knot_kind::continuous, knot_kind::swingby, knot_kind::impulse, knot_kind::stay})
        if (text == to_string(k)) return k;
    return std::nullopt;
}

const char* to_string(mesh_points points)
{
    switch (points) {
    case mesh_points::lgl: return "lgl";
    case mesh_points::lgr: return "lgr";
    case mesh_points::lg: return "lg";
    case mesh_points::cgl: return "cgl";
    case mesh_points::other: return "other";
    }
    return "?";
}

std::optional<mesh_points> mesh_points_from_string(const std::string& text)
{
    for (auto p : {mesh_points::lgl, mesh_points::lgr, mesh_points::lg, mesh_points::cgl, mesh_points::other})
        if (text == to_string(p)) return p;
    return std::nullopt;
}

} // namespace ocpaudit
