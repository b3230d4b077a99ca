// The "json" format: the report a CI reads (README.md, "JSON report"), from the
// document alone. Non-finite numbers are written as null.
// NOTE: subtrees go into their parents by std::move: an initializer list makes a
// deep copy of what it is given as an lvalue, and a batch's --jsonl renders every
// file's report.

#include "ocpaudit/reports/renderers.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <utility>

namespace ocpaudit {

namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json optional_number(const std::optional<double>& v) { return v ? number(*v) : json(nullptr); }

json vector(const std::vector<double>& v)
{
    json a = json::array();
    for (double x : v) a.push_back(number(x));
    return a;
}

json provenance(const audit_document& doc)
{
    const report_provenance& p = doc.provenance;
    json out{{"ocpaudit_version", p.ocpaudit_version}, {"input_file", p.input_file}, {"input_sha256", p.input_sha256}};
    if (!p.case_file.empty()) out["case_file"] = p.case_file;
    if (!doc.settings) return out;
    const settings_summary& s = *doc.settings;
    json integrators = json::array();
    for (const auto& i : s.integrators)
        integrators.push_back({{"kind", i.kind},
                               {"rel_tol", i.rel_tol},
                               {"abs_tol", i.abs_tol},
                               {"max_step", i.max_step},
                               {"node_to_node", i.node_to_node}});
    json thresholds = json::object();
    for (const auto& [name, value] : s.thresholds) thresholds[name] = value;
    out["settings"] = {{"integrators", std::move(integrators)},
                       {"interpolant", s.interpolant},
                       {"compared_interpolants", s.compared_interpolants},
                       {"full_matrix", s.full_matrix},
                       {"samples_per_interval", s.samples_per_interval},
                       {"time_budget_s", s.time_budget_seconds},
                       {"thresholds", std::move(thresholds)}};
    return out;
}

json solution_json(const solution_summary& sol)
{
    json phases = json::array();
    for (const auto& ph : sol.phases)
        phases.push_back({{"name", ph.name}, {"nodes", ph.nodes}, {"t0", ph.t0}, {"tf", ph.tf},
                          {"costates", ph.costates}, {"costates_source", ph.costates_source},
                          {"hamiltonian", ph.hamiltonian}, {"representation", ph.representation}});
    return {{"model", sol.model}, {"cost", sol.cost}, {"producer", sol.producer},
            {"parameters", sol.parameters}, {"static_parameters", sol.static_parameters},
            {"costates", sol.costates},     {"phases", std::move(phases)}};
}

json mission_json(const mission_section& mission)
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
        for (const auto& k : c.knots)
            knots.push_back({{"kind", k.kind}, {"body", k.body}, {"rule", k.rule}, {"applied", k.applied},
                             {"jump_error", vector(k.jump_error)}, {"turn_angle", number(k.turn_angle)},
                             {"time_gap", number(k.time_gap)}});
        chained.push_back({{"mode", c.mode}, {"applicable", c.applicable}, {"success", c.success},
                           {"message", c.message}, {"final_error", number(c.final_error)}, {"misses", std::move(misses)},
                           {"knots", std::move(knots)}, {"steps", c.steps}, {"rhs_calls", c.rhs_calls}});
    }
    json cyclic = json::array();
    for (const auto& r : mission.cyclic)
        cyclic.push_back({{"name", r.name}, {"unit", r.unit}, {"initial", number(r.initial)},
                          {"final_solution", number(r.final_solution)}, {"final_propagated", number(r.final_propagated)},
                          {"error", number(r.error)}, {"percent", number(r.percent)}});
    json out{{"encounters", std::move(encounters)}, {"chained", std::move(chained)}, {"cyclic", std::move(cyclic)}};
    if (mission.attribution) {
        const auto& a = *mission.attribution;
        json phases = json::array(), knots = json::array();
        for (const auto& v : a.phase_contributions) phases.push_back(vector(v));
        for (const auto& v : a.knot_contributions) knots.push_back(vector(v));
        out["attribution"] = {{"success", a.success}, {"message", a.message}, {"actual", vector(a.actual)},
                              {"predicted", vector(a.predicted)}, {"phase_contributions", std::move(phases)},
                              {"knot_contributions", std::move(knots)}};
    }
    return out;
}

json report_json(const audit_document& doc)
{
    if (doc.error) {
        const json out{{"verdict", "error"}, {"error", *doc.error}, {"checks", json::array()},
                       {"provenance", provenance(doc)}};
        return out;
    }
    json checks = json::array();
    for (const auto& c : doc.checks)
        checks.push_back({{"name", c.name}, {"status", to_string(c.status)}, {"value", number(c.value)},
                          {"threshold", number(c.threshold)}, {"unit", c.unit}, {"where", c.where},
                          {"detail", c.detail}});
    json props = json::array();
    for (const auto& r : doc.propagations) {
        json mse = json::object(), max = json::object();
        for (std::size_t j = 0; j < doc.state_names.size(); ++j) {
            const auto& n = doc.state_names[j];
            mse[n] = number(r.mean_square_error.at(j));
            max[n] = {{"value", number(r.max_error.at(j))}, {"node", r.max_error_node.at(j)}};
        }
        props.push_back({{"phase", r.phase}, {"integrator", r.integrator}, {"interpolant", r.interpolant},
                         {"success", r.success}, {"message", r.message}, {"steps", r.steps},
                         {"rhs_calls", r.rhs_calls}, {"mean_square_error", std::move(mse)}, {"max_error", std::move(max)}});
    }
    json out{{"verdict", doc.verdict_name()},
             {"interpolant", doc.interpolant},
             {"checks", std::move(checks)},
             {"propagations", std::move(props)},
             {"provenance", provenance(doc)}};
    if (doc.solution) out["solution"] = solution_json(*doc.solution);
    if (doc.mission) out["mission"] = mission_json(*doc.mission);
    return out;
}

} // namespace

std::string render_json(const audit_document& doc) { return report_json(doc).dump(2) + "\n"; }

// NOTE: the same document as render_json's, on one line (JSON Lines: a batch's
// --jsonl writes one per file), so it lives beside it rather than in a file of its own.
std::string render_jsonl(const audit_document& doc) { return report_json(doc).dump() + "\n"; }

} // namespace ocpaudit
