#include "ocpaudit/checks/audit.hpp"

#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/core/input_error.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>

namespace ocpaudit {

Eigen::VectorXd audit_report::propagated_final_state() const
{
    const propagation_record* last = nullptr;
    for (const auto& r : propagations)
        if (r.interpolant == interpolant && (!last || r.phase > last->phase)) last = &r;
    if (!last || !last->success)
        return Eigen::VectorXd::Constant(static_cast<Eigen::Index>(state_names.size()),
                                         std::numeric_limits<double>::quiet_NaN());
    return last->states.row(last->states.rows() - 1).transpose();
}

audit_report run_audit(const solution& sol, const model& m, const audit_settings& settings)
{
    if (settings.integrators.empty()) throw input_error("audit settings: found no integrator, expected at least one");
    const bool costates = std::all_of(sol.phases.begin(), sol.phases.end(), [](const phase& p) { return p.costates; });
    audit_report report;
    report.state_names = m.state_names();
    report.interpolant = settings.interpolant.value_or(costates ? interpolant_kind::steering : interpolant_kind::lagrange);
    if (report.interpolant == interpolant_kind::steering && !costates)
        throw input_error(sol.source + ": found no costates, expected costates for the steering interpolant");

    std::vector<std::unique_ptr<integrator>> integrators;
    for (const auto& s : settings.integrators) integrators.push_back(make_integrator(s));

    std::vector<interpolant_kind> kinds{report.interpolant};
    for (auto k : settings.compared_interpolants)
        if (k != report.interpolant && (k != interpolant_kind::steering || costates)) kinds.push_back(k);

    std::vector<propagation_record> primary;
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const phase& ph = sol.phases[p];
        for (auto kind : kinds) {
            const auto controls = make_control_interpolant(kind, ph, m);
            const bool all = kind == report.interpolant || settings.full_matrix;
            for (std::size_t i = 0; i < (all ? integrators.size() : 1); ++i) {
                const std::vector<double> bounds = restart_step_bounds(sol, p, integrators[i]->settings());
                report.propagations.push_back(
                    propagate_record(m, ph, static_cast<int>(p), *controls, *integrators[i], bounds));
                if (kind == report.interpolant) primary.push_back(report.propagations.back());
            }
        }
    }

    // The feasibility witnesses' further records, added to the report after the checks.
    std::vector<propagation_record> witnesses;
    const std::function<std::vector<propagation_record>(int, interpolant_kind)> every_integrator =
        [&](int p, interpolant_kind kind) {
            const phase& ph = sol.phases[static_cast<std::size_t>(p)];
            const auto controls = make_control_interpolant(kind, ph, m);
            std::vector<propagation_record> out;
            for (const auto& integ : integrators) {
                const auto made = std::find_if(report.propagations.begin(), report.propagations.end(), [&](const auto& r) {
                    return r.phase == p && r.interpolant == kind && r.integrator.kind == integ->settings().kind;
                });
                if (made != report.propagations.end()) {
                    out.push_back(*made);
                    continue;
                }
                const std::vector<double> bounds = restart_step_bounds(sol, static_cast<std::size_t>(p), integ->settings());
                out.push_back(propagate_record(m, ph, p, *controls, *integ, bounds));
                witnesses.push_back(out.back());
            }
            return out;
        };
    const node_check_context context{sol,     m, settings, report.interpolant, primary, report.propagations,
                                     every_integrator, report.state_names, *integrators.front()};
    for (const auto& check : node_checks()) report.checks.push_back(check.run(context));
    for (auto& r : witnesses) report.propagations.push_back(std::move(r));
    report.verdict = overall_verdict(report.checks);
    return report;
}

} // namespace ocpaudit
