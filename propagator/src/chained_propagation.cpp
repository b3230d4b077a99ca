#include "ocpaudit/propagator/chained_propagation.hpp"

#include "control_interpolants.hpp"
#include "integration_support.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace ocpaudit {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// The contract of the chain's callers (validate_solution holds the file's own
/// rules: phases, knots = phases - 1, N >= 2, shapes, delta_v of nx).
void check_solution(const model& m, const solution& sol, std::size_t n_controls)
{
    bool fits = !sol.phases.empty() && sol.knots.size() + 1 == sol.phases.size() && n_controls == sol.phases.size();
    for (const phase& ph : sol.phases) fits = fits && ph.nodes() >= 2 && ph.states.cols() == m.nx();
    if (!fits)
        throw std::logic_error(fmt::format("propagate_chained: {} phases, {} knots and {} control interpolants for "
                                           "model '{}'; expected a validated solution (validate_solution) and one "
                                           "interpolant per phase",
                                           sol.phases.size(), sol.knots.size(), n_controls, m.id()));
}

knot_crossing cross_knot(const model& m, const solution& sol, std::size_t k, const Eigen::VectorXd& before,
                         const chain_settings& chain)
{
    const knot& kn = sol.knots[k];
    knot_crossing out;
    out.kind = kn.kind;
    out.body = kn.body;
    out.state_before = before;
    out.time_gap = sol.phases[k + 1].t0() - sol.phases[k].tf();
    out.applied = true;
    std::optional<knot_jump> jump;
    if (chain.rule) jump = chain.rule(k, before);
    if (!jump) jump = file_delta_v_jump(sol, k, before);
    if (jump->state_after.size() != m.nx() || jump->jacobian.rows() != m.nx() || jump->jacobian.cols() != m.nx()
        || jump->jump_error.size() != m.nx())
        throw std::logic_error(fmt::format("knot rule '{}' at knot {}: a jump of {} components, a {} x {} Jacobian "
                                           "and a {}-component error for a model of {} states",
                                           jump->rule, k, jump->state_after.size(), jump->jacobian.rows(),
                                           jump->jacobian.cols(), jump->jump_error.size(), m.nx()));
    out.rule = std::move(jump->rule);
    out.state_after = std::move(jump->state_after);
    out.jump_jacobian = std::move(jump->jacobian);
    out.jump_error = std::move(jump->jump_error);
    out.turn_angle = jump->turn_angle;
    out.v_inf = jump->v_inf;
    return out;
}

knot_crossing unapplied_crossing(const knot& kn)
{
    knot_crossing out;
    out.kind = kn.kind;
    out.body = kn.body;
    out.rule = "not applied: phase failed";
    return out;
}

} // namespace

rhs_function control_rhs(const model& m, const control_interpolant& u)
{
    return [&m, &u](double t, std::span<const double> x, std::span<double> dxdt) { u.dynamics(m, t, x, dxdt); };
}

knot_jump file_delta_v_jump(const solution& sol, std::size_t k, const Eigen::VectorXd& before)
{
    const knot& kn = sol.knots.at(k);
    const phase& from = sol.phases.at(k);
    const phase& to = sol.phases.at(k + 1);
    const Eigen::VectorXd sol_last = from.states.row(from.nodes() - 1).transpose();
    const Eigen::VectorXd sol_next = to.states.row(0).transpose();
    const Eigen::VectorXd delta = kn.delta_v ? *kn.delta_v : Eigen::VectorXd(sol_next - sol_last);
    knot_jump out;
    out.rule = kn.delta_v ? "file delta_v" : "node difference";
    out.state_after = before + delta;
    out.jacobian = Eigen::MatrixXd::Identity(before.size(), before.size());
    out.jump_error = sol_last + delta - sol_next;
    return out;
}

std::vector<double> knot_aware_max_steps(const phase& ph, bool knot_before, bool knot_after,
                                         const integrator_settings& settings, const chain_settings& chain)
{
    if (chain.knot_window < 0)
        throw std::invalid_argument(
            fmt::format("chain_settings.knot_window: found {}, expected >= 0 (0: no bound)", chain.knot_window));
    if (!(chain.knot_step_fraction > 0.0) || !std::isfinite(chain.knot_step_fraction))
        throw std::invalid_argument(fmt::format(
            "chain_settings.knot_step_fraction: found {}, expected a finite value > 0", chain.knot_step_fraction));
    const Eigen::Index intervals = std::max<Eigen::Index>(ph.nodes() - 1, 0);
    std::vector<double> out(static_cast<std::size_t>(intervals), settings.max_step);
    for (Eigen::Index i = 0; i < intervals; ++i) {
        const bool near = (knot_before && i < chain.knot_window) || (knot_after && i >= intervals - chain.knot_window);
        if (!near) continue;
        const double bound = (ph.time(i + 1) - ph.time(i)) / chain.knot_step_fraction;
        double& h = out[static_cast<std::size_t>(i)];
        h = h > 0.0 ? std::min(h, bound) : bound;
    }
    return out;
}

