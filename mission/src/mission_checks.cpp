#include "ocpaudit/mission/mission_checks.hpp"

#include "ocpaudit/core/units.hpp"
#include "ocpaudit/mission/swingby.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ocpaudit {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
/// Columns of the planar polar state r, theta, u, v.
constexpr Eigen::Index polar_columns = 4;

/// The two nodes a knot joins: phase k's last and phase k + 1's first.
struct knot_sides {
    Eigen::VectorXd minus;
    Eigen::VectorXd plus;
    double t_minus = 0.0;
    double t_plus = 0.0;
    std::string where;
};

knot_sides sides_of(const solution& sol, std::size_t k)
{
    const auto& a = sol.phases.at(k);
    const auto& b = sol.phases.at(k + 1);
    knot_sides s;
    s.minus = a.states.row(a.states.rows() - 1).transpose();
    s.plus = b.states.row(0).transpose();
    s.t_minus = a.tf();
    s.t_plus = b.t0();
    s.where = fmt::format("knot {}: phase {} node {} -> phase {} node 0", k, k, a.nodes() - 1, k + 1);
    return s;
}

check_result make(std::string name, double value, double threshold, std::string unit, std::string where,
                  std::string detail)
{
    check_result r;
    r.name = std::move(name);
    r.value = value;
    r.threshold = threshold;
    r.unit = std::move(unit);
    r.where = std::move(where);
    r.detail = std::move(detail);
    if (!std::isfinite(value)) {
        r.status = check_status::inconclusive;
        if (!r.detail.empty()) r.detail += "; ";
        r.detail += "the figure is not finite";
    } else {
        r.status = value <= threshold ? check_status::pass : check_status::fail;
    }
    return r;
}

check_result inconclusive(std::string name, double threshold, std::string unit, std::string where, std::string why)
{
    check_result r;
    r.name = std::move(name);
    r.status = check_status::inconclusive;
    r.value = nan;
    r.threshold = threshold;
    r.unit = std::move(unit);
    r.where = std::move(where);
    r.detail = std::move(why);
    return r;
}

Eigen::Vector2d position_of(const Eigen::VectorXd& x) { return {x(0) * std::cos(x(1)), x(0) * std::sin(x(1))}; }
Eigen::Vector2d velocity_of(const Eigen::VectorXd& x) { return {x(2), x(3)}; }

check_result position_check(const std::string& prefix, const knot_sides& s, const mission_settings& settings)
{
    // NOTE: Cartesian distance, so theta and theta + 2 pi are the same place.
    const double d = (position_of(s.plus) - position_of(s.minus)).norm();
    return make(prefix + ":position", d, settings.position_tolerance, "DU", s.where,
                fmt::format("(r, theta) = ({:.17g}, {:.17g}) -> ({:.17g}, {:.17g})", s.minus(0), s.minus(1), s.plus(0),
                            s.plus(1)));
}

check_result time_check(const std::string& prefix, const knot_sides& s, const mission_settings& settings)
{
    return make(prefix + ":time", std::abs(s.t_plus - s.t_minus), settings.time_tolerance, "TU", s.where,
                fmt::format("t = {:.17g} -> {:.17g}", s.t_minus, s.t_plus));
}

/// "unknown body" or "no body" reason, or empty when @p body is usable for a swingby/stay.
std::string body_problem(const knot& kn, const body_constants* body, const mission_settings& settings,
                         bool needs_gravity)
{
    if (kn.body.empty()) return fmt::format("the {} knot names no @body", to_string(kn.kind));
    if (!body) {
        std::vector<std::string> known;
        for (const auto& [name, b] : settings.bodies) known.push_back(name);
        return fmt::format("@body '{}' is not a body of the mission settings (known: {})", kn.body, known);
    }
    if (needs_gravity && !(std::isfinite(body->mu_km3_s2) && body->mu_km3_s2 > 0.0 &&
                           std::isfinite(body->radius_km) && body->radius_km > 0.0))
        return fmt::format("body '{}' has no gravitational parameter or radius (mu = {}, R = {})", kn.body,
                           body->mu_km3_s2, body->radius_km);
    if (!(body->a > 0.0)) return fmt::format("body '{}' has orbit radius {}", kn.body, body->a);
    return {};
}

