#include "ocpaudit/checks/audit.hpp"

#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>

namespace ocpaudit {

const char* to_string(costate_source source)
{
    switch (source) {
    case costate_source::file: return "file";
    case costate_source::reconstructed: return "reconstructed";
    case costate_source::none: return "none";
    }
    return "?";
}

namespace {

/// The phases without costates reconstructed (costate_reconstruction.hpp) into
/// report.reconstructions and report.costates; the solution with them, or
/// nullptr when nothing was reconstructed.
std::shared_ptr<const solution> reconstruct_missing_costates(const solution& sol, const model& m,
                                                             const audit_settings& settings,
                                                             interpolant_kind primary, audit_report& report)
{
    report.reconstructions.assign(sol.phases.size(), std::nullopt);
    report.costates.assign(sol.phases.size(), costate_source::none);
    for (std::size_t p = 0; p < sol.phases.size(); ++p)
        if (sol.phases[p].costates) report.costates[p] = costate_source::file;
    if (!settings.reconstruct_costates) return nullptr;
    costate_reconstruction_settings rs;
    rs.integrator = settings.integrators.front();
    // NOTE: the controls between the nodes as the verdict reconstructs them; an
    // explicit steering verdict would need the costates being sought: lagrange then.
    rs.controls = primary == interpolant_kind::steering ? interpolant_kind::lagrange : primary;
    rs.hamiltonian_zero = !settings.time_dependent_events;
    std::shared_ptr<solution> out;
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        if (sol.phases[p].costates) continue;
        const std::vector<double> bounds = restart_step_bounds(sol, p, rs.integrator);
        auto r = reconstruct_phase_costates(m, sol.phases[p], sol.cost, rs, bounds);
        if (r.success) {
            if (!out) out = std::make_shared<solution>(sol);
            out->phases[p].costates = r.costates;
            report.costates[p] = costate_source::reconstructed;
        }
        report.reconstructions[p] = std::move(r);
    }
    return out;
}

/// A check that read reconstructed costates says so; an ill-posed or failed
/// reconstruction turns its pass into inconclusive (the costates were one guess of many).
void mark_reconstructed(check_result& c, const audit_report& report, double uncertainty_threshold)
{
    std::vector<std::size_t> used, doubtful;
    for (std::size_t p = 0; p < report.reconstructions.size(); ++p) {
        const auto& r = report.reconstructions[p];
        if (!r) continue;
        if (r->success) used.push_back(p);
        if (!well_posed(*r, uncertainty_threshold)) doubtful.push_back(p);
    }
    if (used.empty() && doubtful.empty()) return;
    std::string note = used.empty() ? "" : fmt::format("costates reconstructed (phase {})", fmt::join(used, ", "));
    if (!doubtful.empty()) {
        note += fmt::format("{}reconstruction ill-posed or failed (phase {}): see costate_reconstruction",
                            note.empty() ? "" : "; ", fmt::join(doubtful, ", "));
        if (c.status == check_status::pass) c.status = check_status::inconclusive;
    }
    c.detail = c.detail.empty() ? note : c.detail + "; " + note;
}

} // namespace

Eigen::VectorXd audit_report::propagated_final_state() const
{
    const propagation_record* last = nullptr;
    const int last_phase = flown.empty() ? -1 : static_cast<int>(flown.size()) - 1;
    const interpolant_kind kind = flown.empty() ? interpolant : flown.back();
    const integrator_kind reference = propagations.empty() ? integrator_kind::odeint_rkf78
                                                           : propagations.front().integrator.kind;
    for (const auto& r : propagations)
        if (r.interpolant == kind && r.integrator.kind == reference && (last_phase < 0 || r.phase == last_phase)
            && (!last || r.phase > last->phase))
            last = &r;
    if (!last || !last->success)
        return Eigen::VectorXd::Constant(static_cast<Eigen::Index>(state_names.size()),
                                         std::numeric_limits<double>::quiet_NaN());
    return last->states.row(last->states.rows() - 1).transpose();
}