integration_result integrate_with_step_bounds(const rhs_function& rhs, std::span<const double> y0,
                                              std::span<const double> times, std::span<const double> max_steps,
                                              const integrator_settings& settings)
{
    if (times.size() < 2) return make_integrator(settings)->integrate(rhs, y0, times);
    integration_result out = detail::start_result(y0, times.size());
    if (max_steps.size() + 1 != times.size()) {
        detail::fail(out, 1, fmt::format("{} step bounds for {} output times, expected {}", max_steps.size(),
                                         times.size(), times.size() - 1));
        return out;
    }
    out.success = true;
    std::vector<double> start(y0.begin(), y0.end());
    std::size_t i = 0;
    while (i + 1 < times.size()) {
        std::size_t j = i + 1; // segment: intervals i .. j-1 share one bound
        while (j + 1 < times.size() && max_steps[j] == max_steps[i]) ++j;
        integrator_settings s = settings;
        s.max_step = max_steps[i];
        const integration_result seg = make_integrator(s)->integrate(rhs, start, times.subspan(i, j - i + 1));
        out.stats.steps += seg.stats.steps;
        out.stats.rhs_calls += seg.stats.rhs_calls;
        for (std::size_t row = 1; row < j - i + 1; ++row)
            out.y.row(static_cast<Eigen::Index>(i + row)) = seg.y.row(static_cast<Eigen::Index>(row));
        if (!seg.success) {
            // the segment's rows up to its failure stay; the rows after it are NaN
            detail::fail(out, j + 1,
                         fmt::format("nodes {} to {} (t = {:.17g} to {:.17g}): {}", i, j, times[i], times[j],
                                     seg.message));
            return out;
        }
        for (std::size_t c = 0; c < start.size(); ++c)
            start[c] = out.y(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(c));
        i = j;
    }
    return out;
}

chained_result propagate_chained(const model& m, const solution& sol,
                                 std::span<const control_interpolant* const> controls,
                                 const integrator_settings& settings, const chain_settings& chain)
{
    check_solution(m, sol, controls.size());
    const std::size_t n_phases = sol.phases.size();
    const Eigen::Index nx = m.nx();

    chained_result out;
    out.success = true;
    Eigen::VectorXd start = sol.phases[0].states.row(0).transpose();
    for (std::size_t k = 0; k < n_phases; ++k) {
        const phase& ph = sol.phases[k];
        phase_propagation prop;
        if (!out.success) {
            prop.message = "not propagated: an earlier phase failed";
            prop.states = Eigen::MatrixXd::Constant(ph.nodes(), nx, nan);
            out.phases.push_back(std::move(prop));
            if (k + 1 < n_phases) out.knots.push_back(unapplied_crossing(sol.knots[k]));
            continue;
        }
        const std::vector<double> steps = knot_aware_max_steps(ph, k > 0, k + 1 < n_phases, settings, chain);
        const rhs_function rhs = control_rhs(m, *controls[k]);
        const std::vector<double> y0(start.data(), start.data() + nx);
        integration_result r = integrate_with_step_bounds(rhs, y0, std::span(ph.time.data(), ph.time.size()), steps,
                                                          settings);
        prop.success = r.success;
        prop.message = std::move(r.message);
        prop.states = std::move(r.y);
        prop.stats = r.stats;
        out.stats.steps += r.stats.steps;
        out.stats.rhs_calls += r.stats.rhs_calls;
        if (!prop.success) {
            out.success = false;
            out.message = fmt::format("phase {}: {}", k, prop.message);
        }
        if (k + 1 < n_phases) {
            if (prop.success) {
                out.knots.push_back(cross_knot(m, sol, k, prop.states.row(ph.nodes() - 1).transpose(), chain));
                start = out.knots.back().state_after;
            } else {
                out.knots.push_back(unapplied_crossing(sol.knots[k]));
            }
        }
        out.phases.push_back(std::move(prop));
    }
    return out;
}

chained_result propagate_chained(const model& m, const solution& sol, interpolant_kind kind,
                                 const integrator_settings& settings, const chain_settings& chain)
{
    const phase_interpolants u = make_phase_interpolants(kind, sol, m);
    return propagate_chained(m, sol, u.view, settings, chain);
}

phase_interpolants make_phase_interpolants(interpolant_kind kind, const solution& sol, const model& m)
{
    return make_phase_interpolants(std::vector<interpolant_kind>(sol.phases.size(), kind), sol, m);
}

phase_interpolants make_phase_interpolants(const std::vector<interpolant_kind>& kinds, const solution& sol,
                                           const model& m)
{
    if (kinds.size() != sol.phases.size())
        throw_input_error(sol.source + ": interpolants", fmt::format("{} kinds", kinds.size()),
                          fmt::format("one per phase ({})", sol.phases.size()));
    phase_interpolants out;
    for (std::size_t k = 0; k < sol.phases.size(); ++k) {
        out.owned.push_back(make_control_interpolant(kinds[k], sol.phases[k], m));
        out.view.push_back(out.owned.back().get());
    }
    return out;
}

} // namespace ocpaudit
