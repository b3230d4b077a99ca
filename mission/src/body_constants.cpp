#include "ocpaudit/mission/body_constants.hpp"

#include <cmath>

namespace ocpaudit {

body_constants earth_constants() { return {"earth", 1.0, 398600.4418, 6378.14}; }

body_constants mars_constants() { return {"mars", 1.524, 42828.37, 3396.19}; }

std::optional<body_constants> builtin_body(std::string_view name)
{
    if (name == "earth") return earth_constants();
    if (name == "mars") return mars_constants();
    return std::nullopt;
}

double body_orbital_speed(const body_constants& body, double mu_sun) { return std::sqrt(mu_sun / body.a); }

double body_mean_motion(const body_constants& body, double mu_sun)
{
    return std::sqrt(mu_sun / (body.a * body.a * body.a));
}

double surface_circular_speed_km_s(const body_constants& body) { return std::sqrt(body.mu_km3_s2 / body.radius_km); }

} // namespace ocpaudit
