#include "ocpaudit/propagator/state_transition.hpp"

#include "control_interpolants.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ocpaudit {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t max_nx = detail::max_stack_components;
// NOTE: central differences of f when the model has no analytic Jacobian:
// the step eps^(1/3) (scaled by max(1, |x_j|)) balances the h^2 truncation
// against the eps/h rounding, leaving ~eps^(2/3) ~ 4e-11 relative error in A.
const double fd_relative_step = std::cbrt(std::numeric_limits<double>::epsilon());

void jacobian(const model& m, std::span<const double> x, std::span<const double> u, std::span<double> jac)
{
    if (m.dynamics_jacobian(x, u, jac)) return;
    const std::size_t nx = x.size();
    std::array<double, max_nx> xp{}, fp{}, fm{};
    std::copy(x.begin(), x.end(), xp.begin());
    for (std::size_t j = 0; j < nx; ++j) {
        const double h = fd_relative_step * std::max(1.0, std::abs(x[j]));
        xp[j] = x[j] + h;
        m.dynamics(std::span<const double>(xp.data(), nx), u, std::span<double>(fp.data(), nx));
        xp[j] = x[j] - h;
        m.dynamics(std::span<const double>(xp.data(), nx), u, std::span<double>(fm.data(), nx));
        xp[j] = x[j];
        for (std::size_t i = 0; i < nx; ++i) jac[i * nx + j] = (fp[i] - fm[i]) / (2.0 * h);
    }
}

} // namespace

phase_transition propagate_with_stm(const model& m, const phase& ph, const control_interpolant& u,
                                    const integrator_settings& settings, const Eigen::VectorXd& x0,
                                    std::span<const double> max_steps)
{
    const auto nx = static_cast<std::size_t>(m.nx());
    const auto nu = static_cast<std::size_t>(m.nu());
    const std::string where = ph.name.empty() ? std::string("phase") : fmt::format("phase '{}'", ph.name);
    if (nx < 1 || nx > max_nx || nu > max_nx)
        throw_input_error(where + ": model " + m.id(), fmt::format("nx = {}, nu = {}", nx, nu),
                          fmt::format("1 <= nx <= {}, nu <= {} for the state-transition matrix", max_nx, max_nx));
    if (ph.nodes() < 1 || static_cast<std::size_t>(x0.size()) != nx)
        throw_input_error(where + ": initial state", fmt::format("{} entries, {} nodes", x0.size(), ph.nodes()),
                          fmt::format("{} entries (nx) and at least one node", nx));

    const rhs_function rhs = [&m, &u, nx, nu](double t, std::span<const double> y, std::span<double> dydt) {
        std::array<double, max_nx> control; // the first nu entries are written
        std::array<double, max_nx * max_nx> a;
        const std::span<double> control_view(control.data(), nu);
        const std::span<const double> x = y.first(nx);
        u.evaluate(t, x, control_view);
        m.dynamics(x, control_view, dydt.first(nx));
        jacobian(m, x, control_view, std::span<double>(a.data(), nx * nx));
        const double* phi = y.data() + nx;
        double* dphi = dydt.data() + nx;
        for (std::size_t i = 0; i < nx; ++i)
            for (std::size_t j = 0; j < nx; ++j) {
                double s = 0.0;
                for (std::size_t l = 0; l < nx; ++l) s += a[i * nx + l] * phi[l * nx + j];
                dphi[i * nx + j] = s;
            }
    };
    std::vector<double> y0(nx + nx * nx, 0.0);
    for (std::size_t j = 0; j < nx; ++j) {
        y0[j] = x0(static_cast<Eigen::Index>(j));
        y0[nx + j * nx + j] = 1.0;
    }
    const std::span<const double> times(ph.time.data(), static_cast<std::size_t>(ph.time.size()));
    const std::vector<double> uniform(times.empty() ? 0 : times.size() - 1, settings.max_step);
    const integration_result r =
        integrate_with_step_bounds(rhs, y0, times, max_steps.empty() ? std::span<const double>(uniform) : max_steps,
                                   settings);

    phase_transition out;
    out.success = r.success;
    out.message = r.message;
    out.stats = r.stats;
    const auto n = static_cast<Eigen::Index>(nx);
    out.states = r.y.leftCols(n);
    for (Eigen::Index i = 0; i < r.y.rows(); ++i) {
        Eigen::MatrixXd phi(n, n);
        for (Eigen::Index a = 0; a < n; ++a)
            for (Eigen::Index b = 0; b < n; ++b) phi(a, b) = r.y(i, n + a * n + b);
        out.stm.push_back(std::move(phi));
    }
    return out;
}

