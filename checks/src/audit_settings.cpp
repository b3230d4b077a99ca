#include "ocpaudit/checks/audit_settings.hpp"

#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace ocpaudit {

namespace {
const threshold_definition& find_threshold(const std::string& name)
{
    if (const auto* t = find_threshold_definition(name)) return *t;
    throw_input_error(fmt::format("threshold '{}'", name), "an unknown name", fmt::format("one of {}", threshold_names()));
}
} // namespace

std::vector<std::string> threshold_names()
{
    std::vector<std::string> names;
    for (const auto& t : registered_thresholds()) names.push_back(t.name);
    return names;
}

void set_threshold(audit_thresholds& thresholds, const std::string& name, double value)
{
    const auto& t = find_threshold(name);
    if (t.member)
        thresholds.*t.member = value;
    else
        thresholds.more[name] = value;
}

double get_threshold(const audit_thresholds& thresholds, const std::string& name)
{
    const auto& t = find_threshold(name);
    if (t.member) return thresholds.*t.member;
    const auto it = thresholds.more.find(name);
    return it == thresholds.more.end() ? t.default_value : it->second;
}

audit_settings default_audit_settings()
{
    audit_settings settings;
    // NOTE: the first integrator is the reference (adjoint, other interpolants);
    // Fehlberg 7(8) is the most accurate per step of the six at these tolerances.
    std::vector<integrator_kind> kinds{integrator_kind::odeint_rkf78};
    for (auto kind : all_integrator_kinds())
        if (kind != integrator_kind::odeint_rkf78) kinds.push_back(kind);
    for (auto kind : kinds) {
        integrator_settings s;
        s.kind = kind;
        settings.integrators.push_back(s);
    }
    settings.compared_interpolants = all_interpolant_kinds();
    return settings;
}

} // namespace ocpaudit
