#include "ocpaudit/mission/mission_checks.hpp"

#include "ocpaudit/core/units.hpp"
#include "ocpaudit/mission/corner_conditions.hpp"
#include "ocpaudit/mission/swingby.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ocpaudit {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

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

void append(std::vector<check_result>& to, std::vector<check_result> more)
{
    to.insert(to.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
}

std::string vector_text(const Eigen::Vector3d& v) { return fmt::format("({:.17g}, {:.17g}, {:.17g})", v(0), v(1), v(2)); }

check_result position_check(const model& m, const std::string& prefix, const knot_sides& s,
                            const mission_settings& settings)
{
    // NOTE: Cartesian distance (the model's geometry), so theta and theta + 2 pi are the same place.
    const Eigen::Vector3d a = cartesian_of(m, s.minus).position, b = cartesian_of(m, s.plus).position;
    return make(prefix + ":position", (b - a).norm(), settings.position_tolerance, "DU", s.where,
                fmt::format("position {} -> {} DU", vector_text(a), vector_text(b)));
}

check_result time_check(const std::string& prefix, const knot_sides& s, const mission_settings& settings)
{
    return make(prefix + ":time", std::abs(s.t_plus - s.t_minus), settings.time_tolerance, "TU", s.where,
                fmt::format("t = {:.17g} -> {:.17g}", s.t_minus, s.t_plus));
}

/// "unknown body" or "no body" reason, or empty when @p body is usable for a swingby/stay.
std::string body_problem(const knot& kn, const body* body, const mission_settings& settings,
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

std::vector<check_result> swingby_checks(const model& m, const knot& kn, std::size_t k, const knot_sides& s,
                                         const mission_settings& settings)
{
    const auto prefix = fmt::format("swingby:{}", k);
    std::vector<check_result> out{position_check(m, prefix, s, settings), time_check(prefix, s, settings)};
    const auto* body = find_body(settings, kn.body);
    const auto limits = limits_for(settings, kn.body);
    const auto problem = body_problem(kn, body, settings, true);
    if (!problem.empty()) {
        out.push_back(inconclusive(prefix + ":radius", settings.position_tolerance, "DU", s.where, problem));
        out.push_back(inconclusive(prefix + ":vinf", settings.vinf_tolerance, "VU", s.where, problem));
        out.push_back(inconclusive(prefix + ":periapsis", limits.rp_min, "body radii", s.where, problem));
        return out;
    }
    const cartesian_state minus = cartesian_of(m, s.minus), plus = cartesian_of(m, s.plus);
    const double r_minus = minus.position.norm(), r_plus = plus.position.norm();
    const double miss = std::max(std::abs(r_minus - body->a), std::abs(r_plus - body->a));
    out.push_back(make(prefix + ":radius", miss, settings.position_tolerance, "DU", s.where,
                       fmt::format("|position| = {:.17g} -> {:.17g}, a_{} = {:.17g}", r_minus, r_plus, body->name,
                                   body->a)));

    const auto g = swingby_from_states(minus, plus, *body, settings.mu_sun);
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

/// `<prefix>:delta_v`: the knot's recorded jump against the jump of its nodes,
/// x(k+1, first) - x(k, last) (docs/solution-format.md defines delta_v so). NOTE:
/// per component, each in its own unit (the model's state units), against the
/// knot state tolerance; the value is the worst component, named in the detail.
check_result delta_v_check(const model& m, const knot& kn, const std::string& prefix, const knot_sides& s,
                           const mission_settings& settings)
{
    const std::string name = prefix + ":delta_v";
    const auto& dv = kn.delta_v;
    if (!dv) {
        check_result r;
        r.name = name;
        r.status = check_status::skipped;
        r.value = nan;
        r.threshold = settings.state_tolerance;
        r.unit = "canonical";
        r.where = s.where;
        r.detail = "the knot has no delta_v";
        return r;
    }
    const Eigen::VectorXd jump = s.plus - s.minus;
    if (dv->size() != jump.size()) {
        check_result r = inconclusive(name, settings.state_tolerance, "canonical", s.where, "");
        r.status = check_status::fail;
        r.detail = fmt::format("delta_v has {} components, the state {}", dv->size(), jump.size());
        return r;
    }
    const Eigen::VectorXd diff = *dv - jump;
    Eigen::Index worst = 0;
    const double value = diff.size() == 0 ? 0.0 : diff.cwiseAbs().maxCoeff(&worst);
    const auto& names = m.state_names();
    const auto& units = m.capabilities().state_units;
    const auto index = static_cast<std::size_t>(worst);
    const std::string component =
        value == 0.0 ? std::string("every component equal")
                     : fmt::format("worst component {} ({})", index < names.size() ? names[index] : std::to_string(worst),
                                   index < units.size() ? units[index] : "canonical");
    return make(name, value, settings.state_tolerance, "canonical", s.where,
                fmt::format("{}: file delta_v [{:.6g}], x(k+1, first) - x(k, last) [{:.6g}]", component,
                            fmt::join(*dv, ", "), fmt::join(jump, ", ")));
}

std::vector<check_result> impulse_checks(const model& m, const knot& kn, std::size_t k, const knot_sides& s,
                                         const mission_settings& settings)
{
    const auto prefix = fmt::format("impulse:{}", k);
    return {position_check(m, prefix, s, settings), time_check(prefix, s, settings),
            delta_v_check(m, kn, prefix, s, settings)};
}

std::vector<check_result> stay_checks(const model& m, const knot& kn, std::size_t k, const knot_sides& s,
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
        const double r_minus = cartesian_of(m, s.minus).position.norm();
        const double r_plus = cartesian_of(m, s.plus).position.norm();
        out.push_back(make(prefix + ":arrival", std::abs(r_minus - body->a), settings.position_tolerance, "DU",
                           s.where, fmt::format("|position| = {:.17g} at phase {}'s end, a_{} = {:.17g}", r_minus, k,
                                                body->name, body->a)));
        out.push_back(make(prefix + ":departure", std::abs(r_plus - body->a), settings.position_tolerance, "DU",
                           s.where, fmt::format("|position| = {:.17g} at phase {}'s start, a_{} = {:.17g}", r_plus,
                                                k + 1, body->name, body->a)));
    }
    out.push_back(make(prefix + ":time", std::max(0.0, s.t_minus - s.t_plus), settings.time_tolerance, "TU", s.where,
                       fmt::format("stay from t = {:.17g} to {:.17g}", s.t_minus, s.t_plus)));
    return out;
}

/// Why a knot of @p kind cannot be judged with @p m, or empty. A continuous knot
/// compares whole states, whatever the model; the other kinds need positions and
/// velocities, which only a model declaring its geometry gives.
std::string geometry_problem(const model& m, knot_kind kind)
{
    if (kind == knot_kind::continuous || m.capabilities().geometry) return {};
    return fmt::format("model '{}' declares no geometry (position and velocity), which a {} knot needs", m.id(),
                       to_string(kind));
}

/// Why phase @p phase_index cannot give a knot side of @p kind, or empty. NOTE:
/// a continuous knot compares whole states as they are; the others convert
/// them with the model's geometry, which needs the model's own state size.
std::string state_problem(const model& m, const solution& sol, std::size_t phase_index,
                          knot_kind kind = knot_kind::swingby)
{
    const auto& ph = sol.phases[phase_index];
    if (ph.states.rows() == 0 || ph.nodes() == 0) return fmt::format("phase {} has no node", phase_index);
    if (kind != knot_kind::continuous && ph.states.cols() != m.nx())
        return fmt::format("phase {} has {} state columns, model '{}' has {}", phase_index, ph.states.cols(), m.id(),
                           m.nx());
    return {};
}

std::vector<check_result> checks_of(const model& m, const knot& kn, std::size_t k, const knot_sides& s,
                                    const mission_settings& settings, const std::string& name_suffix)
{
    std::vector<check_result> out;
    switch (kn.kind) {
    case knot_kind::swingby: out = swingby_checks(m, kn, k, s, settings); break;
    case knot_kind::continuous: out = continuous_checks(k, s, settings); break;
    case knot_kind::impulse: out = impulse_checks(m, kn, k, s, settings); break;
    case knot_kind::stay: out = stay_checks(m, kn, k, s, settings); break;
    }
    // NOTE: a knot of any other kind that records a delta_v must record the
    // jump of its own nodes: a contradicting one would mislead every reader of
    // the file (and the chained propagation, which applies it).
    if (kn.kind != knot_kind::impulse && kn.delta_v)
        out.push_back(delta_v_check(m, kn, fmt::format("{}:{}", to_string(kn.kind), k), s, settings));
    for (auto& r : out) r.name += name_suffix;
    return out;
}

} // namespace

double tu_to_months(double t) { return 12.0 * units::tu_to_years(t); }

std::vector<check_result> check_knot(const solution& sol, const model& m, std::size_t k,
                                     const mission_settings& settings)
{
    if (k >= sol.knots.size() || k + 1 >= sol.phases.size())
        throw std::out_of_range(fmt::format("check_knot: knot {} of a solution with {} knots and {} phases", k,
                                            sol.knots.size(), sol.phases.size()));
    const auto& kn = sol.knots[k];
    auto problem = geometry_problem(m, kn.kind);
    if (problem.empty()) problem = state_problem(m, sol, k, kn.kind);
    if (problem.empty()) problem = state_problem(m, sol, k + 1, kn.kind);
    if (!problem.empty()) {
        return {inconclusive(fmt::format("{}:{}", to_string(kn.kind), k), 0.0, "", fmt::format("knot {}", k),
                             problem)};
    }
    return checks_of(m, kn, k, sides_of(sol, k), settings, "");
}

std::vector<check_result> check_knot_sides(const model& m, const knot& kn, std::size_t k,
                                           const Eigen::VectorXd& x_minus, double t_minus,
                                           const Eigen::VectorXd& x_plus, double t_plus,
                                           const mission_settings& settings, const std::string& name_suffix)
{
    knot_sides s{x_minus, x_plus, t_minus, t_plus, fmt::format("knot {}: end of phase {} -> start of phase {}", k, k, k + 1)};
    auto problem = geometry_problem(m, kn.kind);
    if (problem.empty() && kn.kind != knot_kind::continuous && (x_minus.size() != m.nx() || x_plus.size() != m.nx()))
        problem = fmt::format("states of {} and {} components, model '{}' has {}", x_minus.size(), x_plus.size(),
                              m.id(), m.nx());
    if (!problem.empty())
        return {inconclusive(fmt::format("{}:{}{}", to_string(kn.kind), k, name_suffix), 0.0, "", s.where, problem)};
    return checks_of(m, kn, k, s, settings, name_suffix);
}

check_result check_launch_delta_v(const solution& sol, const model& m, const mission_settings& settings)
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
    auto problem = m.capabilities().geometry
                       ? state_problem(m, sol, 0)
                       : fmt::format("model '{}' declares no geometry (position and velocity)", m.id());
    if (!problem.empty()) return inconclusive(name, limit, "km/s", where, problem);
    const auto* body = find_body(settings, settings.launch_body);
    if (!body)
        return inconclusive(name, limit, "km/s", where,
                            fmt::format("launch body '{}' is not a body of the mission settings", settings.launch_body));
    const cartesian_state x0 = cartesian_of(m, sol.phases[0].states.row(0).transpose());
    const double excess = launch_excess(x0, *body, settings.mu_sun);
    return make(name, excess * units::vu_km_s(), limit, "km/s", where,
                fmt::format("|V_0 - V_{}| = {:.17g} VU; V_0 = {}, V_{} = {}", body->name, excess,
                            vector_text(x0.velocity), body->name,
                            vector_text(body_velocity_at(*body, x0.position, settings.mu_sun))));
}

