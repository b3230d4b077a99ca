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

json vector(const Eigen::VectorXd& v)
{
    json a = json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(number(v(i)));
    return a;
}

json optional_number(const std::optional<double>& v) { return v ? number(*v) : json(nullptr); }

json mission_json(const mission_audit& mission)
{
    json encounters = json::array();
    for (const auto& e : mission.encounters)
        encounters.push_back({{"knot", e.knot}, {"body", e.body}, {"vinf_km_s", number(e.vinf_km_s)},
                              {"vinf_minus_km_s", number(e.vinf_minus_km_s)}, {"vinf_plus_km_s", number(e.vinf_plus_km_s)},
                              {"periapsis_body_radii", number(e.periapsis_body_radii)},
                              {"turn_angle_deg", number(e.turn_angle_deg)},
                              {"time_to_body_months", number(e.time_to_body_months)}, {"detail", e.detail}});
    json chained = json::array();
    for (const auto& c : mission.chained) {
        json misses = json::array();
        for (const auto& m : c.misses)
            misses.push_back({{"knot", m.knot}, {"body", m.body}, {"success", m.success}, {"message", m.message},
                              {"knot_time", number(m.knot_time)}, {"distance_du", number(m.distance_du)},
                              {"distance_km", number(m.distance_km)},
                              {"distance_body_radii", optional_number(m.distance_body_radii)},
                              {"closest_approach_time", number(m.closest_approach_time)},
                              {"closest_approach_km", number(m.closest_approach_km)},
                              {"closest_approach_body_radii", optional_number(m.closest_approach_body_radii)}});
        json knots = json::array();
        for (const auto& k : c.result.knots)
            knots.push_back({{"kind", to_string(k.kind)}, {"body", k.body}, {"rule", k.rule}, {"applied", k.applied},
                             {"jump_error", vector(k.jump_error)}, {"turn_angle", number(k.turn_angle)},
                             {"time_gap", number(k.time_gap)}});
        chained.push_back({{"mode", to_string(c.mode)}, {"applicable", c.applicable}, {"success", c.result.success},
                           {"message", c.message}, {"final_error", number(c.final_error)}, {"misses", misses},
                           {"knots", knots}, {"steps", c.result.stats.steps}, {"rhs_calls", c.result.stats.rhs_calls}});
    }
    json cyclic = json::array();
    for (const auto& r : mission.cyclic)
        cyclic.push_back({{"name", r.name}, {"unit", r.unit}, {"initial", number(r.initial)},
                          {"final_solution", number(r.final_solution)}, {"final_propagated", number(r.final_propagated)},
                          {"error", number(r.error)}, {"percent", number(r.percent)}});
    json out{{"encounters", encounters}, {"chained", chained}, {"cyclic", cyclic}};
    if (mission.attribution) {
        const auto& a = *mission.attribution;
        json phases = json::array(), knots = json::array();
        for (const auto& v : a.phase_contributions) phases.push_back(vector(v));
        for (const auto& v : a.knot_contributions) knots.push_back(vector(v));
        out["attribution"] = {{"success", a.success}, {"message", a.message}, {"actual", vector(a.actual)},
                              {"predicted", vector(a.predicted)}, {"phase_contributions", phases},
                              {"knot_contributions", knots}};
    }
    return out;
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
    if (context.mission) out["mission"] = mission_json(*context.mission);
    return out.dump(2) + "\n";
}

std::string json_error_report(const std::string& message, const report_context& context)
{
    json out{{"verdict", "error"}, {"error", message}, {"checks", json::array()}, {"provenance", provenance(context)}};
    return out.dump(2) + "\n";
}

} // namespace ocpaudit
