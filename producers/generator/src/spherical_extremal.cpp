#include "ocpaudit/generator/spherical_extremal.hpp"

#include "sampled_extremal.hpp"

// NOTE: Boost.Odeint directly, never ocpaudit's propagator: the references must
// not depend on the code under audit (as extremal.cpp).

#include <algorithm>
#include <cmath>

namespace ocpaudit::generator {

namespace {

std::span<const double> state_part(const spherical_extremal_state& y) { return {y.data(), 6}; }
std::span<const double> costate_part(const spherical_extremal_state& y) { return {y.data() + 6, 6}; }

} // namespace

void spherical_extremal_system::operator()(const spherical_extremal_state& y, spherical_extremal_state& dydt,
                                           double /*t*/) const
{
    for (double v : y)
        if (!std::isfinite(v)) throw detail::left_domain{"non-finite state or costate"};
    if (const auto bad = m_model.outside_domain(state_part(y))) throw detail::left_domain{bad->found};
    const auto u = spherical_steering(m_model, y);
    m_model.dynamics(state_part(y), u, std::span<double>(dydt.data(), 6));
    m_model.costate_dynamics(state_part(y), u, costate_part(y), std::span<double>(dydt.data() + 6, 6));
}

std::array<double, 2> spherical_steering(const sail3d_spherical& model, const spherical_extremal_state& y)
{
    // NOTE: at a flyby's tf the velocity costates vanish (transversality), H does
    // not depend on the control, and the law fed Newton's ~1e-12 leftovers gives
    // an arbitrary normal (extremal.cpp has the planar story). Continued by the
    // left limit lambda_v(t) ~ dH/dv(tf) (tf - t): with lambda_v = 0, dH/dv is
    // lambda_position plus terms in lambda_v (r' = v_r, theta' = omega_theta,
    // phi' = omega_phi), so it does not depend on the control. Relative to
    // max |lambda|, as the planar vanishing_costate.
    constexpr double vanishing_costate = 1e-9;
    std::array<double, 2> u{};
    double scale = 0.0;
    for (int i = 6; i < 12; ++i) scale = std::max(scale, std::abs(y[static_cast<std::size_t>(i)]));
    const double velocity_costate = std::hypot(y[9], y[10], y[11]);
    if (velocity_costate <= vanishing_costate * scale) {
        std::array<double, 6> dlambda{};
        model.costate_dynamics(state_part(y), u, costate_part(y), dlambda);
        const std::array<double, 6> limit{y[6], y[7], y[8], -dlambda[3], -dlambda[4], -dlambda[5]};
        model.optimal_control(state_part(y), limit, u);
        return u;
    }
    model.optimal_control(state_part(y), costate_part(y), u);
    return u;
}

double spherical_hamiltonian(const sail3d_spherical& model, const spherical_extremal_state& y)
{
    const auto u = spherical_steering(model, y);
    return model.hamiltonian(state_part(y), u, costate_part(y), 1.0);
}

spherical_propagation_result propagate_spherical_extremal(const sail3d_spherical& model,
                                                          const spherical_extremal_state& y0,
                                                          std::span<const double> times,
                                                          const integration_settings& settings)
{
    return detail::sample_extremal(spherical_extremal_system(model), y0, times, settings);
}

phase spherical_phase(const sail3d_spherical& model, const Eigen::VectorXd& times,
                      const std::vector<spherical_extremal_state>& samples)
{
    const auto nodes = static_cast<int>(times.size());
    phase ph;
    ph.time = times;
    ph.states.resize(nodes, 6);
    ph.controls.resize(nodes, 2);
    Eigen::MatrixXd& costates = ph.costates.emplace(nodes, 6);
    Eigen::VectorXd& hamiltonian = ph.hamiltonian.emplace(nodes);
    for (int i = 0; i < nodes; ++i) {
        const auto& y = samples[static_cast<std::size_t>(i)];
        for (int j = 0; j < 6; ++j) {
            ph.states(i, j) = y[static_cast<std::size_t>(j)];
            costates(i, j) = y[static_cast<std::size_t>(j) + 6];
        }
        const auto u = spherical_steering(model, y);
        ph.controls(i, 0) = u[0];
        ph.controls(i, 1) = u[1];
        hamiltonian(i) = spherical_hamiltonian(model, y);
    }
    return ph;
}

} // namespace ocpaudit::generator
