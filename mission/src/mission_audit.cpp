#include "ocpaudit/mission/mission_audit.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/mission/body_constants.hpp"

#include <array>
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

/// r, z, V, y of a polar state at time t; z against the launch body started at theta0 at t0.
std::array<double, 4> cycle_quantities(const Eigen::VectorXd& x, double t, double theta0, double t0, double n_body)
{
    const double z = std::remainder(x(1) - (theta0 + n_body * (t - t0)), 2.0 * units::pi);
    return {x(0), units::rad_to_deg(z), std::hypot(x(2), x(3)) * units::vu_km_s(),
            units::rad_to_deg(std::atan2(x(3), x(2)))};
}

std::vector<cyclic_row> cyclic_table(const solution& sol, const Eigen::VectorXd& propagated_final,
                                     const mission_settings& settings)
{
    const body_constants* body = find_body(settings, settings.launch_body);
    const double n_body = body ? body_mean_motion(*body, settings.mu_sun) : std::numeric_limits<double>::quiet_NaN();
    const phase& first = sol.phases.front();
    const phase& last = sol.phases.back();
    const Eigen::VectorXd x0 = first.states.row(0).transpose();
    const Eigen::VectorXd xf = last.states.row(last.nodes() - 1).transpose();
    const double t0 = first.t0(), tf = last.tf();
    const auto a = cycle_quantities(x0, t0, x0(1), t0, n_body);
    const auto b = cycle_quantities(xf, tf, x0(1), t0, n_body);
    const auto c = cycle_quantities(propagated_final, tf, x0(1), t0, n_body);
    const std::array<const char*, 4> names{"r", "z", "V", "y"}, unit{"DU", "deg", "km/s", "deg"};
    std::vector<cyclic_row> rows;
    for (std::size_t i = 0; i < 4; ++i) {
        const double error = c[i] - a[i];
        rows.push_back({names[i], unit[i], a[i], b[i], c[i], error,
                        a[i] == 0.0 ? std::numeric_limits<double>::quiet_NaN() : 100.0 * error / std::abs(a[i])});
    }
    return rows;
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
    const std::map<std::string, double> body_radii = radii_km(settings);
    for (auto mode : {jump_mode::file_delta_v, jump_mode::physical_turn}) {
        chained_record rec;
        rec.mode = mode;
        const chain_settings chain = chain_for(settings, mode);
        try {
            rec.result = propagate_chained(m, sol, controls.view, integrator, chain);
            rec.misses = encounter_misses(m, sol, controls.view, integrator, chain, rec.result, body_radii);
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
        if (mode == jump_mode::file_delta_v && rec.result.success && settings.cyclic)
            out.cyclic = cyclic_table(sol, last.row(last.rows() - 1).transpose(), settings);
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
