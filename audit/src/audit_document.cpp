#include "ocpaudit/audit/audit_document.hpp"

#include "ocpaudit/checks/audit_settings.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ocpaudit {

std::string audit_document::verdict_name() const { return error ? "error" : to_string(verdict); }

const check_result* audit_document::find_check(const std::string& name) const
{
    for (const auto& c : checks)
        if (c.name == name) return &c;
    return nullptr;
}

settings_summary summarize(const audit_settings& s)
{
    settings_summary out;
    for (const auto& i : s.integrators)
        out.integrators.push_back({to_string(i.kind), i.rel_tol, i.abs_tol, i.max_step, i.node_to_node});
    out.interpolant = s.interpolant ? to_string(*s.interpolant) : "auto";
    for (auto k : s.compared_interpolants) out.compared_interpolants.emplace_back(to_string(k));
    out.full_matrix = s.full_matrix;
    out.samples_per_interval = s.samples_per_interval;
    out.time_budget_seconds = s.time_budget_seconds;
    for (const auto& name : threshold_names()) out.thresholds.emplace_back(name, get_threshold(s.thresholds, name));
    return out;
}

std::string time_budget_text(double seconds)
{
    if (std::isnan(seconds)) return "not recorded";
    return seconds > 0.0 ? fmt::format("{:g} s", seconds) : std::string("none");
}

audit_document error_document(std::string message, report_provenance provenance,
                              std::optional<settings_summary> settings)
{
    audit_document doc;
    doc.provenance = std::move(provenance);
    doc.settings = std::move(settings);
    doc.error = std::move(message);
    return doc;
}

} // namespace ocpaudit