std::vector<check_result> check_mission(const solution& sol, const model& m, const mission_settings& settings)
{
    std::vector<check_result> out;
    for (std::size_t k = 0; k < sol.knots.size() && k + 1 < sol.phases.size(); ++k) {
        auto r = check_knot(sol, m, k, settings);
        if (sol.knots[k].kind == knot_kind::continuous) append(r, check_corner_conditions(sol, m, k, settings));
        out.insert(out.end(), std::make_move_iterator(r.begin()), std::make_move_iterator(r.end()));
    }
    if (settings.launch_delta_v_max_km_s) out.push_back(check_launch_delta_v(sol, m, settings));
    return out;
}

std::vector<encounter_summary> encounter_table(const solution& sol, const model& m, const mission_settings& settings)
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
        if (problem.empty()) problem = geometry_problem(m, kn.kind);
        if (problem.empty()) problem = state_problem(m, sol, k);
        if (problem.empty()) problem = state_problem(m, sol, k + 1);
        if (!problem.empty()) {
            e.vinf_km_s = e.vinf_minus_km_s = e.vinf_plus_km_s = e.periapsis_body_radii = e.turn_angle_deg = nan;
            e.detail = problem;
        } else {
            const auto s = sides_of(sol, k);
            const auto g = swingby_from_states(cartesian_of(m, s.minus), cartesian_of(m, s.plus), *body,
                                               settings.mu_sun);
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
