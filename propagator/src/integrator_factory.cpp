#include "ocpaudit/propagator/integrator.hpp"

#include "arkode_integrator.hpp"
#include "cvode_integrator.hpp"
#include "odeint_integrator.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace ocpaudit {

namespace {
constexpr std::array<std::pair<integrator_kind, const char*>, 6> integrator_names{{
    {integrator_kind::odeint_dopri5, "odeint-dopri5"},
    {integrator_kind::odeint_rkf78, "odeint-rkf78"},
    {integrator_kind::odeint_bulirsch_stoer, "odeint-bulirsch-stoer"},
    {integrator_kind::cvode_adams, "cvode-adams"},
    {integrator_kind::cvode_bdf, "cvode-bdf"},
    {integrator_kind::arkode_erk8, "arkode-erk8"},
}};
} // namespace

const char* to_string(integrator_kind kind)
{
    for (const auto& [k, name] : integrator_names)
        if (k == kind) return name;
    return "unknown-integrator";
}

std::optional<integrator_kind> integrator_kind_from_string(const std::string& text)
{
    for (const auto& [k, name] : integrator_names)
        if (text == name) return k;
    return std::nullopt;
}

std::vector<integrator_kind> all_integrator_kinds()
{
    std::vector<integrator_kind> kinds;
    for (const auto& entry : integrator_names) kinds.push_back(entry.first);
    return kinds;
}

std::unique_ptr<integrator> make_integrator(const integrator_settings& settings)
{
    if (!(settings.rel_tol > 0.0) || !std::isfinite(settings.rel_tol))
        throw std::invalid_argument(
            fmt::format("integrator_settings.rel_tol: found {}, expected a finite value > 0", settings.rel_tol));
    if (!(settings.abs_tol > 0.0) || !std::isfinite(settings.abs_tol))
        throw std::invalid_argument(
            fmt::format("integrator_settings.abs_tol: found {}, expected a finite value > 0", settings.abs_tol));
    if (!(settings.max_step >= 0.0) || !std::isfinite(settings.max_step))
        throw std::invalid_argument(fmt::format(
            "integrator_settings.max_step: found {}, expected a finite value >= 0 (0: no limit)", settings.max_step));
    switch (settings.kind) {
    case integrator_kind::odeint_dopri5:
    case integrator_kind::odeint_rkf78:
    case integrator_kind::odeint_bulirsch_stoer:
        return std::make_unique<detail::odeint_integrator>(settings);
    case integrator_kind::cvode_adams:
    case integrator_kind::cvode_bdf:
        return std::make_unique<detail::cvode_integrator>(settings);
    case integrator_kind::arkode_erk8:
        return std::make_unique<detail::arkode_integrator>(settings);
    }
    throw std::invalid_argument(
        fmt::format("integrator_settings.kind: found {}, expected a known integrator_kind",
                    static_cast<int>(settings.kind)));
}

} // namespace ocpaudit
