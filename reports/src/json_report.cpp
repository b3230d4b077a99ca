#include "ocpaudit/reports/json_report.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace ocpaudit {

namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json provenance(const report_context& ctx)
{
    json p{{"ocpaudit_version", ctx.version}, {"input_file", ctx.input_file}, {"input_sha256", ctx.input_sha256}};
    if (!ctx.case_file.empty()) p["case_file"] = ctx.case_file;
    if (!ctx.settings) return p;
    const audit_settings& s = *ctx.settings;
    json integrators = json::array();
    for (const auto& i : s.integrators)
        integrators.push_back({{"kind", to_string(i.kind)},
                               {"rel_tol", i.rel_tol},
                               {"abs_tol", i.abs_tol},
                               {"max_step", i.max_step},
                               {"node_to_node", i.node_to_node}});
    json compared = json::array();
    for (auto k : s.compared_interpolants) compared.push_back(to_string(k));
    json thresholds = json::object();
    for (const auto& name : threshold_names()) thresholds[name] = get_threshold(s.thresholds, name);
    p["settings"] = {{"integrators", integrators},
                     {"interpolant", s.interpolant ? json(to_string(*s.interpolant)) : json("auto")},
                     {"compared_interpolants", compared},
                     {"full_matrix", s.full_matrix},
                     {"samples_per_interval", s.samples_per_interval},
                     {"thresholds", thresholds}};
    return p;
}

json solution_summary(const solution& sol)
{
    json phases = json::array();
    for (const auto& ph : sol.phases)
        phases.push_back({{"name", ph.name}, {"nodes", ph.nodes()}, {"t0", ph.t0()}, {"tf", ph.tf()},
                          {"costates", ph.costates.has_value()}, {"hamiltonian", ph.hamiltonian.has_value()}});
    return {{"model", sol.model}, {"cost", to_string(sol.cost)}, {"producer", sol.producer},
            {"parameters", sol.parameters}, {"phases", phases}};
}

} // namespace

std::string json_report(const audit_report& report, const report_context& context)
{
    json checks = json::array();
    for (const auto& c : report.checks)
        checks.push_back({{"name", c.name}, {"status", to_string(c.status)}, {"value", number(c.value)},
                          {"threshold", number(c.threshold)}, {"unit", c.unit}, {"where", c.where},
                          {"detail", c.detail}});
    json props = json::array();
    for (const auto& r : report.propagations) {
        json mse = json::object(), max = json::object();
        for (std::size_t j = 0; j < report.state_names.size(); ++j) {
            const auto& n = report.state_names[j];
            const auto jj = static_cast<Eigen::Index>(j);
            mse[n] = number(r.mean_square_error(jj));
            max[n] = {{"value", number(r.max_error(jj))}, {"node", r.max_error_node(jj)}};
        }
        props.push_back({{"phase", r.phase}, {"integrator", to_string(r.integrator.kind)},
                         {"interpolant", to_string(r.interpolant)}, {"success", r.success}, {"message", r.message},
                         {"steps", r.stats.steps}, {"rhs_calls", r.stats.rhs_calls}, {"mean_square_error", mse},
                         {"max_error", max}});
    }
    json out{{"verdict", to_string(report.verdict)},
             {"interpolant", to_string(report.interpolant)},
             {"checks", checks},
             {"propagations", props},
             {"provenance", provenance(context)}};
    if (context.sol) out["solution"] = solution_summary(*context.sol);
    return out.dump(2) + "\n";
}

std::string json_error_report(const std::string& message, const report_context& context)
{
    json out{{"verdict", "error"}, {"error", message}, {"checks", json::array()}, {"provenance", provenance(context)}};
    return out.dump(2) + "\n";
}

} // namespace ocpaudit
