#include "odeint_integrator.hpp"

#include "ocpaudit/propagator/time_budget.hpp"

#include "inline_state.hpp"
#include "integration_support.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <exception>
#include <vector>

namespace ocpaudit::detail {

namespace {

namespace odeint = boost::numeric::odeint;

// NOTE: a_x = 1, a_dxdt = 0 gives odeint's error weight eps_abs + eps_rel |x|,
// the same weight SUNDIALS uses, so one rel_tol means the same in both families
// (odeint's default a_dxdt = 1 also loosens the test by dt |dx/dt|).
constexpr double error_weight_x = 1.0;
constexpr double error_weight_dxdt = 0.0;

/// The steppers over one state type and its algebra.
template <class State, class Algebra>
struct odeint_steppers {
    using dopri5_stepper = odeint::runge_kutta_dopri5<State, double, State, double, Algebra>;
    using dopri5_controlled = odeint::controlled_runge_kutta<dopri5_stepper>;
    using dopri5_dense = odeint::dense_output_runge_kutta<dopri5_controlled>;
    using rkf78_stepper = odeint::runge_kutta_fehlberg78<State, double, State, double, Algebra>;
    using rkf78_controlled = odeint::controlled_runge_kutta<rkf78_stepper>;
    using bs_controlled = odeint::bulirsch_stoer<State, double, State, double, Algebra>;
    using bs_dense = odeint::bulirsch_stoer_dense_out<State, double, State, double, Algebra>;
};

/// The odeint system: forwards to the counting rhs.
struct system_adapter {
    counting_rhs* rhs;
    template <class State>
    void operator()(const State& x, State& dxdt, double t) const
    {
        (*rhs)(t, x, dxdt);
    }
};

template <class Controlled>
Controlled make_rk_controlled(const integrator_settings& s)
{
    using checker = typename Controlled::error_checker_type;
    using adjuster = typename Controlled::step_adjuster_type;
    return Controlled(checker(s.abs_tol, s.rel_tol, error_weight_x, error_weight_dxdt), adjuster(s.max_step));
}

/// NOTE: the time budget is looked at every 1024 steps (a clock read costs about
/// as much as a right-hand side), and at every output time.
constexpr long budget_check_mask = 1023;

/// Steps a controlled stepper to every output time, never over one: the step
/// before an output is shortened to land on it exactly.
template <class Controlled, class State>
void run_node_to_node(Controlled& stepper, system_adapter sys, const integrator_settings& s,
                      std::span<const double> times, State& x, integration_result& result, const char* name)
{
    double t = times[0];
    double dt = first_step(s, times);
    for (std::size_t i = 1; i < times.size(); ++i) {
        const double t_end = times[i];
        long steps_here = 0;
        if (time_budget_ran_out()) {
            fail(result, i, fmt::format("odeint {}: {} at t = {:.17g}", name, time_budget_message(), t));
            return;
        }
        while (t < t_end) {
            if ((steps_here & budget_check_mask) == budget_check_mask && time_budget_ran_out()) {
                fail(result, i, fmt::format("odeint {}: {} at t = {:.17g}", name, time_budget_message(), t));
                return;
            }
            if (steps_here >= max_steps_per_interval) {
                fail(result, i, fmt::format("odeint {}: more than {} steps before output {} at t = {:.17g}", name,
                                            max_steps_per_interval, i, t));
                return;
            }
            double dt_try = dt;
            if (s.max_step > 0.0) dt_try = std::min(dt_try, s.max_step);
            const bool shortened = t + dt_try >= t_end;
            if (shortened) dt_try = t_end - t;
            const double t_before = t;
            if (stepper.try_step(sys, x, t, dt_try) == odeint::success) {
                ++result.stats.steps;
                ++steps_here;
                if (shortened) {
                    // NOTE: t_before + (t_end - t_before) can miss t_end by an ulp;
                    // the output time is the node time itself. The suggested step
                    // after a shortened step is no better than the one before it.
                    t = t_end;
                    dt = std::max(dt, dt_try);
                } else {
                    dt = dt_try;
                }
                if (!all_finite(x)) {
                    fail(result, i, fmt::format("odeint {}: non-finite state at t = {:.17g}", name, t));
                    return;
                }
            } else {
                dt = dt_try;
                if (!(t_before + dt > t_before)) {
                    fail(result, i, fmt::format("odeint {}: step size underflow at t = {:.17g}", name, t));
                    return;
                }
            }
        }
        store_row(result, i, x);
    }
    result.success = true;
}

/// Lets a dense-output stepper take its own steps and interpolates the outputs.
template <class Dense, class State>
void run_dense(Dense& stepper, system_adapter sys, const integrator_settings& s, std::span<const double> times,
               State& x, integration_result& result, const char* name)
{
    stepper.initialize(x, times[0], first_step(s, times));
    std::size_t i = 1;
    long steps_here = 0;
    while (i < times.size()) {
        while (i < times.size() && times[i] <= stepper.current_time()) {
            stepper.calc_state(times[i], x);
            store_row(result, i, x);
            ++i;
            steps_here = 0;
        }
        if (i == times.size()) break;
        if ((steps_here & budget_check_mask) == 0 && time_budget_ran_out()) {
            fail(result, i, fmt::format("odeint {}: {} at t = {:.17g}", name, time_budget_message(),
                                        stepper.current_time()));
            return;
        }
        if (steps_here >= max_steps_per_interval) {
            fail(result, i, fmt::format("odeint {}: more than {} steps before output {} at t = {:.17g}", name,
                                        max_steps_per_interval, i, stepper.current_time()));
            return;
        }
        const double t_before = stepper.current_time();
        stepper.do_step(sys);
        ++result.stats.steps;
        ++steps_here;
        if (!all_finite(stepper.current_state())) {
            fail(result, i, fmt::format("odeint {}: non-finite state at t = {:.17g}", name, stepper.current_time()));
            return;
        }
        if (!(stepper.current_time() > t_before)) {
            fail(result, i, fmt::format("odeint {}: step size underflow at t = {:.17g}", name, t_before));
            return;
        }
    }
    result.success = true;
}

/// Integrates over State with Algebra; every result is the same whichever pair
/// (both algebras apply odeint's operations element by element in index order).
template <class State, class Algebra>
void integrate_with(const integrator_settings& s, system_adapter sys, std::span<const double> y0,
                    std::span<const double> times, integration_result& result)
{
    const char* name = to_string(s.kind);
    State x(y0.begin(), y0.end());
    using steppers = odeint_steppers<State, Algebra>;
    // NOTE: odeint signals a step-size adjustment that never succeeds (and the
    // user's rhs may signal anything) by throwing; a failure is a value here.
    try {
        switch (s.kind) {
        case integrator_kind::odeint_dopri5:
            if (s.node_to_node) {
                auto stepper = make_rk_controlled<typename steppers::dopri5_controlled>(s);
                run_node_to_node(stepper, sys, s, times, x, result, name);
            } else {
                typename steppers::dopri5_dense stepper(make_rk_controlled<typename steppers::dopri5_controlled>(s));
                run_dense(stepper, sys, s, times, x, result, name);
            }
            break;
        case integrator_kind::odeint_rkf78: {
            // NOTE: odeint has no dense output for Fehlberg 7(8), so it stops at
            // every output whatever node_to_node says.
            auto stepper = make_rk_controlled<typename steppers::rkf78_controlled>(s);
            run_node_to_node(stepper, sys, s, times, x, result, name);
            break;
        }
        case integrator_kind::odeint_bulirsch_stoer:
            if (s.node_to_node) {
                typename steppers::bs_controlled stepper(s.abs_tol, s.rel_tol, error_weight_x, error_weight_dxdt,
                                                         s.max_step);
                run_node_to_node(stepper, sys, s, times, x, result, name);
            } else {
                typename steppers::bs_dense stepper(s.abs_tol, s.rel_tol, error_weight_x, error_weight_dxdt,
                                                    s.max_step);
                run_dense(stepper, sys, s, times, x, result, name);
            }
            break;
        default:
            fail(result, 1, fmt::format("odeint: {} is not an odeint integrator", name));
            break;
        }
    } catch (const std::exception& e) {
        // Rows integrated before the exception stay valid.
        Eigen::Index first_unset = 1;
        while (first_unset < result.y.rows() && !std::isnan(result.y(first_unset, 0))) ++first_unset;
        fail(result, static_cast<std::size_t>(first_unset), fmt::format("odeint {}: {}", name, e.what()));
    }
}

} // namespace

integration_result odeint_integrator::integrate(const rhs_function& rhs, std::span<const double> y0,
                                                std::span<const double> times) const
{
    integration_result result;
    if (!begin_integration(result, y0, times, fmt::format("odeint {}", to_string(m_settings.kind)))) return result;
    counting_rhs counter(rhs);
    // NOTE: a stepper over inline_state holds its buffers (2.2 KB each) inline:
    // 38 KB of stack for rkf78's, the largest.
    if (y0.size() <= inline_state_capacity)
        integrate_with<inline_state, inline_state_algebra>(m_settings, system_adapter{&counter}, y0, times, result);
    else
        integrate_with<std::vector<double>, odeint::range_algebra>(m_settings, system_adapter{&counter}, y0, times,
                                                                   result);
    result.stats.rhs_calls = counter.calls();
    return result;
}

} // namespace ocpaudit::detail
