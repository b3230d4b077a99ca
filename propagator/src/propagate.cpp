#include "ocpaudit/propagator/propagate.hpp"

#include "control_interpolants.hpp"

#include "ocpaudit/propagator/chained_propagation.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>

#include <array>
#include <vector>

namespace ocpaudit {

namespace {

std::string where(const phase& ph)
{
    return ph.name.empty() ? std::string("phase") : fmt::format("phase '{}'", ph.name);
}

void check_shape(const model& m, const phase& ph, bool with_costates)
{
    const auto nx = static_cast<std::size_t>(m.nx());
    if (nx < 1 || nx * (with_costates ? 2 : 1) > detail::max_stack_components
        || static_cast<std::size_t>(m.nu()) > detail::max_stack_components)
        throw_input_error(where(ph) + ": model " + m.id(), fmt::format("nx = {}, nu = {}", m.nx(), m.nu()),
                          fmt::format("at most {} propagated components", detail::max_stack_components));
    if (ph.nodes() < 1 || ph.states.rows() != ph.nodes() || ph.states.cols() != m.nx())
        throw_input_error(where(ph) + ": states", fmt::format("{} x {}", ph.states.rows(), ph.states.cols()),
                          fmt::format("{} x {} (nodes x nx of {})", ph.nodes(), m.nx(), m.id()));
    if (with_costates) {
        if (!ph.costates) throw_input_error(where(ph) + ": costates", "none", "costates for the adjoint propagation");
        if (ph.costates->rows() != ph.nodes() || ph.costates->cols() != m.nx())
            throw_input_error(where(ph) + ": costates", fmt::format("{} x {}", ph.costates->rows(), ph.costates->cols()),
                              fmt::format("{} x {} (nodes x nx of {})", ph.nodes(), m.nx(), m.id()));
    }
}

phase_propagation run_at(std::span<const double> times, const integrator& integ, const rhs_function& rhs,
                         const std::vector<double>& y0, std::span<const double> max_steps)
{
    integration_result r = max_steps.empty() ? integ.integrate(rhs, y0, times)
                                             : integrate_with_step_bounds(rhs, y0, times, max_steps, integ.settings());
    phase_propagation out;
    out.success = r.success;
    out.message = std::move(r.message);
    out.states = std::move(r.y);
    out.stats = r.stats;
    return out;
}

phase_propagation run(const phase& ph, const integrator& integ, const rhs_function& rhs, const std::vector<double>& y0,
                      std::span<const double> max_steps)
{
    const std::vector<double> times(ph.time.data(), ph.time.data() + ph.time.size());
    return run_at(times, integ, rhs, y0, max_steps);
}

std::vector<double> first_state(const model& m, const phase& ph)
{
    std::vector<double> y0(static_cast<std::size_t>(m.nx()));
    for (Eigen::Index j = 0; j < m.nx(); ++j) y0[static_cast<std::size_t>(j)] = ph.states(0, j);
    return y0;
}

} // namespace

phase_propagation propagate_states(const model& m, const phase& ph, const control_interpolant& u,
                                   const integrator& integ, std::span<const double> max_steps)
{
    check_shape(m, ph, false);
    return run(ph, integ, control_rhs(m, u), first_state(m, ph), max_steps);
}

phase_propagation propagate_states_at(const model& m, const phase& ph, const control_interpolant& u,
                                      const integrator& integ, std::span<const double> times)
{
    check_shape(m, ph, false);
    if (times.empty() || times.front() != ph.time(0))
        throw_input_error(where(ph) + ": sample times",
                          times.empty() ? std::string("none") : fmt::format("first at t = {}", times.front()),
                          fmt::format("the first at the first node's time t = {}", ph.time(0)));
    return run_at(times, integ, control_rhs(m, u), first_state(m, ph), {});
}

phase_propagation propagate_with_adjoint(const model& m, const phase& ph, const control_interpolant& u,
                                         const integrator& integ, std::span<const double> max_steps)
{
    check_shape(m, ph, true);
    const auto nx = static_cast<std::size_t>(m.nx());
    const auto nu = static_cast<std::size_t>(m.nu());
    const rhs_function rhs = [&m, &u, nx, nu](double t, std::span<const double> y, std::span<double> dydt) {
        std::array<double, detail::max_stack_components> control; // the first nu entries are written
        const std::span<double> control_view(control.data(), nu);
        const std::span<const double> x = y.first(nx), lambda = y.subspan(nx, nx);
        u.evaluate(t, x, control_view);
        m.dynamics(x, control_view, dydt.first(nx));
        m.costate_dynamics(x, control_view, lambda, dydt.subspan(nx, nx));
    };
    std::vector<double> y0(2 * nx);
    for (std::size_t j = 0; j < nx; ++j) {
        y0[j] = ph.states(0, static_cast<Eigen::Index>(j));
        y0[nx + j] = (*ph.costates)(0, static_cast<Eigen::Index>(j));
    }
    return run(ph, integ, rhs, y0, max_steps);
}

} // namespace ocpaudit
