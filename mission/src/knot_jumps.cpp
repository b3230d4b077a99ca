#include "ocpaudit/mission/knot_jumps.hpp"

#include "ocpaudit/core/orbit.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/mission/swingby.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace ocpaudit {

namespace {

// NOTE: the rules are smooth maps of the state (a rotation of the velocity
// block in the local frame, or a constant); central differences with a step of
// 1e-7 of each component's size (at least 1e-7) are exact to ~1e-9 relative,
// far below what the attribution of the final miss resolves.
constexpr double jacobian_step = 1e-7;
// NOTE: a stay's ride with the body is rebuilt in steps of at most this angle,
// each converted back with the previous step as the reference, so an angle-like
// state component follows the body continuously past pi (a Mars stay turns ~4 rad).
constexpr double ride_step = units::pi / 4.0;

std::span<const double> view(const Eigen::VectorXd& x) { return {x.data(), static_cast<std::size_t>(x.size())}; }

/// Orthonormal local frame at @p position: radial, transverse (z x radial,
/// prograde in the ecliptic), normal. Columns.
Eigen::Matrix3d local_frame(const Eigen::Vector3d& position)
{
    const Eigen::Vector3d radial = position.normalized();
    const Eigen::Vector3d transverse = Eigen::Vector3d::UnitZ().cross(radial).normalized();
    Eigen::Matrix3d f;
    f.col(0) = radial;
    f.col(1) = transverse;
    f.col(2) = radial.cross(transverse);
    return f;
}

class physical_rule {
public:
    physical_rule(const model& m, const solution& sol, const mission_settings& settings)
        : m_model(m), m_sol(sol), m_settings(settings)
    {
    }

    std::optional<knot_jump> operator()(std::size_t k, const Eigen::VectorXd& before) const
    {
        const knot& kn = m_sol.knots.at(k);
        if (kn.kind != knot_kind::swingby && kn.kind != knot_kind::stay) return std::nullopt;
        const Eigen::VectorXd sol_last = last_node(k), sol_next = first_node(k + 1);
        const body b = orbit_of(kn, sol_last);
        knot_jump out;
        if (kn.kind == knot_kind::swingby) {
            const auto turn = solution_turn(sol_last, sol_next, b);
            out.rule = "physical turn";
            out.state_after = turned(before, b, turn);
            out.jump_error = turned(sol_last, b, turn) - sol_next;
            out.jacobian = differentiate([&](const Eigen::VectorXd& x) { return turned(x, b, turn); }, before);
            out.turn_angle = std::copysign(turn.angle(), turn.axis().z());
            out.v_inf = local_vinf(before, b).norm();
            return out;
        }
        const double gap = m_sol.phases[k + 1].t0() - m_sol.phases[k].tf();
        const Eigen::Vector3d start = cartesian_of(m_model, sol_last).position;
        out.rule = "ride with body";
        out.state_after = ride(before, start, b, gap);
        out.jump_error = ride(sol_last, start, b, gap) - sol_next;
        out.jacobian = differentiate([&](const Eigen::VectorXd& x) { return ride(x, start, b, gap); }, before);
        return out;
    }

private:
    Eigen::VectorXd last_node(std::size_t k) const
    {
        const phase& ph = m_sol.phases[k];
        return ph.states.row(ph.nodes() - 1).transpose();
    }
    Eigen::VectorXd first_node(std::size_t k) const { return m_sol.phases[k].states.row(0).transpose(); }

    /// The orbit of the knot's body; a body the settings do not hold moves on the
    /// circular coplanar orbit through the knot's position.
    body orbit_of(const knot& kn, const Eigen::VectorXd& knot_state) const
    {
        if (const body* b = find_body(m_settings, kn.body)) return *b;
        body circular;
        circular.name = kn.body;
        circular.a = cartesian_of(m_model, knot_state).position.norm();
        return circular;
    }

    Eigen::Vector3d body_velocity(const Eigen::Vector3d& position, const body& b) const
    {
        return body_velocity_at(b, position, m_settings.mu_sun);
    }

    /// V_inf of @p x in the local frame of its own position.
    Eigen::Vector3d local_vinf(const Eigen::VectorXd& x, const body& b) const
    {
        const cartesian_state c = cartesian_of(m_model, x);
        return local_frame(c.position).transpose() * (c.velocity - body_velocity(c.position, b));
    }