audit_report run_audit(const solution& sol, const model& m, const audit_settings& settings)
{
    if (settings.integrators.empty()) throw input_error("audit settings: found no integrator, expected at least one");
    const auto all_costates = [](const solution& s) {
        return std::all_of(s.phases.begin(), s.phases.end(), [](const phase& p) { return p.costates.has_value(); });
    };
    audit_report report;
    report.state_names = m.state_names();
    // NOTE: auto picks by the file's own costates: a primal-only file keeps its
    // lagrange verdict under --reconstruct-costates (steering only when asked).
    report.interpolant =
        settings.interpolant.value_or(all_costates(sol) ? interpolant_kind::steering : interpolant_kind::lagrange);
    report.with_reconstructed_costates = reconstruct_missing_costates(sol, m, settings, report.interpolant, report);
    const solution& checked = report.with_reconstructed_costates ? *report.with_reconstructed_costates : sol;
    const bool costates = all_costates(checked);
    if (report.interpolant == interpolant_kind::steering && !costates)
        throw input_error(sol.source + ": found no costates, expected costates for the steering interpolant");

    std::vector<std::unique_ptr<integrator>> integrators;
    for (const auto& s : settings.integrators) integrators.push_back(make_integrator(s));

    interpolant_cache controls(m);
    std::vector<interpolant_kind> kinds{report.interpolant};
    for (auto k : settings.compared_interpolants)
        if (k != report.interpolant && (k != interpolant_kind::steering || costates)) kinds.push_back(k);

    for (std::size_t p = 0; p < checked.phases.size(); ++p) {
        const phase& ph = checked.phases[p];
        for (auto kind : kinds) {
            const control_interpolant& u = controls.get(ph, kind);
            const bool all = kind == report.interpolant || settings.full_matrix;
            for (std::size_t i = 0; i < (all ? integrators.size() : 1); ++i) {
                const std::vector<double> bounds = restart_step_bounds(checked, p, integrators[i]->settings());
                report.propagations.push_back(
                    propagate_record(m, ph, static_cast<int>(p), u, *integrators[i], bounds));
            }
        }
    }

    // The feasibility witnesses' further records (the other integrators of a
    // witness that is not the verdict's interpolant), added to the report.
    std::vector<propagation_record> witnesses;
    const std::function<std::vector<propagation_record>(int, interpolant_kind)> every_integrator =
        [&](int p, interpolant_kind kind) {
            const phase& ph = checked.phases[static_cast<std::size_t>(p)];
            const control_interpolant& u = controls.get(ph, kind);
            std::vector<propagation_record> out;
            for (const auto& integ : integrators) {
                const auto made = std::find_if(report.propagations.begin(), report.propagations.end(), [&](const auto& r) {
                    return r.phase == p && r.interpolant == kind && r.integrator.kind == integ->settings().kind;
                });
                if (made != report.propagations.end()) {
                    out.push_back(*made);
                    continue;
                }
                const std::vector<double> bounds =
                    restart_step_bounds(checked, static_cast<std::size_t>(p), integ->settings());
                out.push_back(propagate_record(m, ph, p, u, *integ, bounds));
                witnesses.push_back(out.back());
            }
            return out;
        };
    // The feasibility witnesses, chosen before the checks so that every check
    // flies each phase the way feasibility judged it.
    const bool steering_agrees =
        costates && check_steering_law(checked, m, settings.thresholds.steering_law_deg).status == check_status::pass;
    const feasibility_inputs inputs{report.propagations, report.interpolant, settings.interpolant.has_value(),
                                    steering_agrees, integrators.front()->settings().kind, every_integrator};
    const std::vector<phase_witness> chosen = feasibility_witnesses(inputs, report.state_names, settings.thresholds);
    report.flown.assign(checked.phases.size(), report.interpolant);
    for (const auto& w : chosen) report.flown.at(static_cast<std::size_t>(w.phase)) = w.kind;
    for (auto& r : witnesses) report.propagations.push_back(std::move(r));
    const node_check_context context{checked,
                                     m,
                                     settings,
                                     report.interpolant,
                                     report.state_names,
                                     *integrators.front(),
                                     report.reconstructions,
                                     chosen,
                                     report.flown,
                                     controls};
    const double uncertainty = get_threshold(settings.thresholds, "costate_uncertainty");
    const bool steering_flown =
        std::find(report.flown.begin(), report.flown.end(), interpolant_kind::steering) != report.flown.end();
    for (const auto& check : node_checks()) {
        report.checks.push_back(check.run(context));
        // NOTE: feasibility and control_bounds read the costates too when the verdict
        // steers, and feasibility when a phase's judging witness is the steering one.
        if (check.reads_costates
            || (report.interpolant == interpolant_kind::steering
                && (check.name == "feasibility" || check.name == "control_bounds"))
            || (check.name == "feasibility" && steering_flown))
            mark_reconstructed(report.checks.back(), report, uncertainty);
    }
    report.verdict = overall_verdict(report.checks);
    return report;
}

} // namespace ocpaudit
