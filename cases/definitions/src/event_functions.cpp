#include "ocpaudit/cases/event_functions.hpp"

#include "ocpaudit/core/orbit.hpp"

#include <muParser.h>

#include <array>

namespace ocpaudit {

namespace {

using orbit = event_functions::orbit;

const orbit& of(void* data) { return *static_cast<const orbit*>(data); }

template <int component>
double position(void* data, double nu)
{
    return state_at_true_anomaly(of(data).b, nu, of(data).mu_sun).position(component);
}

template <int component>
double velocity(void* data, double nu)
{
    return state_at_true_anomaly(of(data).b, nu, of(data).mu_sun).velocity(component);
}

double distance(void* data, double nu) { return state_at_true_anomaly(of(data).b, nu, of(data).mu_sun).position.norm(); }

double anomaly(void* data, double nu0, double dt) { return true_anomaly_after(of(data).b, nu0, dt, of(data).mu_sun); }

using unary = double (*)(void*, double);

struct unary_function {
    const char* suffix;
    unary f;
};

constexpr std::array<unary_function, 7> unary_functions{{
    {"_x", &position<0>},
    {"_y", &position<1>},
    {"_z", &position<2>},
    {"_vx", &velocity<0>},
    {"_vy", &velocity<1>},
    {"_vz", &velocity<2>},
    {"_r", &distance},
}};

constexpr const char* anomaly_suffix = "_anomaly";

} // namespace

event_functions::event_functions() : m_orbits(std::make_shared<std::deque<orbit>>()) {}

std::vector<std::string> event_functions::names_of(const std::string& body_name)
{
    std::vector<std::string> out;
    for (const auto& u : unary_functions) out.push_back(body_name + u.suffix);
    out.push_back(body_name + anomaly_suffix);
    return out;
}

void event_functions::add_body(const body& b, double mu_sun)
{
    m_orbits->push_back({b, mu_sun});
    for (auto& name : names_of(b.name)) m_names.push_back(std::move(name));
}

void event_functions::define_on(mu::ParserBase& parser) const
{
    for (auto& o : *m_orbits) {
        void* data = &o;
        for (const auto& u : unary_functions) parser.DefineFunUserData(o.b.name + u.suffix, u.f, data);
        parser.DefineFunUserData(o.b.name + anomaly_suffix, &anomaly, data);
    }
}

} // namespace ocpaudit
