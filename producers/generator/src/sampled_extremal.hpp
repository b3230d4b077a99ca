#pragma once
// The generator's one way to sample an extremal at given times (extremal.cpp,
// spherical_extremal.cpp): Boost.Odeint's controlled runge_kutta_fehlberg78
// stepping exactly onto each time, and what ends a propagation early.

#include "ocpaudit/generator/extremal.hpp"

#include <boost/numeric/odeint.hpp>

#include <cmath>
#include <exception>
#include <span>
#include <string>

namespace ocpaudit::generator::detail {

/// Thrown from inside odeint's loop by a system whose state has left its
/// model's domain; sample_extremal turns it into a result.
struct left_domain {
    std::string reason;
};

// NOTE: g++ 12 reports -Wmaybe-uninitialized inside odeint's stepper copy
// constructors (its buffers are resized before first use); silenced here only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
/// The states of @p system from @p y0 at each of @p times (ascending, the first
/// the start), or the reason it stopped: left_domain, an odeint failure, a
/// non-finite sample, or fewer samples than times.
template <class State, class System>
sampled_propagation<State> sample_extremal(const System& system, const State& y0, std::span<const double> times,
                                           const integration_settings& settings)
{
    namespace odeint = boost::numeric::odeint;
    sampled_propagation<State> result;
    if (times.empty()) {
        result.ok = true;
        return result;
    }
    result.samples.reserve(times.size());
    State y = y0;
    using error_stepper = odeint::runge_kutta_fehlberg78<State>;
    odeint::controlled_runge_kutta<error_stepper> stepper(
        odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(settings.abs_tol,
                                                                                                 settings.rel_tol));
    try {
        odeint::integrate_times(stepper, system, y, times.begin(), times.end(), settings.initial_step,
                                [&](const State& s, double) { result.samples.push_back(s); },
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

} // namespace ocpaudit::generator::detail
