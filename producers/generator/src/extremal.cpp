#include "ocpaudit/generator/extremal.hpp"

// NOTE: the generator deliberately integrates with Boost.Odeint directly and not
// with ocpaudit's propagator, so that the reference solutions are independent of
// the code under audit.
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>
#include <exception>

namespace ocpaudit::generator {

namespace odeint = boost::numeric::odeint;

namespace {

std::span<const double> state_part(const extremal_state& y) { return {y.data(), 4}; }
std::span<const double> costate_part(const extremal_state& y) { return {y.data() + 4, 4}; }

/// Thrown from inside odeint's loop to abandon a propagation that has left the
/// domain of the model; caught in propagate_extremal and turned into a result.
struct left_domain {
    std::string reason;
};

} // namespace

void extremal_system::operator()(const extremal_state& y, extremal_state& dydt, double /*t*/) const
{
    if (!(y[0] > 0.0) || !std::isfinite(y[0])) throw left_domain{"r left (0, inf)"};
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

// NOTE: g++ 12 reports -Wmaybe-uninitialized inside odeint's stepper copy
// constructors (its buffers are resized before first use); silenced here only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
propagation_result propagate_extremal(const sail2d_polar& model, const extremal_state& y0,
                                      std::span<const double> times, const integration_settings& settings)
{
    propagation_result result;
    if (times.empty()) {
        result.ok = true;
        return result;
    }
    result.samples.reserve(times.size());
    extremal_state y = y0;
    using error_stepper = odeint::runge_kutta_fehlberg78<extremal_state>;
    odeint::controlled_runge_kutta<error_stepper> stepper(
        odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(settings.abs_tol,
                                                                                                 settings.rel_tol));
    try {
        odeint::integrate_times(stepper, extremal_system(model), y, times.begin(), times.end(),
                                settings.initial_step,
                                [&](const extremal_state& s, double) { result.samples.push_back(s); },
                                odeint::max_step_checker(static_cast<int>(settings.max_steps)));
    } catch (const left_domain& e) {
        result.samples.clear();
        result.failure = e.reason;
        return result;
    } catch (const std::exception& e) {
        result.samples.clear();
        result.failure = std::string("odeint: ") + e.what();
        return result;
    }
    for (const auto& s : result.samples)
        for (double v : s)
            if (!std::isfinite(v)) {
                result.samples.clear();
                result.failure = "non-finite state or costate";
                return result;
            }
    if (result.samples.size() != times.size()) {
        result.samples.clear();
        result.failure = "integration returned fewer samples than requested";
        return result;
    }
    result.ok = true;
    return result;
}
#pragma GCC diagnostic pop

} // namespace ocpaudit::generator
