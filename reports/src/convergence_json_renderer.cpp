// The "json" convergence format: the problem, every point (N, tf, final state,
// the three error figures, verdict), every series with both fits (rate, log
// constant, RMS residual in log e, points), the better one and its note, the
// limit of tf with both extrapolations and the method, the notes. Numbers as
// nlohmann writes them (shortest round trip); non-finite ones null.

#include "ocpaudit/reports/convergence_study.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace ocpaudit {

namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json fit_json(const std::optional<rate_fit>& f)
{
    if (!f) return nullptr;
    return {{"rate", number(f->rate)}, {"log_constant", number(f->log_constant)},
            {"rms_residual", number(f->rms_residual)}, {"points", f->points}};
}

} // namespace

std::string render_convergence_json(const convergence_study& s)
{
    json points = json::array();
    for (const auto& p : s.points) {
        json state = json::object();
        for (std::size_t i = 0; i < p.final_state.size() && i < s.state_names.size(); ++i)
            state[s.state_names[i]] = number(p.final_state[i]);
        points.push_back({{"input_file", p.input_file}, {"nodes", p.nodes}, {"verdict", p.verdict},
                          {"tf", number(p.tf)}, {"final_state", state}, {"feasibility", number(p.feasibility)},
                          {"feasibility_status", p.feasibility_status},
                          {"hamiltonian_spread", number(p.hamiltonian_spread)},
                          {"steering_law", number(p.steering_law)}});
    }
    json series = json::array();
    for (const auto& r : s.series) {
        json n = json::array(), v = json::array();
        for (double x : r.nodes) n.push_back(x);
        for (double x : r.values) v.push_back(number(x));
        series.push_back({{"quantity", r.quantity}, {"unit", r.unit}, {"nodes", n}, {"values", v},
                          {"spectral", fit_json(r.spectral)}, {"algebraic", fit_json(r.algebraic)},
                          {"better", r.better}, {"note", r.note}, {"fitted_points", r.fitted},
                          {"floor_from_nodes", r.floor_from ? json(*r.floor_from) : json()},
                          {"floor", r.floor_from ? number(r.floor) : json()}});
    }
    json units = json::object();
    for (std::size_t i = 0; i < s.state_names.size() && i < s.state_units.size(); ++i) units[s.state_names[i]] = s.state_units[i];
    const json out{{"problem", {{"model", s.model}, {"cost", s.cost}, {"phases", s.phases}, {"case_file", s.case_file},
                                {"state_units", units}}},
                   {"points", points},
                   {"series", series},
                   {"tf_limit", {{"available", s.tf_limit.available}, {"value", number(s.tf_limit.value)},
                                 {"spectral", number(s.tf_limit.spectral)}, {"algebraic", number(s.tf_limit.algebraic)},
                                 {"method", s.tf_limit.method}}},
                   {"notes", s.notes}};
    return out.dump(2) + "\n";
}

} // namespace ocpaudit
