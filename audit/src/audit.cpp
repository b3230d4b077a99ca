#include "ocpaudit/audit/audit.hpp"

#include "plot_collection.hpp"

#include "ocpaudit/cases/check_event_constraints.hpp"
#include "ocpaudit/checks/audit.hpp"
#include "ocpaudit/core/node_sets.hpp"
#include "ocpaudit/mission/mission_audit.hpp"
#include "ocpaudit/propagator/time_budget.hpp"

#include <fmt/format.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <optional>
#include <utility>

namespace ocpaudit {

namespace {

std::vector<double> values(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

solution_summary summarize(const solution& sol, const std::vector<costate_source>& sources)
{
    solution_summary out{sol.model, to_string(sol.cost), sol.producer, sol.parameters, {}, "file", sol.static_parameters};
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        const costate_source source = p < sources.size() ? sources[p]
                                      : ph.costates             ? costate_source::file
                                                                : costate_source::none;
        out.phases.push_back({ph.name, static_cast<long>(ph.nodes()), ph.t0(), ph.tf(), ph.costates.has_value(),
                              ph.hamiltonian.has_value(), to_string(source), represent(ph).describe()});
        if (source == costate_source::reconstructed) out.costates = to_string(source);
        else if (source == costate_source::none && out.costates == "file") out.costates = to_string(source);
    }
    return out;
}

propagation_entry entry_of(const propagation_record& r)
{
    propagation_entry e;
    e.phase = r.phase;
    e.integrator = to_string(r.integrator.kind);
    e.interpolant = to_string(r.interpolant);
    e.success = r.success;
    e.message = r.message;
    e.steps = r.stats.steps;
    e.rhs_calls = r.stats.rhs_calls;
    e.mean_square_error = values(r.mean_square_error);
    e.max_error = values(r.max_error);
    e.max_error_node.assign(r.max_error_node.data(), r.max_error_node.data() + r.max_error_node.size());
    return e;
}

mission_section section_of(const mission_audit& mission)
{
    mission_section out;
    for (const auto& e : mission.encounters)
        out.encounters.push_back({e.knot, e.body, e.vinf_km_s, e.vinf_minus_km_s, e.vinf_plus_km_s,
                                  e.periapsis_body_radii, e.turn_angle_deg, e.time_to_body_months, e.detail});
    for (const auto& c : mission.chained) {
        chain_entry chain;
        chain.mode = to_string(c.mode);
        chain.applicable = c.applicable;
        chain.success = c.result.success;
        chain.message = c.message;
        chain.final_error = c.final_error;
        chain.steps = c.result.stats.steps;
        chain.rhs_calls = c.result.stats.rhs_calls;
        for (const auto& m : c.misses)
            chain.misses.push_back({m.knot, m.body, m.success, m.message, m.knot_time, m.distance_du, m.distance_km,
                                    m.distance_body_radii, m.closest_approach_time, m.closest_approach_km,
                                    m.closest_approach_body_radii});
        for (const auto& k : c.result.knots)
            chain.knots.push_back(
                {to_string(k.kind), k.body, k.rule, k.applied, values(k.jump_error), k.turn_angle, k.time_gap});
        out.chained.push_back(std::move(chain));
    }
    for (const auto& r : mission.cyclic)
        out.cyclic.push_back({r.name, r.unit, r.initial, r.final_solution, r.final_propagated, r.error, r.percent});
    if (mission.attribution) {
        const auto& a = *mission.attribution;
        attribution_entry e{a.success, a.message, values(a.actual), values(a.predicted), {}, {}};
        for (const auto& v : a.phase_contributions) e.phase_contributions.push_back(values(v));
        for (const auto& v : a.knot_contributions) e.knot_contributions.push_back(values(v));
        out.attribution = std::move(e);
    }
    return out;
}

/// The bodies whose orbits the trajectory views draw: the case's, then any other
/// a knot names, with the elements the mission checks read (the case's, else
/// the circular coplanar defaults).
std::vector<body> orbit_bodies(const solution& sol, const case_definition* the_case)
{
    const mission_settings settings = the_case ? the_case->mission : default_mission_settings();
    std::vector<std::string> names;
    if (the_case)
        for (const auto& b : the_case->bodies) names.push_back(b.name);
    for (const auto& k : sol.knots)
        if (!k.body.empty() && std::find(names.begin(), names.end(), k.body) == names.end()) names.push_back(k.body);
    std::vector<body> out;
    for (const auto& name : names)
        if (const body* b = find_body(settings, name)) out.push_back(*b);
    return out;
}

} // namespace

audit_settings settings_for_case(const case_definition& the_case, audit_settings base)
{
    for (const auto& [name, value] : the_case.thresholds) set_threshold(base.thresholds, name, value);
    if (the_case.program && the_case.program->depends_on_time()) base.time_dependent_events = true;
    return base;
}

namespace {

/// An audit whose time budget ran out: every check it made is inconclusive,
/// whatever it found (a propagation cut short proves nothing, and a node check
/// is not reported apart from the rest), and the check time_budget says why.
void budget_spent(std::vector<check_result>& checks, double budget, double elapsed)
{
    for (auto& c : checks) {
        if (c.status == check_status::skipped) continue;
        c.detail = fmt::format("not judged: the audit's time budget ran out ({} would have been {}); {}", c.name,
                               to_string(c.status), c.detail);
        c.status = check_status::inconclusive;
    }
    checks.insert(checks.begin(),
                  {"time_budget", check_status::inconclusive, elapsed, budget, "s", "the audit",
                   fmt::format("the propagations were stopped when the audit had run {:.3g} s of its {:g} s budget "
                               "(--time-budget); every check is inconclusive",
                               elapsed, budget)});
}

} // namespace

audit_document audit(const solution& sol, const model& m, const case_definition* the_case,
                     const audit_settings& settings)
{
    const auto start = std::chrono::steady_clock::now();
    const time_budget_scope budget(settings.time_budget_seconds);
    audit_report report = run_audit(sol, m, settings);
    std::vector<check_result> checks = std::move(report.checks);
    // NOTE: the mission audit reconstructs each phase's controls with the
    // interpolant that witnessed its feasibility (report.flown), which reads the
    // costates when it steers: the reconstructed ones, if any.
    const solution& checked = report.with_reconstructed_costates ? *report.with_reconstructed_costates : sol;

    // Knots, swingbys and the chained propagation: for every multi-phase
    // solution, and for a case that declares mission limits (e.g. launch).
    std::optional<mission_audit> mission;
    if (sol.phases.size() > 1 || (the_case && the_case->has_mission_section)) {
        mission_settings mission_of_case = the_case ? the_case->mission : default_mission_settings();
        if (the_case) mission_of_case.event_knots = knots_named_by_events(*the_case, checked);
        mission = run_mission_audit(checked, m, settings.integrators.front(), report.flown, mission_of_case,
                                    settings.thresholds.feasibility);
        checks.insert(checks.end(), mission->checks.begin(), mission->checks.end());
    }
    if (the_case) {
        // NOTE: the propagated final state of a multi-phase solution is the
        // chained one (one initial state through every knot, the file's jumps):
        // the restart mode's last phase starts from its own first node.
        Eigen::VectorXd final_state = report.propagated_final_state();
        if (mission && !mission->chained.empty() && mission->chained.front().result.success) {
            const Eigen::MatrixXd& last = mission->chained.front().result.phases.back().states;
            final_state = last.row(last.rows() - 1).transpose();
        }
        for (auto& c : check_case(*the_case, sol, final_state)) checks.push_back(std::move(c));
    }

    audit_document doc;
    doc.settings = summarize(settings);
    doc.solution = summarize(sol, report.costates);
    doc.interpolant = to_string(report.interpolant);
    doc.state_names = report.state_names;
    doc.propagations.reserve(report.propagations.size());
    for (const auto& r : report.propagations) doc.propagations.push_back(entry_of(r));
    if (mission) doc.mission = section_of(*mission);
    if (settings.collect_plot_data)
        doc.plots = detail::collect_plot_data(checked, m, report, settings.integrators.front(), orbit_bodies(sol, the_case));
    if (budget.ran_out())
        budget_spent(checks, settings.time_budget_seconds,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    doc.verdict = overall_verdict(checks);
    doc.checks = std::move(checks);
    return doc;
}

} // namespace ocpaudit
