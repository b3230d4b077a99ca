#include "ocpaudit/core/body.hpp"

#include "ocpaudit/core/units.hpp"

#include <cmath>
#include <stdexcept>

namespace ocpaudit {

namespace {

constexpr double deg = units::pi / 180.0;

} // namespace

const std::vector<body>& builtin_bodies()
{
    static const std::vector<body> table{
        {"earth", 1.0, 0.0167, 0.0, 0.0, 102.9 * deg, 398600.4418, 6378.14},
        {"mars", 1.524, 0.0935, 1.85 * deg, 49.57 * deg, 286.5 * deg, 42828.37, 3396.19},
    };
    return table;
}

std::optional<body> builtin_body(std::string_view name)
{
    for (const auto& b : builtin_bodies())
        if (b.name == name) return b;
    return std::nullopt;
}

const body& builtin_body_named(std::string_view name)
{
    for (const auto& b : builtin_bodies())
        if (b.name == name) return b;
    throw std::out_of_range("builtin_body_named: no built-in body '" + std::string(name) + "'");
}

double body_orbital_speed(const body& b, double mu_sun) { return std::sqrt(mu_sun / b.a); }

double body_mean_motion(const body& b, double mu_sun) { return std::sqrt(mu_sun / (b.a * b.a * b.a)); }

double surface_circular_speed_km_s(const body& b) { return std::sqrt(b.mu_km3_s2 / b.radius_km); }

} // namespace ocpaudit