phase_transition propagate_with_stm(const model& m, const phase& ph, const control_interpolant& u,
                                    const integrator_settings& settings)
{
    if (ph.states.rows() < 1 || ph.states.cols() != m.nx())
        throw_input_error(ph.name.empty() ? std::string("phase: states") : fmt::format("phase '{}': states", ph.name),
                          fmt::format("{} x {}", ph.states.rows(), ph.states.cols()),
                          fmt::format("N x {} (nx of {})", m.nx(), m.id()));
    return propagate_with_stm(m, ph, u, settings, ph.states.row(0).transpose());
}

miss_attribution attribute_final_miss(const model& m, const solution& sol,
                                      std::span<const control_interpolant* const> controls,
                                      const integrator_settings& settings, const chain_settings& chain,
                                      const chained_result& chained)
{
    const std::size_t n_phases = sol.phases.size();
    if (n_phases == 0 || controls.size() != n_phases || sol.knots.size() + 1 != n_phases
        || chained.phases.size() != n_phases || chained.knots.size() + 1 != n_phases)
        throw_input_error(sol.source + ": miss attribution",
                          fmt::format("{} phases, {} knots, {} interpolants, chained {} phases and {} knots", n_phases,
                                      sol.knots.size(), controls.size(), chained.phases.size(), chained.knots.size()),
                          "one interpolant per phase and a chained propagation of this solution");
    const Eigen::Index nx = m.nx();
    miss_attribution out;
    if (!chained.success) {
        out.message = "chained propagation failed: " + chained.message;
        return out;
    }
    for (std::size_t k = 0; k < n_phases; ++k) {
        const phase& ph = sol.phases[k];
        const std::vector<double> steps = knot_aware_max_steps(ph, k > 0, k + 1 < n_phases, settings, chain);
        const phase_transition tr =
            propagate_with_stm(m, ph, *controls[k], settings, ph.states.row(0).transpose(), steps);
        out.stats.steps += tr.stats.steps;
        out.stats.rhs_calls += tr.stats.rhs_calls;
        if (!tr.success) {
            out.message = fmt::format("phase {} state-transition propagation: {}", k, tr.message);
            return out;
        }
        out.phase_stm.push_back(tr.stm.back());
        out.phase_errors.push_back((tr.states.row(ph.nodes() - 1) - ph.states.row(ph.nodes() - 1)).transpose());
    }
    out.phase_contributions.assign(n_phases, Eigen::VectorXd::Zero(nx));
    out.knot_contributions.assign(n_phases - 1, Eigen::VectorXd::Zero(nx));
    out.phase_gain.assign(n_phases, Eigen::MatrixXd());
    out.knot_gain.assign(n_phases - 1, Eigen::MatrixXd());
    Eigen::MatrixXd g = Eigen::MatrixXd::Identity(nx, nx);
    for (std::size_t k = n_phases; k-- > 0;) {
        out.phase_contributions[k] = g * out.phase_errors[k];
        out.phase_gain[k] = g;
        if (k == 0) break;
        const knot_crossing& kc = chained.knots[k - 1];
        const Eigen::MatrixXd g_phi = g * out.phase_stm[k];
        out.knot_contributions[k - 1] = g_phi * kc.jump_error;
        out.knot_gain[k - 1] = g_phi;
        g = g_phi * kc.jump_jacobian;
    }
    out.predicted = Eigen::VectorXd::Zero(nx);
    for (const auto& c : out.phase_contributions) out.predicted += c;
    for (const auto& c : out.knot_contributions) out.predicted += c;
    const phase& last = sol.phases.back();
    out.actual = (chained.phases.back().states.row(last.nodes() - 1) - last.states.row(last.nodes() - 1)).transpose();
    out.success = true;
    return out;
}

} // namespace ocpaudit
