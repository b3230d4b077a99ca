#include "ocpaudit/mission/mission_audit.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/mission/chained_drift.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/mission/swingby.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <limits>

namespace ocpaudit {

namespace {

/// r, z, V, y of the Cartesian state @p c at time t; z against the launch body,
/// at angle @p angle0 (in the ecliptic) at t0 and moving at its mean motion.
std::array<double, 4> cycle_quantities(const cartesian_state& c, double t, double angle0, double t0, double n_body)
{
    const Eigen::Vector3d radial = c.position.normalized();
    const Eigen::Vector3d h = radial.cross(c.velocity);
    // NOTE: the transverse speed signed by the orbit's sense about z, so a planar
    // retrograde state keeps a negative one (y beyond 90 deg), as atan2(v, u) did.
    const double transverse = std::copysign(h.norm(), h.z());
    const double angle = std::atan2(c.position.y(), c.position.x());
    const double z = std::remainder(angle - (angle0 + n_body * (t - t0)), 2.0 * units::pi);
    return {c.position.norm(), units::rad_to_deg(z), c.velocity.norm() * units::vu_km_s(),
            units::rad_to_deg(std::atan2(transverse, radial.dot(c.velocity)))};
}

std::vector<cyclic_row> cyclic_table(const solution& sol, const model& m, const Eigen::VectorXd& propagated_final,
                                     const mission_settings& settings)
{
    const body* body = find_body(settings, settings.launch_body);
    const double n_body = body ? body_mean_motion(*body, settings.mu_sun) : std::numeric_limits<double>::quiet_NaN();
    const phase& first = sol.phases.front();
    const phase& last = sol.phases.back();
    const cartesian_state x0 = cartesian_of(m, first.states.row(0).transpose());
    const cartesian_state xf = cartesian_of(m, last.states.row(last.nodes() - 1).transpose());
    const double t0 = first.t0(), tf = last.tf();
    const double angle0 = std::atan2(x0.position.y(), x0.position.x());
    const auto a = cycle_quantities(x0, t0, angle0, t0, n_body);
    const auto b = cycle_quantities(xf, tf, angle0, t0, n_body);
    const auto c = cycle_quantities(cartesian_of(m, propagated_final), tf, angle0, t0, n_body);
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
                                interpolant_kind kind, const mission_settings& settings, double phase_tolerance)
{
    return run_mission_audit(sol, m, integrator, std::vector<interpolant_kind>(sol.phases.size(), kind), settings,
                             phase_tolerance);
}

mission_audit run_mission_audit(const solution& sol, const model& m, const integrator_settings& integrator,
                                const std::vector<interpolant_kind>& kinds, const mission_settings& settings,
                                double phase_tolerance)
{
    mission_audit out;
    out.checks = check_mission(sol, m, settings);
    if (sol.phases.size() < 2) return out;
    out.encounters = encounter_table(sol, m, settings);
    const phase_interpolants controls = make_phase_interpolants(kinds, sol, m);
    const bool geometry = m.capabilities().geometry;
    for (auto mode : {jump_mode::file_delta_v, jump_mode::physical_turn}) {
        chained_record rec;
        rec.mode = mode;
        if (mode == jump_mode::physical_turn && !geometry) {
            // NOTE: physical turns need positions and velocities; for a model
            // without a geometry the mode is reported as not applicable.
            rec.applicable = false;
            rec.message = fmt::format("model '{}' declares no geometry: no physical turns", m.id());
            out.chained.push_back(std::move(rec));
            continue;
        }
        chain_settings chain;
        chain.rule = make_knot_rule(mode, m, sol, settings);
        try {
            rec.result = propagate_chained(m, sol, controls.view, integrator, chain);
            if (geometry) rec.misses = encounter_misses(m, sol, controls.view, integrator, chain, rec.result, settings);
        } catch (const input_error& e) {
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
            out.cyclic = geometry ? cyclic_table(sol, m, last.row(last.rows() - 1).transpose(), settings)
                                  : std::vector<cyclic_row>{};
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
    out.checks.push_back(check_chained_drift(m, sol, out.attribution ? &*out.attribution : nullptr, integrator,
                                             {phase_tolerance, settings.state_tolerance}, out.chained.front().message));
    return out;
}

} // namespace ocpaudit
