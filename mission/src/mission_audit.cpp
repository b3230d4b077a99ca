#include "ocpaudit/mission/mission_audit.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <cmath>
#include <limits>

namespace ocpaudit {

namespace {

chain_settings chain_for(const mission_settings& settings, jump_mode mode)
{
    chain_settings chain;
    chain.jump = mode;
    chain.central_mu = settings.mu_sun;
    for (const auto& [name, body] : settings.bodies) chain.body_orbit_radius[name] = body.a;
    return chain;
}

std::map<std::string, double> radii_km(const mission_settings& settings)
{
    std::map<std::string, double> radii;
    for (const auto& [name, body] : settings.bodies)
        if (std::isfinite(body.radius_km)) radii[name] = body.radius_km;
    return radii;
}

} // namespace

mission_audit run_mission_audit(const solution& sol, const model& m, const integrator_settings& integrator,
                                interpolant_kind kind, const mission_settings& settings)
{
    mission_audit out;
    out.checks = check_mission(sol, settings);
    if (sol.phases.size() < 2) return out;
    out.encounters = encounter_table(sol, settings);
    const phase_interpolants controls = make_phase_interpolants(kind, sol, m);
    for (auto mode : {jump_mode::file_delta_v, jump_mode::physical_turn}) {
        chained_record rec;
        rec.mode = mode;
        const chain_settings chain = chain_for(settings, mode);
        try {
            rec.result = propagate_chained(m, sol, controls.view, integrator, chain);
            rec.misses = encounter_misses(m, sol, controls.view, integrator, chain, rec.result, radii_km(settings));
        } catch (const input_error& e) {
            // NOTE: physical turns and encounter geometry need a planar polar
            // state; for another model the mode is reported as not applicable.
            rec.applicable = false;
            rec.message = e.what();
            out.chained.push_back(std::move(rec));
            continue;
        }
        rec.message = rec.result.message;
        const Eigen::MatrixXd& last = rec.result.phases.back().states;
        const Eigen::MatrixXd& nodes = sol.phases.back().states;
        rec.final_error = rec.result.success
                              ? (last.row(last.rows() - 1) - nodes.row(nodes.rows() - 1)).cwiseAbs().maxCoeff()
                              : std::numeric_limits<double>::quiet_NaN();
        if (mode == jump_mode::file_delta_v && rec.result.success) {
            try {
                out.attribution = attribute_final_miss(m, sol, controls.view, integrator, chain, rec.result);
            } catch (const input_error& e) {
                out.attribution = miss_attribution{};
                out.attribution->message = e.what();
            }
        }
        out.chained.push_back(std::move(rec));
    }
    return out;
}

} // namespace ocpaudit
