#include "ocpaudit/checks/audit_settings.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <utility>

namespace ocpaudit {

namespace {
using member = double audit_thresholds::*;
const std::vector<std::pair<std::string, member>>& threshold_table()
{
    static const std::vector<std::pair<std::string, member>> table{
        {"feasibility", &audit_thresholds::feasibility},
        {"integrator_agreement", &audit_thresholds::integrator_agreement},
        {"control_bounds", &audit_thresholds::control_bounds},
        {"hamiltonian_spread", &audit_thresholds::hamiltonian_spread},
        {"hamiltonian_zero", &audit_thresholds::hamiltonian_zero},
        {"hamiltonian_file", &audit_thresholds::hamiltonian_file},
        {"second_order", &audit_thresholds::second_order},
        {"steering_law", &audit_thresholds::steering_law_deg},
        {"adjoint", &audit_thresholds::adjoint},
    };
    return table;
}

member find_threshold(const std::string& name)
{
    for (const auto& [n, m] : threshold_table())
        if (n == name) return m;
    throw_input_error(fmt::format("threshold '{}'", name), "an unknown name", fmt::format("one of {}", threshold_names()));
}
} // namespace

std::vector<std::string> threshold_names()
{
    std::vector<std::string> names;
    for (const auto& entry : threshold_table()) names.push_back(entry.first);
    return names;
}

void set_threshold(audit_thresholds& thresholds, const std::string& name, double value)
{
    thresholds.*find_threshold(name) = value;
}

double get_threshold(const audit_thresholds& thresholds, const std::string& name)
{
    return thresholds.*find_threshold(name);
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
