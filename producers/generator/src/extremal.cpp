#include "ocpaudit/generator/extremal.hpp"

#include "sampled_extremal.hpp"

// NOTE: the generator deliberately integrates with Boost.Odeint directly and not
// with ocpaudit's propagator, so that the reference solutions are independent of
// the code under audit.

#include <algorithm>
#include <cmath>

namespace ocpaudit::generator {

namespace {

std::span<const double> state_part(const extremal_state& y) { return {y.data(), 4}; }
std::span<const double> costate_part(const extremal_state& y) { return {y.data() + 4, 4}; }

} // namespace

void extremal_system::operator()(const extremal_state& y, extremal_state& dydt, double /*t*/) const
{
    if (!(y[0] > 0.0) || !std::isfinite(y[0])) throw detail::left_domain{"r left (0, inf)"};
    const std::array<double, 1> u{steering_angle(m_model, y)};
    m_model.dynamics(state_part(y), u, std::span<double>(dydt.data(), 4));
    m_model.costate_dynamics(state_part(y), u, costate_part(y), std::span<double>(dydt.data() + 4, 4));
}

double steering_angle(const sail2d_polar& model, const extremal_state& y)
{
    // NOTE: where lambda_u = lambda_v = 0 (a flyby's tf, by transversality) H does
    // not depend on alpha and the steering law is undefined; fed the ~1e-12 left
    // over by Newton it returns an arbitrary angle, and the RK stages that land
    // exactly on tf then spoil x(tf) by ~1e-8. There the control is continued by
    // its left limit: lambda(t) ~ lambda(tf) + dH/dx(tf) (tf - t), so the angle is
    // the steering law of the direction (dH/du, dH/dv) = -(lambda_u', lambda_v'),
    // which for this model does not depend on alpha (the sail acts in u', v' only
    // through r and alpha). vanishing_costate is relative to max |lambda|: far
    // below any costate of an extremal away from that point, far above the noise.
    constexpr double vanishing_costate = 1e-9;
    std::array<double, 1> u{};
    const double scale = std::max({std::abs(y[4]), std::abs(y[5]), std::abs(y[6]), std::abs(y[7])});
    if (std::hypot(y[6], y[7]) <= vanishing_costate * scale) {
        std::array<double, 4> dlambda{};
        model.costate_dynamics(state_part(y), u, costate_part(y), dlambda);
        const std::array<double, 4> limit{y[4], y[5], -dlambda[2], -dlambda[3]};
        model.optimal_control(state_part(y), limit, u);
        return u[0];
    }
    model.optimal_control(state_part(y), costate_part(y), u);
    return u[0];
}

double minimum_time_hamiltonian(const sail2d_polar& model, const extremal_state& y)
{
    const std::array<double, 1> u{steering_angle(model, y)};
    return model.hamiltonian(state_part(y), u, costate_part(y), 1.0);
}

propagation_result propagate_extremal(const sail2d_polar& model, const extremal_state& y0,
                                      std::span<const double> times, const integration_settings& settings)
{
    return detail::sample_extremal(extremal_system(model), y0, times, settings);
}

} // namespace ocpaudit::generator