std::vector<check_result> swingby_checks(const knot& kn, std::size_t k, const knot_sides& s,
                                         const mission_settings& settings)
{
    const auto prefix = fmt::format("swingby:{}", k);
    std::vector<check_result> out{position_check(prefix, s, settings), time_check(prefix, s, settings)};
    const auto* body = find_body(settings, kn.body);
    const auto limits = limits_for(settings, kn.body);
    const auto problem = body_problem(kn, body, settings, true);
    if (!problem.empty()) {
        out.push_back(inconclusive(prefix + ":radius", settings.position_tolerance, "DU", s.where, problem));
        out.push_back(inconclusive(prefix + ":vinf", settings.vinf_tolerance, "VU", s.where, problem));
        out.push_back(inconclusive(prefix + ":periapsis", limits.rp_min, "body radii", s.where, problem));
        return out;
    }
    const double miss = std::max(std::abs(s.minus(0) - body->a), std::abs(s.plus(0) - body->a));
    out.push_back(make(prefix + ":radius", miss, settings.position_tolerance, "DU", s.where,
                       fmt::format("r = {:.17g} -> {:.17g}, a_{} = {:.17g}", s.minus(0), s.plus(0), body->name,
                                   body->a)));

    const auto g = swingby_from_velocities(velocity_of(s.minus), velocity_of(s.plus), *body, settings.mu_sun);
    const double vu = units::vu_km_s();
    out.push_back(make(prefix + ":vinf", std::abs(g.vinf_minus_norm - g.vinf_plus_norm), settings.vinf_tolerance, "VU",
                       s.where,
                       fmt::format("|V_inf-| = {:.17g} VU ({:.6g} km/s), |V_inf+| = {:.17g} VU ({:.6g} km/s) at {}",
                                   g.vinf_minus_norm, g.vinf_minus_norm * vu, g.vinf_plus_norm, g.vinf_plus_norm * vu,
                                   body->name)));

    check_result p;
    p.name = prefix + ":periapsis";
    p.value = g.periapsis_body_radii;
    p.unit = "body radii";
    p.where = s.where;
    p.detail = fmt::format("r_p = {:.6g} {} radii (V_inf {:.6g} km/s, turn angle {:.6g} deg), limits [{:.6g}, {:.6g}]",
                           g.periapsis_body_radii, body->name, g.vinf_km_s, units::rad_to_deg(g.turn_angle_rad),
                           limits.rp_min, limits.rp_max);
    // NOTE: the threshold shown is the lower limit (the planet's surface or the
    // mission's margin), unless r_p breaks the upper one.
    p.threshold = g.periapsis_body_radii > limits.rp_max ? limits.rp_max : limits.rp_min;
    if (std::isnan(g.periapsis_body_radii)) {
        p.status = check_status::inconclusive;
        p.detail += "; r_p undefined (a zero V_inf or a turn angle that is not finite)";
    } else {
        p.status = g.periapsis_body_radii >= limits.rp_min && g.periapsis_body_radii <= limits.rp_max
                       ? check_status::pass
                       : check_status::fail;
    }
    out.push_back(std::move(p));
    return out;
}

std::vector<check_result> continuous_checks(std::size_t k, const knot_sides& s, const mission_settings& settings)
{
    const auto prefix = fmt::format("continuous:{}", k);
    const Eigen::Index n = std::min(s.minus.size(), s.plus.size());
    const Eigen::VectorXd diff = s.plus.head(n) - s.minus.head(n);
    Eigen::Index worst = 0;
    const double value = n == 0 ? 0.0 : diff.cwiseAbs().maxCoeff(&worst);
    return {make(prefix + ":state", value, settings.state_tolerance, "canonical", s.where,
                 fmt::format("largest difference in component {}; x(k+1, first) - x(k, last) = [{:.6g}]", worst,
                             fmt::join(diff, ", "))),
            time_check(prefix, s, settings)};
}

std::vector<check_result> impulse_checks(const knot& kn, std::size_t k, const knot_sides& s,
                                         const mission_settings& settings)
{
    const auto prefix = fmt::format("impulse:{}", k);
    std::vector<check_result> out{position_check(prefix, s, settings), time_check(prefix, s, settings)};
    const auto& dv = kn.delta_v;
    const std::string name = prefix + ":delta_v";
    if (!dv) {
        check_result r;
        r.name = name;
        r.status = check_status::skipped;
        r.value = nan;
        r.threshold = settings.state_tolerance;
        r.unit = "canonical";
        r.where = s.where;
        r.detail = "the knot has no delta_v";
        out.push_back(std::move(r));
        return out;
    }
    const Eigen::VectorXd jump = s.plus - s.minus;
    if (dv->size() != jump.size()) {
        check_result r = inconclusive(name, settings.state_tolerance, "canonical", s.where, "");
        r.status = check_status::fail;
        r.detail = fmt::format("delta_v has {} components, the state {}", dv->size(), jump.size());
        out.push_back(std::move(r));
        return out;
    }
    const Eigen::VectorXd diff = *dv - jump;
    out.push_back(make(name, diff.cwiseAbs().maxCoeff(), settings.state_tolerance, "canonical", s.where,
                       fmt::format("file delta_v [{:.6g}], x(k+1, first) - x(k, last) [{:.6g}]", fmt::join(*dv, ", "),
                                   fmt::join(jump, ", "))));
    return out;
}

