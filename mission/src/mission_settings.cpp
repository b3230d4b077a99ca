#include "ocpaudit/mission/mission_settings.hpp"

namespace ocpaudit {

mission_settings default_mission_settings()
{
    mission_settings s;
    for (const auto& b : builtin_bodies()) {
        body circular = b;
        circular.e = circular.inclination = circular.raan = circular.arg_periapsis = 0.0;
        s.bodies[b.name] = circular;
    }
    return s;
}

const body* find_body(const mission_settings& settings, const std::string& name)
{
    const auto it = settings.bodies.find(name);
    return it == settings.bodies.end() ? nullptr : &it->second;
}

periapsis_limits limits_for(const mission_settings& settings, const std::string& name)
{
    const auto it = settings.periapsis.find(name);
    return it == settings.periapsis.end() ? periapsis_limits{} : it->second;
}

} // namespace ocpaudit