    /// The rotation taking the solution's local V_inf- into the direction of its V_inf+.
    Eigen::AngleAxisd solution_turn(const Eigen::VectorXd& sol_last, const Eigen::VectorXd& sol_next, const body& b) const
    {
        const Eigen::Vector3d minus = local_vinf(sol_last, b), plus = local_vinf(sol_next, b);
        Eigen::Vector3d axis = minus.cross(plus);
        const double angle = std::atan2(axis.norm(), minus.dot(plus));
        // NOTE: V- parallel to V+ (no turn, or a half turn) leaves the axis to
        // rounding; the local normal is then the axis (the plane of a planar model).
        axis = axis.norm() > 0.0 ? Eigen::Vector3d(axis.normalized()) : Eigen::Vector3d::UnitZ();
        return {angle, axis};
    }

    /// @p x with its V_inf turned by @p turn (local frame), position unchanged.
    Eigen::VectorXd turned(const Eigen::VectorXd& x, const body& b, const Eigen::AngleAxisd& turn) const
    {
        cartesian_state c = cartesian_of(m_model, x);
        const Eigen::Matrix3d frame = local_frame(c.position);
        const Eigen::Vector3d v_body = body_velocity(c.position, b);
        c.velocity = v_body + frame * (turn * (frame.transpose() * (c.velocity - v_body)));
        Eigen::VectorXd out(x.size());
        m_model.from_cartesian(c, view(x), {out.data(), static_cast<std::size_t>(out.size())});
        return out;
    }

    /// The body's state on its orbit @p gap TU after it was at the true anomaly
    /// of @p start's direction (Kepler's equation, core/orbit.hpp), as a state of
    /// the model; components the geometry does not fix come from @p x.
    Eigen::VectorXd ride(const Eigen::VectorXd& x, const Eigen::Vector3d& start, const body& b, double gap) const
    {
        const double mu = m_settings.mu_sun;
        const double nu0 = true_anomaly_at_position(b, start);
        const double swept = true_anomaly_after(b, nu0, gap, mu) - nu0;
        const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(swept) / ride_step)));
        Eigen::VectorXd reference = x, out(x.size());
        for (int i = 1; i <= steps; ++i) {
            const cartesian_state c = state_at_true_anomaly(b, true_anomaly_after(b, nu0, gap * i / steps, mu), mu);
            m_model.from_cartesian(c, view(reference), {out.data(), static_cast<std::size_t>(out.size())});
            reference = out;
        }
        return out;
    }

    template <class F>
    Eigen::MatrixXd differentiate(const F& f, const Eigen::VectorXd& x) const
    {
        const Eigen::Index n = x.size();
        Eigen::MatrixXd jac(n, n);
        for (Eigen::Index j = 0; j < n; ++j) {
            const double h = jacobian_step * std::max(1.0, std::abs(x(j)));
            Eigen::VectorXd lo = x, hi = x;
            lo(j) -= h;
            hi(j) += h;
            jac.col(j) = (f(hi) - f(lo)) / (2.0 * h);
        }
        return jac;
    }

    const model& m_model;
    const solution& m_sol;
    mission_settings m_settings; // a copy: the rule may outlive the caller's settings
};

} // namespace

const char* to_string(jump_mode mode)
{
    switch (mode) {
    case jump_mode::file_delta_v: return "file-delta-v";
    case jump_mode::physical_turn: return "physical-turn";
    }
    return "?";
}

std::optional<jump_mode> jump_mode_from_string(const std::string& text)
{
    for (const jump_mode m : {jump_mode::file_delta_v, jump_mode::physical_turn})
        if (text == to_string(m)) return m;
    return std::nullopt;
}

knot_rule make_knot_rule(jump_mode mode, const model& m, const solution& sol, const mission_settings& settings)
{
    if (mode == jump_mode::file_delta_v) return {};
    if (!m.capabilities().geometry)
        throw std::logic_error(fmt::format("make_knot_rule: physical turns need a geometry, which model '{}' does not "
                                           "declare",
                                           m.id()));
    return physical_rule(m, sol, settings);
}

} // namespace ocpaudit