std::vector<check_result> stay_checks(const knot& kn, std::size_t k, const knot_sides& s,
                                      const mission_settings& settings)
{
    const auto prefix = fmt::format("stay:{}", k);
    std::vector<check_result> out;
    const auto* body = find_body(settings, kn.body);
    const auto problem = body_problem(kn, body, settings, false);
    if (!problem.empty()) {
        out.push_back(inconclusive(prefix + ":arrival", settings.position_tolerance, "DU", s.where, problem));
        out.push_back(inconclusive(prefix + ":departure", settings.position_tolerance, "DU", s.where, problem));
    } else {
        out.push_back(make(prefix + ":arrival", std::abs(s.minus(0) - body->a), settings.position_tolerance, "DU",
                           s.where, fmt::format("r = {:.17g} at phase {}'s end, a_{} = {:.17g}", s.minus(0), k,
                                                body->name, body->a)));
        out.push_back(make(prefix + ":departure", std::abs(s.plus(0) - body->a), settings.position_tolerance, "DU",
                           s.where, fmt::format("r = {:.17g} at phase {}'s start, a_{} = {:.17g}", s.plus(0), k + 1,
                                                body->name, body->a)));
    }
    out.push_back(make(prefix + ":time", std::max(0.0, s.t_minus - s.t_plus), settings.time_tolerance, "TU", s.where,
                       fmt::format("stay from t = {:.17g} to {:.17g}", s.t_minus, s.t_plus)));
    return out;
}

std::string state_problem(const solution& sol, std::size_t phase_index, Eigen::Index columns)
{
    const auto& ph = sol.phases[phase_index];
    if (ph.states.rows() == 0 || ph.nodes() == 0) return fmt::format("phase {} has no node", phase_index);
    if (ph.states.cols() < columns)
        return fmt::format("phase {} has {} state columns, the planar polar state r, theta, u, v needs {}",
                           phase_index, ph.states.cols(), polar_columns);
    return {};
}

std::string polar_state_problem(const solution& sol, std::size_t phase_index)
{
    return state_problem(sol, phase_index, polar_columns);
}

std::vector<check_result> checks_of(const knot& kn, std::size_t k, const knot_sides& s,
                                    const mission_settings& settings, const std::string& name_suffix)
{
    std::vector<check_result> out;
    switch (kn.kind) {
    case knot_kind::swingby: out = swingby_checks(kn, k, s, settings); break;
    case knot_kind::continuous: out = continuous_checks(k, s, settings); break;
    case knot_kind::impulse: out = impulse_checks(kn, k, s, settings); break;
    case knot_kind::stay: out = stay_checks(kn, k, s, settings); break;
    }
    for (auto& r : out) r.name += name_suffix;
    return out;
}

} // namespace

double tu_to_months(double t) { return 12.0 * units::tu_to_years(t); }

std::vector<check_result> check_knot(const solution& sol, std::size_t k, const mission_settings& settings)
{
    if (k >= sol.knots.size() || k + 1 >= sol.phases.size())
        throw std::out_of_range(fmt::format("check_knot: knot {} of a solution with {} knots and {} phases", k,
                                            sol.knots.size(), sol.phases.size()));
    const auto& kn = sol.knots[k];
    // NOTE: a continuous knot compares whole states, whatever the model; the
    // other kinds read r, theta, u, v.
    const Eigen::Index needed = kn.kind == knot_kind::continuous ? 1 : polar_columns;
    auto problem = state_problem(sol, k, needed);
    if (problem.empty()) problem = state_problem(sol, k + 1, needed);
    if (!problem.empty()) {
        return {inconclusive(fmt::format("{}:{}", to_string(kn.kind), k), 0.0, "", fmt::format("knot {}", k),
                             problem)};
    }
    return checks_of(kn, k, sides_of(sol, k), settings, "");
}

std::vector<check_result> check_knot_sides(const knot& kn, std::size_t k, const Eigen::VectorXd& x_minus,
                                           double t_minus, const Eigen::VectorXd& x_plus, double t_plus,
                                           const mission_settings& settings, const std::string& name_suffix)
{
    knot_sides s{x_minus, x_plus, t_minus, t_plus, fmt::format("knot {}: end of phase {} -> start of phase {}", k, k, k + 1)};
    const Eigen::Index needed = kn.kind == knot_kind::continuous ? 1 : polar_columns;
    if (x_minus.size() < needed || x_plus.size() < needed)
        return {inconclusive(fmt::format("{}:{}{}", to_string(kn.kind), k, name_suffix), 0.0, "", s.where,
                             fmt::format("states of {} and {} components, the planar polar state r, theta, u, v "
                                         "needs {}",
                                         x_minus.size(), x_plus.size(), polar_columns))};
    return checks_of(kn, k, s, settings, name_suffix);
}

check_result check_launch_delta_v(const solution& sol, const mission_settings& settings)
{
    const std::string name = "launch_delta_v";
    const std::string where = "phase 0 node 0";
    if (!settings.launch_delta_v_max_km_s) {
        check_result r;
        r.name = name;
        r.value = nan;
        r.unit = "km/s";
        r.where = where;
        r.detail = "no launch delta-v limit in the mission settings";
        return r;
    }
    const double limit = *settings.launch_delta_v_max_km_s;
    if (sol.phases.empty()) return inconclusive(name, limit, "km/s", where, "the solution has no phase");
    if (const auto problem = polar_state_problem(sol, 0); !problem.empty())
        return inconclusive(name, limit, "km/s", where, problem);
    const auto* body = find_body(settings, settings.launch_body);
    if (!body)
        return inconclusive(name, limit, "km/s", where,
                            fmt::format("launch body '{}' is not a body of the mission settings", settings.launch_body));
    const Eigen::VectorXd x0 = sol.phases[0].states.row(0).transpose();
    const double excess = launch_excess(velocity_of(x0), *body, settings.mu_sun);
    return make(name, excess * units::vu_km_s(), limit, "km/s", where,
                fmt::format("|V_0 - V_{}| = {:.17g} VU; V_0 = ({:.17g}, {:.17g}), V_{} = (0, {:.17g})", body->name,
                            excess, x0(2), x0(3), body->name, body_orbital_speed(*body, settings.mu_sun)));
}

std::vector<check_result> check_mission(const solution& sol, const mission_settings& settings)
{
    std::vector<check_result> out;
    for (std::size_t k = 0; k < sol.knots.size() && k + 1 < sol.phases.size(); ++k) {
        auto r = check_knot(sol, k, settings);
        out.insert(out.end(), std::make_move_iterator(r.begin()), std::make_move_iterator(r.end()));
    }
    if (settings.launch_delta_v_max_km_s) out.push_back(check_launch_delta_v(sol, settings));
    return out;
}

std::vector<encounter_summary> encounter_table(const solution& sol, const mission_settings& settings)
{
    std::vector<encounter_summary> out;
    for (std::size_t k = 0; k < sol.knots.size() && k + 1 < sol.phases.size(); ++k) {
        const auto& kn = sol.knots[k];
        if (kn.kind != knot_kind::swingby) continue;
        encounter_summary e;
        e.knot = k;
        e.body = kn.body;
        // The leg arriving at the body starts after the previous knot that is not a
        // continuous one (a leg split into segments by continuous knots is one leg).
        std::size_t first = k;
        while (first > 0 && sol.knots[first - 1].kind == knot_kind::continuous) --first;
        e.time_to_body_months = tu_to_months(sol.phases[k].tf() - sol.phases[first].t0());
        const auto* body = find_body(settings, kn.body);
        auto problem = body_problem(kn, body, settings, true);
        if (problem.empty()) problem = polar_state_problem(sol, k);
        if (problem.empty()) problem = polar_state_problem(sol, k + 1);
        if (!problem.empty()) {
            e.vinf_km_s = e.vinf_minus_km_s = e.vinf_plus_km_s = e.periapsis_body_radii = e.turn_angle_deg = nan;
            e.detail = problem;
        } else {
            const auto s = sides_of(sol, k);
            const auto g = swingby_from_velocities(velocity_of(s.minus), velocity_of(s.plus), *body, settings.mu_sun);
            e.vinf_km_s = g.vinf_km_s;
            e.vinf_minus_km_s = g.vinf_minus_norm * units::vu_km_s();
            e.vinf_plus_km_s = g.vinf_plus_norm * units::vu_km_s();
            e.periapsis_body_radii = g.periapsis_body_radii;
            e.turn_angle_deg = units::rad_to_deg(g.turn_angle_rad);
        }
        out.push_back(std::move(e));
    }
    return out;
}

} // namespace ocpaudit
