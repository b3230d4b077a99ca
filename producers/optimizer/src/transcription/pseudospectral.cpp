#include "ocpaudit/optimizer/pseudospectral.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/optimizer/control_jacobians.hpp"
#include "ocpaudit/optimizer/costate_closure.hpp"
#include "ocpaudit/optimizer/ps_segments.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <Eigen/QR>
#include <boost/numeric/odeint/integrate/integrate_n_steps.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace ocpaudit::optimizer {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// IPOPT's value for "no bound".
constexpr double no_bound = 2e19;
// NOTE: central differences of exact first derivatives for the Hessian blocks:
// the step cbrt(eps) max(1, |z|) balances truncation (h^2 f''') and rounding
// (eps / h); measured on the sail dynamics the blocks agree with fourth-order
// differences to ~1e-10 relative, far below what Newton's local rate needs.
const double hessian_step = std::cbrt(std::numeric_limits<double>::epsilon());
// NOTE: a primal variable within this distance of a bound counts as active there:
// its KKT row carries IPOPT's bound multiplier, which the closure does not model,
// so the row is left out. IPOPT's interior point stays ~tol away from bounds that
// are not active.
constexpr double active_bound_distance = 1e-7;

/// The Hessian block of a function over the variables index(0 .. n-1) of @p xs,
/// by central differences of its exact @p gradient (a vector over the same n),
/// symmetrised. @p xs is restored on return.
template <class Index_of, class Gradient>
Eigen::MatrixXd differenced_hessian(std::vector<double>& xs, int n, Index_of index, Gradient gradient)
{
    Eigen::MatrixXd h(n, n);
    for (int i = 0; i < n; ++i) {
        const auto v = static_cast<std::size_t>(index(i));
        const double z = xs[v], step = hessian_step * std::max(1.0, std::abs(z));
        xs[v] = z + step;
        const Eigen::VectorXd gp = gradient(xs);
        xs[v] = z - step;
        const Eigen::VectorXd gm = gradient(xs);
        xs[v] = z;
        h.col(i) = (gp - gm) / (2.0 * step);
    }
    return 0.5 * (h + h.transpose());
}

struct phase_layout {
    int n = 0;
    Index offset = 0;      ///< first variable of the phase
    Index defect_row = 0;  ///< first defect row
    /// The nodes whose defects are rows: all n, or the first n - 1 on a steering-line
    /// phase (see ps_nlp).
    int collocated = 0;
    Eigen::VectorXd tau, w;
    Eigen::MatrixXd d;
    /// A steering-line phase: its line's first variable (the values over the line's
    /// components, then the free slopes) and its first steering row (control c, node k
    /// at steering_row(p, c, k)); -1 otherwise.
    Index line_offset = -1, steering_row = -1;
};

/// The transcribed NLP. Variables per phase: X(k, j) at offset + j N + k, U(k, c)
/// at offset + nx N + c N + k, t0 and tf after them; then the free parameters; then the
/// lines of the steering-line phases (ps_phase::steering).
/// Rows: the defects of each phase (state j, node k at defect_row + j M + k, M = N
/// collocated nodes, N - 1 on a steering-line phase), then
/// the problem's events, then one duration row per phase, then the steering rows of the
/// steering-line phases: u_k - u*(x_k, lambda(t_k)) = 0 (with periodic controls, the
/// difference taken modulo the period).
/// NOTE: a steering-line phase collocates the dynamics at its first N - 1 nodes only,
/// and its costates do not come from the covector mapping (solve_pseudospectral).
/// With all N LGL defects, its states (N per component, the first one fixed by the
/// knot before it) would have to meet N defects each through the line's few free
/// numbers alone: at least nx - 3 more conditions than unknowns, which free controls
/// absorb and a line cannot (measured on the rendezvous's bracket: the constraint
/// Jacobian's smallest singular values fell from 4.5e-4 to 1.8e-9 and 1.9e-7, on
/// alternating multipliers of the bracket's r and theta defects, and IPOPT ended
/// 0.17 TU long; free controls at the end nodes as absorbers have no authority over the
/// cost there, and IPOPT ended at the acceptable level). Interpolating N nodes and
/// collocating N - 1 from the knot, the segment is an initial-value problem in the
/// line's numbers (of order N - 1). The LGL covector mapping needs all N defects (its
/// quadrature is exact to degree 2 N - 3; on N - 1 of the nodes only to N - 2): on the
/// cycler it gave a closure residual of 0.46 over every phase, so the steering-line
/// phase is left out of the closure and its costates are fitted (line_costates).
class ps_nlp final : public Ipopt::TNLP {
public:
    ps_nlp(const ps_problem& problem, const model& m, const ps_settings& settings, const ps_result* warm)
        : m_problem(problem), m_model(m), m_warm(warm), m_nx(m.nx()), m_nu(m.nu()),
          m_phases(static_cast<int>(problem.phases.size())), m_params(static_cast<int>(problem.free_parameters.size())),
          m_periodic(settings.periodic_controls), m_lo(static_cast<std::size_t>(m_nu)), m_hi(static_cast<std::size_t>(m_nu))
    {
        m.control_bounds(m_lo, m_hi);
        for (std::size_t p = 0; p < problem.phases.size(); ++p) {
            auto& shift = m_shift.emplace_back();
            if (!m_periodic || !problem.phases[p].fixed_branch) continue;
            if (warm == nullptr || warm->phases.size() != problem.phases.size())
                throw_input_error(fmt::format("phase '{}' on a fixed branch", problem.phases[p].name),
                                  warm == nullptr ? "no warm start" : fmt::format("a warm start of {} phases", warm->phases.size()),
                                  fmt::format("a warm start of the problem's {} phases", problem.phases.size()));
            const auto& ph = warm->phases[p];
            const Eigen::Index mid = ph.controls.rows() / 2;
            for (int c = 0; c < m_nu; ++c) {
                const auto i = static_cast<std::size_t>(c);
                const double u = ph.controls(mid, c);
                shift.push_back(u - wrap_control(u, m_lo[i], m_hi[i]));
            }
        }
        for (std::size_t p = 0; p < problem.phases.size(); ++p) {
            const auto& spec = problem.phases[p];
            auto& held = m_held.emplace_back();
            if (!spec.hold_first_control && !spec.hold_last_control) continue;
            if (m_shift[p].empty())
                throw_input_error(fmt::format("phase '{}' with held end controls", spec.name), "no fixed branch",
                                  "a fixed branch (the held controls sit on its bounds)");
            const auto& ph = warm->phases[p];
            const auto hold = [&](Eigen::Index row, int k) {
                for (int c = 0; c < m_nu; ++c) {
                    const auto i = static_cast<std::size_t>(c);
                    const double lo = m_lo[i] + m_shift[p][i], hi = m_hi[i] + m_shift[p][i];
                    const double u = ph.controls(row, c);
                    held.push_back({k, c, std::abs(u - lo) <= std::abs(u - hi) ? lo : hi});
                }
            };
            const auto last = ph.controls.rows() - 1;
            const int n = spec.nodes > 0 ? spec.nodes : settings.nodes;
            if (spec.hold_first_control) hold(0, 0);
            if (spec.hold_last_control) hold(last, n - 1);
        }
        Index offset = 0, row = 0;
        for (const auto& spec : problem.phases) {
            phase_layout l;
            l.n = spec.nodes > 0 ? spec.nodes : settings.nodes;
            if (l.n < 3) throw_input_error(fmt::format("phase '{}'", spec.name), fmt::format("{} nodes", l.n),
                                           "at least 3 LGL nodes");
            l.offset = offset;
            l.defect_row = row;
            l.collocated = spec.steering ? l.n - 1 : l.n;
            l.tau = lgl_nodes(l.n);
            l.w = lgl_weights(l.n);
            l.d = lgl_differentiation_matrix(l.n);
            offset += (m_nx + m_nu) * l.n + 2;
            row += m_nx * l.collocated;
            m_layout.push_back(std::move(l));
        }
        m_param_offset = offset;
        m_variables = offset + m_params;
        m_event_row = row;
        m_events = static_cast<Index>(problem.constraints.size()) + m_phases;
        m_constraints = row + m_events;
        for (int p = 0; p < m_phases; ++p) {
            const auto& spec = problem.phases[static_cast<std::size_t>(p)];
            if (!spec.steering) continue;
            require_steering_line(p);
            auto& l = m_layout[p];
            l.line_offset = m_variables;
            m_variables += line_variables(p);
            l.steering_row = m_constraints;
            m_constraints += m_nu * l.n;
        }
        m_nz = m_phases * (2 * m_nx + 2) + m_params;
        for (int p = 0; p < m_phases; ++p) {
            for (int j = 0; j < m_nx; ++j) m_z_index.push_back(xi(p, 0, j));
            for (int j = 0; j < m_nx; ++j) m_z_index.push_back(xi(p, m_layout[p].n - 1, j));
            m_z_index.push_back(t0i(p));
            m_z_index.push_back(tfi(p));
        }
        for (int i = 0; i < m_params; ++i) m_z_index.push_back(m_param_offset + i);
        build_hessian_structure();
    }

    [[nodiscard]] Index xi(int p, int k, int j) const { return m_layout[p].offset + j * m_layout[p].n + k; }
    [[nodiscard]] Index ui(int p, int k, int c) const
    {
        return m_layout[p].offset + m_nx * m_layout[p].n + c * m_layout[p].n + k;
    }
    [[nodiscard]] Index t0i(int p) const { return m_layout[p].offset + (m_nx + m_nu) * m_layout[p].n; }
    [[nodiscard]] Index tfi(int p) const { return t0i(p) + 1; }
    [[nodiscard]] static bool is_held(const steering_line& line, int i)
    {
        return std::find(line.held.begin(), line.held.end(), i) != line.held.end();
    }
    /// Calls @p f(p, c, k, nv) for every steering row: phase p, control c, node k, with nv
    /// the number of variables the row's u* depends on (steering_index).
    template <class F>
    void for_each_steering_row(F f) const
    {
        for (int p = 0; p < m_phases; ++p) {
            if (m_layout[p].steering_row < 0) continue;
            const int nv = m_nx + line_variables(p) + 2;
            for (int c = 0; c < m_nu; ++c)
                for (int k = 0; k < m_layout[p].n; ++k) f(p, c, k, nv);
        }
    }
    /// The steering row of control c at node k of steering-line phase p.
    [[nodiscard]] Index steering_row(int p, int c, int k) const
    {
        return m_layout[p].steering_row + c * m_layout[p].n + k;
    }
    /// The number of line variables of steering-line phase p: 2 n less the held ones.
    [[nodiscard]] int line_variables(int p) const
    {
        const auto& line = *m_problem.phases[static_cast<std::size_t>(p)].steering;
        return 2 * static_cast<int>(line.components.size()) - static_cast<int>(line.held.size());
    }
    /// The variables a steering row of node k of phase p depends on through u*: x_k,
    /// the line, t0 and tf (i = 0 .. nx + line_variables + 1).
    [[nodiscard]] Index steering_index(int p, int k, int i) const
    {
        const int nl = line_variables(p);
        if (i < m_nx) return xi(p, k, i);
        if (i < m_nx + nl) return m_layout[p].line_offset + (i - m_nx);
        return i == m_nx + nl ? t0i(p) : tfi(p);
    }
    /// The line of steering-line phase p at the variables @p x: value and slope over its components.
    void line_at(int p, const Number* x, Eigen::VectorXd& value, Eigen::VectorXd& slope) const
    {
        const auto& line = *m_problem.phases[static_cast<std::size_t>(p)].steering;
        const auto n = static_cast<int>(line.components.size());
        const Index o = m_layout[p].line_offset;
        value = line.value;
        slope = line.slope;
        for (int i = 0, free = 0; i < 2 * n; ++i)
            if (!is_held(line, i)) (i < n ? value(i) : slope(i - n)) = x[o + free++];
    }
    /// u*_c at node k of steering-line phase p and its gradient over steering_index(p, k, .).
    double steering_law(int p, int k, int c, const Number* x, Eigen::VectorXd* gradient) const
    {
        const auto& line = *m_problem.phases[static_cast<std::size_t>(p)].steering;
        const auto& l = m_layout[p];
        const auto n = static_cast<int>(line.components.size());
        Eigen::VectorXd value, slope;
        line_at(p, x, value, slope);
        const double t0 = x[t0i(p)], tf = x[tfi(p)], s = 0.5 * (l.tau(k) + 1.0), t = t0 + s * (tf - t0);
        std::vector<double> xk(static_cast<std::size_t>(m_nx)), lambda(line.costate.data(), line.costate.data() + m_nx),
            u(static_cast<std::size_t>(m_nu)), du_dx(static_cast<std::size_t>(m_nu * m_nx)), du_dl(du_dx.size());
        for (int j = 0; j < m_nx; ++j) xk[static_cast<std::size_t>(j)] = x[xi(p, k, j)];
        for (int i = 0; i < n; ++i)
            lambda[static_cast<std::size_t>(line.components[static_cast<std::size_t>(i)])] = value(i) + (t - line.t_ref) * slope(i);
        m_model.optimal_control(xk, lambda, u);
        if (gradient == nullptr) return u[static_cast<std::size_t>(c)];
        if (!optimal_control_jacobian(m_model, xk, lambda, du_dx, du_dl))
            throw_input_error(fmt::format("model '{}', phase '{}' node {}", m_model.id(),
                                          m_problem.phases[static_cast<std::size_t>(p)].name, k),
                              "no derivative of the steering law there",
                              "a model with a steering-law derivative (control_jacobians.hpp) and a line off the law's singular points");
        auto& g = *gradient;
        const int nl = line_variables(p);
        g = Eigen::VectorXd::Zero(m_nx + nl + 2);
        const auto row = static_cast<std::size_t>(c * m_nx);
        for (int j = 0; j < m_nx; ++j) g(j) = du_dx[row + static_cast<std::size_t>(j)];
        double dt = 0.0; // du*_c / dt along the line
        for (int i = 0, free = 0; i < 2 * n; ++i) {
            const double d = du_dl[row + static_cast<std::size_t>(line.components[static_cast<std::size_t>(i % n)])];
            if (i < n) dt += d * slope(i);
            if (!is_held(line, i)) g(m_nx + free++) = i < n ? d : d * (t - line.t_ref);
        }
        g(m_nx + nl) = dt * (1.0 - s);
        g(m_nx + nl + 1) = dt * s;
        return u[static_cast<std::size_t>(c)];
    }
    /// The steering row's value: u - u*, modulo the period with periodic controls.
    [[nodiscard]] double steering_residual(int c, double u, double u_star) const
    {
        const auto i = static_cast<std::size_t>(c);
        return m_periodic ? std::remainder(u - u_star, m_hi[i] - m_lo[i]) : u - u_star;
    }
    [[nodiscard]] Index variables() const { return m_variables; }
    [[nodiscard]] Index constraints() const { return m_constraints; }
    [[nodiscard]] const phase_layout& layout(int p) const { return m_layout[p]; }
    [[nodiscard]] Index event_row() const { return m_event_row; }
    /// The first steering row (the constraint count without steering-line phases).
    [[nodiscard]] Index first_steering_row() const { return m_event_row + m_events; }
    [[nodiscard]] Index param_offset() const { return m_param_offset; }
    /// The distance of control c at node k of phase p beyond its fixed branch's bounds
    /// (0 inside them or without fixed branches), rad.
    [[nodiscard]] double branch_overshoot(int p, int k, int c, const std::vector<double>& x) const
    {
        const auto& branch = m_shift[static_cast<std::size_t>(p)];
        if (branch.empty()) return 0.0;
        const auto i = static_cast<std::size_t>(c);
        const double v = x[static_cast<std::size_t>(ui(p, k, c))] - branch[i];
        return std::max({0.0, m_lo[i] - v, v - m_hi[i]});
    }

    bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override
    {
        n = m_variables;
        m = m_constraints;
        nnz_jac_g = 0;
        for (const auto& l : m_layout) nnz_jac_g += m_nx * l.collocated * (l.n + (m_nx - 1) + m_nu + 2);
        nnz_jac_g += m_events * m_nz;
        for (int p = 0; p < m_phases; ++p)
            if (m_layout[p].steering_row >= 0) nnz_jac_g += m_nu * m_layout[p].n * (1 + m_nx + line_variables(p) + 2);
        nnz_h_lag = static_cast<Index>(m_hessian_entries.size());
        style = C_STYLE;
        return true;
    }

    bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index /*m*/, Number* g_l, Number* g_u) override
    {
        std::fill(x_l, x_l + n, -no_bound);
        std::fill(x_u, x_u + n, no_bound);
        for (int p = 0; p < m_phases; ++p) {
            // Bounded, unless periodic; on its branch's bounds on a fixed branch.
            const auto& branch = m_shift[static_cast<std::size_t>(p)];
            for (int c = 0; c < m_nu && (!m_periodic || !branch.empty()); ++c) {
                const auto i = static_cast<std::size_t>(c);
                const double shift = branch.empty() ? 0.0 : branch[i];
                for (int k = 0; k < m_layout[p].n; ++k) {
                    x_l[ui(p, k, c)] = m_lo[i] + shift;
                    x_u[ui(p, k, c)] = m_hi[i] + shift;
                }
            }
            for (const auto& h : m_held[static_cast<std::size_t>(p)])
                x_l[ui(p, h.node, h.control)] = x_u[ui(p, h.node, h.control)] = h.value;
            const auto& spec = m_problem.phases[static_cast<std::size_t>(p)];
            x_l[t0i(p)] = spec.t0_lower;
            x_u[t0i(p)] = spec.t0_upper;
        }
        for (int i = 0; i < m_params; ++i) {
            x_l[m_param_offset + i] = m_problem.free_parameters[static_cast<std::size_t>(i)].lower;
            x_u[m_param_offset + i] = m_problem.free_parameters[static_cast<std::size_t>(i)].upper;
        }
        std::fill(g_l, g_l + m_event_row, 0.0);
        std::fill(g_u, g_u + m_event_row, 0.0);
        Index row = m_event_row;
        for (const auto& c : m_problem.constraints) {
            g_l[row] = c.lower;
            g_u[row] = c.upper;
            ++row;
        }
        for (const auto& spec : m_problem.phases) {
            g_l[row] = spec.duration_lower;
            g_u[row] = spec.duration_upper;
            ++row;
        }
        std::fill(g_l + row, g_l + m_constraints, 0.0);
        std::fill(g_u + row, g_u + m_constraints, 0.0);
        return true;
    }

    bool get_starting_point(Index /*n*/, bool init_x, Number* x, bool init_z, Number* /*z_L*/, Number* /*z_U*/,
                            Index /*m*/, bool init_lambda, Number* /*lambda*/) override
    {
        if (!init_x || init_z || init_lambda) return false;
        for (int p = 0; p < m_phases; ++p) {
            const auto& spec = m_problem.phases[static_cast<std::size_t>(p)];
            const auto& l = m_layout[p];
            if (m_warm != nullptr) {
                warm_phase(p, x);
                for (const auto& h : m_held[static_cast<std::size_t>(p)]) x[ui(p, h.node, h.control)] = h.value;
                continue;
            }
            for (int k = 0; k < l.n; ++k) {
                const double s = 0.5 * (l.tau(k) + 1.0);
                for (int j = 0; j < m_nx; ++j) x[xi(p, k, j)] = spec.guess_x0(j) + s * (spec.guess_xf(j) - spec.guess_x0(j));
                for (int c = 0; c < m_nu; ++c) x[ui(p, k, c)] = spec.guess_control(c);
            }
            x[t0i(p)] = spec.guess_t0;
            x[tfi(p)] = spec.guess_tf;
        }
        for (int p = 0; p < m_phases; ++p) {
            if (m_layout[p].line_offset < 0) continue;
            const auto& line = *m_problem.phases[static_cast<std::size_t>(p)].steering;
            const auto n = static_cast<int>(line.components.size());
            for (int i = 0, free = 0; i < 2 * n; ++i)
                if (!is_held(line, i)) x[m_layout[p].line_offset + free++] = i < n ? line.value(i) : line.slope(i - n);
        }
        for (int i = 0; i < m_params; ++i)
            x[m_param_offset + i] = m_warm != nullptr && m_warm->parameters.size() == m_params
                                        ? m_warm->parameters(i)
                                        : m_problem.free_parameters[static_cast<std::size_t>(i)].guess;
        return true;
    }

    bool eval_f(Index /*n*/, const Number* x, bool /*new_x*/, Number& obj_value) override
    {
        obj_value = objective_ad(x).value();
        return true;
    }

    bool eval_grad_f(Index n, const Number* x, bool /*new_x*/, Number* grad_f) override
    {
        std::fill(grad_f, grad_f + n, 0.0);
        const auto o = objective_ad(x);
        for (Index i = 0; i < m_nz; ++i)
            if (o.derivatives().size() == m_nz) grad_f[m_z_index[static_cast<std::size_t>(i)]] += o.derivatives()(i);
        return true;
    }

    bool eval_g(Index /*n*/, const Number* x, bool /*new_x*/, Index /*m*/, Number* g) override
    {
        std::vector<double> xk(static_cast<std::size_t>(m_nx)), uk(static_cast<std::size_t>(m_nu)),
            fk(static_cast<std::size_t>(m_nx));
        for (int p = 0; p < m_phases; ++p) {
            const auto& l = m_layout[p];
            const double half = 0.5 * (x[tfi(p)] - x[t0i(p)]);
            for (int k = 0; k < l.collocated; ++k) {
                node_values(p, k, x, xk, uk);
                m_model.dynamics(xk, uk, fk);
                for (int j = 0; j < m_nx; ++j) {
                    double dx = 0.0;
                    for (int i = 0; i < l.n; ++i) dx += l.d(k, i) * x[xi(p, i, j)];
                    g[l.defect_row + j * l.collocated + k] = dx - half * fk[static_cast<std::size_t>(j)];
                }
            }
        }
        const auto e = events_ad(x);
        for (std::size_t i = 0; i < e.size(); ++i) g[m_event_row + static_cast<Index>(i)] = e[i].value();
        for_each_steering_row([&](int p, int c, int k, int /*nv*/) {
            g[steering_row(p, c, k)] = steering_residual(c, x[ui(p, k, c)], steering_law(p, k, c, x, nullptr));
        });
        return true;
    }

    bool eval_jac_g(Index /*n*/, const Number* x, bool /*new_x*/, Index /*m*/, Index /*nele_jac*/, Index* i_row,
                    Index* j_col, Number* values) override
    {
        const bool structure = values == nullptr;
        Index e = 0;
        auto put = [&](Index row, Index col, double v) {
            if (structure) {
                i_row[e] = row;
                j_col[e] = col;
            } else {
                values[e] = v;
            }
            ++e;
        };
        Eigen::MatrixXd a(m_nx, m_nx), b(m_nx, m_nu);
        Eigen::VectorXd f(m_nx);
        for (int p = 0; p < m_phases; ++p) {
            const auto& l = m_layout[p];
            const double half = structure ? 0.0 : 0.5 * (x[tfi(p)] - x[t0i(p)]);
            for (int k = 0; k < l.collocated; ++k) {
                if (!structure) node_jacobian(p, k, x, f, a, b);
                for (int j = 0; j < m_nx; ++j) {
                    const Index row = l.defect_row + j * l.collocated + k;
                    for (int i = 0; i < l.n; ++i)
                        put(row, xi(p, i, j), structure ? 0.0 : l.d(k, i) - (i == k ? half * a(j, j) : 0.0));
                    for (int s = 0; s < m_nx; ++s)
                        if (s != j) put(row, xi(p, k, s), structure ? 0.0 : -half * a(j, s));
                    for (int c = 0; c < m_nu; ++c) put(row, ui(p, k, c), structure ? 0.0 : -half * b(j, c));
                    put(row, t0i(p), structure ? 0.0 : 0.5 * f(j));
                    put(row, tfi(p), structure ? 0.0 : -0.5 * f(j));
                }
            }
        }
        std::vector<ad_scalar> ev;
        if (!structure) ev = events_ad(x);
        for (Index r = 0; r < m_events; ++r)
            for (Index i = 0; i < m_nz; ++i) {
                double v = 0.0;
                if (!structure && ev[static_cast<std::size_t>(r)].derivatives().size() == m_nz)
                    v = ev[static_cast<std::size_t>(r)].derivatives()(i);
                put(m_event_row + r, m_z_index[static_cast<std::size_t>(i)], v);
            }
        Eigen::VectorXd grad;
        for_each_steering_row([&](int p, int c, int k, int nv) {
            if (!structure) steering_law(p, k, c, x, &grad);
            put(steering_row(p, c, k), ui(p, k, c), 1.0);
            for (int i = 0; i < nv; ++i) put(steering_row(p, c, k), steering_index(p, k, i), structure ? 0.0 : -grad(i));
        });
        return true;
    }

    bool eval_h(Index /*n*/, const Number* x, bool /*new_x*/, Number obj_factor, Index /*m*/, const Number* lambda,
                bool /*new_lambda*/, Index /*nele_hess*/, Index* i_row, Index* j_col, Number* values) override
    {
        if (values == nullptr) {
            for (std::size_t e = 0; e < m_hessian_entries.size(); ++e) {
                i_row[e] = m_hessian_entries[e].first;
                j_col[e] = m_hessian_entries[e].second;
            }
            return true;
        }
        std::fill(values, values + m_hessian_entries.size(), 0.0);
        auto add = [&](Index r, Index c, double v) {
            if (r < c) std::swap(r, c);
            values[m_hessian_index.at({r, c})] += v;
        };
        // Defects: -(Delta/2) nu_k . f(z_k), z_k = (x_k, u_k), Delta = tf - t0.
        const int nzk = m_nx + m_nu;
        Eigen::MatrixXd a(m_nx, m_nx), b(m_nx, m_nu);
        Eigen::VectorXd f(m_nx), nu(m_nx);
        std::vector<double> xs(x, x + m_variables);
        for (int p = 0; p < m_phases; ++p) {
            const auto& l = m_layout[p];
            const double half = 0.5 * (x[tfi(p)] - x[t0i(p)]);
            for (int k = 0; k < l.collocated; ++k) {
                for (int j = 0; j < m_nx; ++j) nu(j) = lambda[l.defect_row + j * l.collocated + k];
                const auto index = [&](int i) { return i < m_nx ? xi(p, k, i) : ui(p, k, i - m_nx); };
                const auto gradient = [&](const std::vector<double>& at) {
                    node_jacobian(p, k, at.data(), f, a, b);
                    Eigen::VectorXd g(nzk);
                    g << a.transpose() * nu, b.transpose() * nu;
                    return g;
                };
                const Eigen::VectorXd g0 = gradient(xs);
                const Eigen::MatrixXd hk = differenced_hessian(xs, nzk, index, gradient);
                for (int i = 0; i < nzk; ++i) {
                    for (int c = 0; c <= i; ++c) add(index(i), index(c), -half * hk(i, c));
                    add(tfi(p), index(i), -0.5 * g0(i));
                    add(t0i(p), index(i), 0.5 * g0(i));
                }
            }
        }
        // Steering rows: -mu u*_c(x_k, lambda(t_k)), differences of its exact gradient.
        for_each_steering_row([&](int p, int c, int k, int nv) {
            const double mu = lambda[steering_row(p, c, k)];
            if (mu == 0.0) return;
            const auto index = [&](int i) { return steering_index(p, k, i); };
            const auto gradient = [&](const std::vector<double>& at) {
                Eigen::VectorXd g;
                steering_law(p, k, c, at.data(), &g);
                return g;
            };
            const Eigen::MatrixXd hs = differenced_hessian(xs, nv, index, gradient);
            for (int i = 0; i < nv; ++i)
                for (int j = 0; j < i + 1; ++j) add(index(i), index(j), -mu * hs(i, j));
        });
        // Objective and events: differences of their AutoDiff gradients in z.
        const auto boundary_gradient = [&](const std::vector<double>& at) {
            Eigen::VectorXd g = Eigen::VectorXd::Zero(m_nz);
            const auto o = objective_ad(at.data());
            if (o.derivatives().size() == m_nz) g += obj_factor * o.derivatives();
            const auto ev = events_ad(at.data());
            for (std::size_t r = 0; r < ev.size(); ++r)
                if (ev[r].derivatives().size() == m_nz)
                    g += lambda[m_event_row + static_cast<Index>(r)] * ev[r].derivatives();
            return g;
        };
        const Eigen::MatrixXd hz = differenced_hessian(
            xs, static_cast<int>(m_nz), [&](int i) { return m_z_index[static_cast<std::size_t>(i)]; },
            boundary_gradient);
        for (Index i = 0; i < m_nz; ++i)
            for (Index c = 0; c <= i; ++c) {
                const double v = hz(i, c);
                if (v != 0.0)
                    add(m_z_index[static_cast<std::size_t>(i)], m_z_index[static_cast<std::size_t>(c)], v);
            }
        return true;
    }

    void finalize_solution(Ipopt::SolverReturn /*status*/, Index n, const Number* x, const Number* z_l,
                           const Number* z_u, Index m, const Number* /*g*/, const Number* lambda,
                           Number /*obj_value*/, const Ipopt::IpoptData* ip_data,
                           Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override
    {
        m_x.assign(x, x + n);
        m_z_lower.assign(z_l, z_l + n);
        m_z_upper.assign(z_u, z_u + n);
        m_lambda.assign(lambda, lambda + m);
        m_iterations = ip_data != nullptr ? ip_data->iter_count() : 0;
    }

    void node_values(int p, int k, const Number* x, std::vector<double>& xk, std::vector<double>& uk) const
    {
        for (int j = 0; j < m_nx; ++j) xk[static_cast<std::size_t>(j)] = x[xi(p, k, j)];
        for (int c = 0; c < m_nu; ++c) {
            const auto i = static_cast<std::size_t>(c);
            const double u = x[ui(p, k, c)];
            const auto& branch = m_shift[static_cast<std::size_t>(p)];
            uk[i] = !m_periodic ? u : branch.empty() ? wrap_control(u, m_lo[i], m_hi[i]) : u - branch[i];
        }
    }

    /// f, df/dx and df/du at node k of phase p, through the model interface.
    void node_jacobian(int p, int k, const Number* x, Eigen::VectorXd& f, Eigen::MatrixXd& a, Eigen::MatrixXd& b) const
    {
        std::vector<double> xk(static_cast<std::size_t>(m_nx)), uk(static_cast<std::size_t>(m_nu)),
            fk(static_cast<std::size_t>(m_nx)), jac(static_cast<std::size_t>(m_nx * m_nx)),
            unit(static_cast<std::size_t>(m_nx)), grad(static_cast<std::size_t>(m_nu));
        node_values(p, k, x, xk, uk);
        m_model.dynamics(xk, uk, fk);
        for (int j = 0; j < m_nx; ++j) f(j) = fk[static_cast<std::size_t>(j)];
        if (!m_model.dynamics_jacobian(xk, uk, jac))
            throw_input_error(fmt::format("model '{}'", m_model.id()), "no analytic dynamics_jacobian",
                              "a model with exact df/dx (the optimizer uses exact first derivatives)");
        for (int i = 0; i < m_nx; ++i)
            for (int j = 0; j < m_nx; ++j) a(i, j) = jac[static_cast<std::size_t>(i * m_nx + j)];
        // NOTE: df_i/du is dH/du with lambda = e_i and no running cost (H is linear
        // in lambda), so the model's exact control gradient gives the control columns.
        for (int i = 0; i < m_nx; ++i) {
            std::fill(unit.begin(), unit.end(), 0.0);
            unit[static_cast<std::size_t>(i)] = 1.0;
            m_model.hamiltonian_gradient_u(xk, uk, unit, grad);
            for (int c = 0; c < m_nu; ++c) b(i, c) = grad[static_cast<std::size_t>(c)];
        }
    }

    [[nodiscard]] std::vector<ad_scalar> boundary_ad(const Number* x) const
    {
        std::vector<ad_scalar> z(static_cast<std::size_t>(m_nz));
        for (Index i = 0; i < m_nz; ++i)
            z[static_cast<std::size_t>(i)] = ad_scalar(x[m_z_index[static_cast<std::size_t>(i)]], m_nz, i);
        return z;
    }

    [[nodiscard]] ad_scalar objective_ad(const Number* x) const
    {
        const auto z = boundary_ad(x);
        return m_problem.objective(ad_boundary(z, m_phases, m_nx));
    }

    /// The problem's events, then tf - t0 of every phase.
    [[nodiscard]] std::vector<ad_scalar> events_ad(const Number* x) const
    {
        const auto z = boundary_ad(x);
        const ad_boundary bz(z, m_phases, m_nx);
        auto e = m_problem.events ? m_problem.events(bz) : std::vector<ad_scalar>{};
        if (e.size() != m_problem.constraints.size())
            throw_input_error(fmt::format("problem '{}'", m_problem.name), fmt::format("{} event values", e.size()),
                              fmt::format("{} (one per constraint)", m_problem.constraints.size()));
        for (int p = 0; p < m_phases; ++p) e.push_back(bz.tf(p) - bz.t0(p));
        return e;
    }

    [[nodiscard]] const std::vector<double>& x() const { return m_x; }
    [[nodiscard]] const std::vector<double>& multipliers() const { return m_lambda; }
    [[nodiscard]] const std::vector<double>& bound_multipliers_lower() const { return m_z_lower; }
    [[nodiscard]] const std::vector<double>& bound_multipliers_upper() const { return m_z_upper; }
    [[nodiscard]] int iterations() const { return m_iterations; }
    [[nodiscard]] const std::vector<Index>& z_index() const { return m_z_index; }

private:
    /// @throws input_error for a steering line that does not fit the model or the phase.
    void require_steering_line(int p) const
    {
        const auto& spec = m_problem.phases[static_cast<std::size_t>(p)];
        const auto& line = *spec.steering;
        const auto n = static_cast<Eigen::Index>(line.components.size());
        const auto where = fmt::format("problem '{}', phase '{}', steering line", m_problem.name, spec.name);
        if (n < 1 || line.value.size() != n || line.slope.size() != n || line.costate.size() != m_nx)
            throw_input_error(where, fmt::format("{} components, {} values, {} slopes, {} costates", n,
                                                 line.value.size(), line.slope.size(), line.costate.size()),
                              fmt::format("one or more components, a value and a slope each, {} held costates", m_nx));
        for (const int j : line.components)
            if (j < 0 || j >= m_nx) throw_input_error(where, fmt::format("component {}", j), fmt::format("0 .. {}", m_nx - 1));
        bool gauge = false;
        for (const int i : line.held) {
            if (i < 0 || i >= 2 * n) throw_input_error(where, fmt::format("held coefficient {}", i), fmt::format("0 .. {}", 2 * n - 1));
            gauge = gauge || (i < n ? line.value(i) : line.slope(i - n)) != 0.0;
        }
        if (!gauge || static_cast<int>(line.held.size()) >= 2 * n)
            throw_input_error(where, fmt::format("{} held coefficients", line.held.size()),
                              "at least one nonzero (the law's scale gauge) and at least one free");
        if (spec.fixed_branch) throw_input_error(where, "a fixed branch as well", "one of the two");
    }

    void build_hessian_structure()
    {
        std::vector<std::pair<Index, Index>> entries;
        const int nzk = m_nx + m_nu;
        for (int p = 0; p < m_phases; ++p)
            for (int k = 0; k < m_layout[p].n; ++k) {
                const auto index = [&](int i) { return i < m_nx ? xi(p, k, i) : ui(p, k, i - m_nx); };
                for (int i = 0; i < nzk; ++i) {
                    for (int c = 0; c <= i; ++c) entries.emplace_back(index(i), index(c));
                    entries.emplace_back(tfi(p), index(i));
                    entries.emplace_back(t0i(p), index(i));
                }
            }
        for (Index i = 0; i < m_nz; ++i)
            for (Index c = 0; c <= i; ++c)
                entries.emplace_back(m_z_index[static_cast<std::size_t>(i)], m_z_index[static_cast<std::size_t>(c)]);
        for_each_steering_row([&](int p, int /*c*/, int k, int nv) {
            for (int i = 0; i < nv; ++i)
                for (int j = 0; j <= i; ++j) entries.emplace_back(steering_index(p, k, i), steering_index(p, k, j));
        });
        for (auto [r, c] : entries) {
            if (r < c) std::swap(r, c);
            if (m_hessian_index.emplace(std::make_pair(r, c), static_cast<Index>(m_hessian_entries.size())).second)
                m_hessian_entries.emplace_back(r, c);
        }
    }

    void warm_phase(int p, Number* x) const
    {
        const auto& l = m_layout[p];
        const auto& old = m_warm->phases[static_cast<std::size_t>(p)];
        const double t0 = old.time(0), tf = old.time(old.time.size() - 1);
        const auto guess = interpolate_phase(old, lgl_times(l.n, t0, tf));
        for (int k = 0; k < l.n; ++k) {
            for (int j = 0; j < m_nx; ++j) x[xi(p, k, j)] = guess.states(k, j);
            for (int c = 0; c < m_nu; ++c) x[ui(p, k, c)] = guess.controls(k, c);
        }
        x[t0i(p)] = t0;
        x[tfi(p)] = tf;
    }

    const ps_problem& m_problem;
    const model& m_model;
    const ps_result* m_warm;
    int m_nx, m_nu, m_phases, m_params;
    bool m_periodic;
    /// Per phase: on a fixed branch, per control the whole periods taken off the NLP's
    /// controls before the model sees them; empty: wrapped per node (or bounded).
    std::vector<std::vector<double>> m_shift;
    /// Per phase: the controls held on a bound (ps_phase::hold_first_control, hold_last_control).
    struct held_control {
        int node = 0, control = 0;
        double value = 0.0;
    };
    std::vector<std::vector<held_control>> m_held;
    std::vector<double> m_lo, m_hi; ///< the model's control bounds
    std::vector<phase_layout> m_layout;
    Index m_param_offset = 0, m_variables = 0, m_event_row = 0, m_events = 0, m_constraints = 0, m_nz = 0;
    std::vector<Index> m_z_index;
    std::vector<std::pair<Index, Index>> m_hessian_entries;
    std::map<std::pair<Index, Index>, Index> m_hessian_index;
    std::vector<double> m_x, m_z_lower, m_z_upper, m_lambda;
    int m_iterations = 0;
};

std::string status_text(Ipopt::ApplicationReturnStatus s)
{
    switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return fmt::format("IPOPT status {}", static_cast<int>(s));
    }
}

/// The constraint values and the bounds of the NLP at its solution, evaluated once.
struct solution_point {
    std::vector<double> g, xl, xu, gl, gu;
};

solution_point evaluate_solution(ps_nlp& nlp)
{
    const auto& x = nlp.x();
    const Index n = nlp.variables(), m = nlp.constraints();
    solution_point sp;
    sp.g.resize(static_cast<std::size_t>(m));
    sp.gl.resize(sp.g.size());
    sp.gu.resize(sp.g.size());
    sp.xl.resize(x.size());
    sp.xu.resize(x.size());
    nlp.eval_g(n, x.data(), true, m, sp.g.data());
    nlp.get_bounds_info(n, sp.xl.data(), sp.xu.data(), m, sp.gl.data(), sp.gu.data());
    return sp;
}

/// The closure system of the NLP at its solution (see costate_closure.hpp).
closure_system closure_of(ps_nlp& nlp, const solution_point& sp, int phases, int nx, int nu)
{
    const auto& x = nlp.x();
    const Index n = nlp.variables(), m = nlp.constraints();
    Index nnz = 0, nnz_h = 0, mm = 0, nn = 0;
    Ipopt::TNLP::IndexStyleEnum style{};
    nlp.get_nlp_info(nn, mm, nnz, nnz_h, style);
    std::vector<Index> rows(static_cast<std::size_t>(nnz)), cols(static_cast<std::size_t>(nnz));
    std::vector<double> vals(static_cast<std::size_t>(nnz));
    nlp.eval_jac_g(n, x.data(), true, m, nnz, rows.data(), cols.data(), nullptr);
    nlp.eval_jac_g(n, x.data(), true, m, nnz, nullptr, nullptr, vals.data());
    std::vector<Eigen::Triplet<double>> triplets;
    for (std::size_t e = 0; e < vals.size(); ++e)
        if (vals[e] != 0.0) triplets.emplace_back(rows[e], cols[e], vals[e]);
    closure_system sys;
    sys.nx = nx;
    sys.jacobian.resize(m, n);
    sys.jacobian.setFromTriplets(triplets.begin(), triplets.end());
    sys.objective_gradient.resize(n);
    nlp.eval_grad_f(n, x.data(), true, sys.objective_gradient.data());
    sys.free_variable.resize(static_cast<std::size_t>(n));
    for (std::size_t v = 0; v < static_cast<std::size_t>(n); ++v)
        sys.free_variable[v] = x[v] - sp.xl[v] > active_bound_distance && sp.xu[v] - x[v] > active_bound_distance;
    Eigen::VectorXd f(nx);
    Eigen::MatrixXd a(nx, nx), b(nx, nu);
    for (int p = 0; p < phases; ++p) {
        const auto& l = nlp.layout(p);
        closure_phase ph;
        ph.nodes = l.n;
        ph.defect_row = static_cast<int>(l.defect_row);
        ph.collocated = l.collocated;
        ph.duration = x[static_cast<std::size_t>(nlp.tfi(p))] - x[static_cast<std::size_t>(nlp.t0i(p))];
        ph.weights = l.w;
        ph.differentiation = l.d;
        nlp.node_jacobian(p, 0, x.data(), f, a, b);
        ph.dfdx_first = a;
        nlp.node_jacobian(p, l.n - 1, x.data(), f, a, b);
        ph.dfdx_last = a;
        sys.phases.push_back(std::move(ph));
    }
    // NOTE: only equality and active inequality events carry a multiplier; an
    // inactive one has mu = 0 (complementarity) and is left out, or its column
    // could absorb any KKT row it enters (a duration bound would absorb d/dtf).
    // A steering-line phase is left out (see ps_nlp): the KKT rows of its states and
    // controls and of its line, and its steering rows; its neighbours are linked through
    // it (closure_link) and its own costates fitted after the closure (line_costates).
    for (int p = 0; p < phases; ++p) {
        const auto& l = nlp.layout(p);
        if (l.line_offset < 0) continue;
        for (Index v = l.offset; v < nlp.t0i(p); ++v) sys.free_variable[static_cast<std::size_t>(v)] = false;
        for (int i = 0; i < nlp.line_variables(p); ++i)
            sys.free_variable[static_cast<std::size_t>(l.line_offset + i)] = false;
    }
    for (Index r = nlp.event_row(); r < nlp.first_steering_row(); ++r) {
        const auto i = static_cast<std::size_t>(r);
        if (sp.gl[i] == sp.gu[i] || sp.g[i] - sp.gl[i] < active_bound_distance ||
            sp.gu[i] - sp.g[i] < active_bound_distance)
            sys.event_rows.push_back(static_cast<int>(r));
    }
    sys.multipliers = Eigen::Map<const Eigen::VectorXd>(nlp.multipliers().data(), m);
    return sys;
}

/// The transition matrices of the costate equation lambda' = -dH/dx through
/// steering-line phase @p seg (states at its nodes, controls on @p line's law), one per
/// node: lambda(t_k) = T_k lambda(t_0) (the equation is linear in lambda). Classical
/// Runge-Kutta (Boost.Odeint's runge_kutta4) on the nx unit vectors, costate_substeps
/// steps per node interval, the states Lagrange-interpolated through the nodes and the
/// control the law of the line at each time.
std::vector<Eigen::MatrixXd> costate_transitions(const model& m, const ps_phase_result& seg, const steering_line& line)
{
    // NOTE: 400 steps per node interval: the cycler's turn (tau ~1e-4 TU) spans a few
    // node intervals of its bracket, so a step is < 1e-6 TU; RK4's error then
    // ~(h / tau)^4 ~ 1e-10 relative, far below the costates' own accuracy.
    constexpr int costate_substeps = 400;
    const int nx = m.nx(), nu = m.nu();
    const barycentric_lagrange states(seg.time, seg.states);
    std::vector<double> x(static_cast<std::size_t>(nx)), u(static_cast<std::size_t>(nu));
    const auto rate = [&](const std::vector<double>& l, std::vector<double>& dl, double t) {
        states.evaluate(t, x);
        const Eigen::VectorXd on_line = line.costate_at(t);
        m.optimal_control(x, {on_line.data(), static_cast<std::size_t>(nx)}, u);
        m.costate_dynamics(x, u, l, dl);
    };
    boost::numeric::odeint::runge_kutta4<std::vector<double>> stepper;
    const auto n = seg.time.size();
    std::vector<Eigen::MatrixXd> out(static_cast<std::size_t>(n), Eigen::MatrixXd(nx, nx));
    for (int j = 0; j < nx; ++j) {
        std::vector<double> l(static_cast<std::size_t>(nx), 0.0);
        l[static_cast<std::size_t>(j)] = 1.0;
        for (Eigen::Index k = 0; k < n; ++k) {
            if (k > 0) {
                const double h = (seg.time(k) - seg.time(k - 1)) / costate_substeps;
                boost::numeric::odeint::integrate_n_steps(stepper, rate, l, seg.time(k - 1), h, costate_substeps);
            }
            out[static_cast<std::size_t>(k)].col(j) = Eigen::Map<const Eigen::VectorXd>(l.data(), nx);
        }
    }
    return out;
}

/// NOTE: the weight of the knot rows in line_costates, against the line's angle-like
/// rows. At 1 (1e-6 of costate mismatch at a knot weighing as 1e-6 rad of the law's
/// argument) the fit bent lambda_r to follow the line's slope on the flyby's middle
/// fiftieth: H 1.7e-4 off its neighbours'; at 100, 3.5e-7 there and on the cycler's
/// bracket the same audit as at 1 (steering 0.135 deg, H within 4.3e-6); at 1e4 the
/// costates are the neighbours' carried and the law moves 5.8 deg off the line at the
/// cycler's turn (|p|min = 2e-5 there).
constexpr double line_fit_knot_weight = 100.0;

/// The costates of steering-line phase @p seg: the solution of the costate equation
/// through it (@p transitions, costate_transitions: linear in its first costate lambda_0) that agrees
/// best, in least squares, with the NLP's line on the line's components (up to the
/// line's scale c > 0, its gauge) and with the neighbouring phases' costates at the two
/// knots. Unknowns lambda_0 and c; rows: at each node and line component, the angle-like
/// residual ((Phi lambda_0)_j - c line_j) / |line|, and at each knot the costate
/// difference relative to the neighbour's |lambda|, times line_fit_knot_weight.
/// NOTE: why not the neighbours' costates carried alone: the law's angle moves by
/// delta p / |p|min at the turn's core, so 1e-6 in the primer is degrees there.
/// @throws input_error for a phase without neighbours.
Eigen::MatrixXd line_costates(const ps_phase_result& seg, const steering_line& line,
                              const std::vector<Eigen::MatrixXd>& transitions, const ps_phase_result* before,
                              const ps_phase_result* after)
{
    if (before == nullptr && after == nullptr)
        throw_input_error("steering-line phase", "no neighbouring phase", "a phase before or after it");
    const auto nx = static_cast<int>(line.costate.size());
    const auto n = seg.time.size();
    const auto phi = [&](int j, Eigen::Index k, Eigen::Index i) { return transitions[static_cast<std::size_t>(k)](i, j); };
    const auto nc = static_cast<Eigen::Index>(line.components.size());
    const Eigen::Index rows = n * nc + (before != nullptr ? nx : 0) + (after != nullptr ? nx : 0);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, nx + 1);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(rows);
    Eigen::Index r = 0;
    for (Eigen::Index k = 0; k < n; ++k) {
        const Eigen::VectorXd lambda = line.costate_at(seg.time(k));
        Eigen::VectorXd on_line(nc);
        for (Eigen::Index c = 0; c < nc; ++c) on_line(c) = lambda(line.components[static_cast<std::size_t>(c)]);
        const double size = on_line.norm();
        for (Eigen::Index c = 0; c < nc; ++c, ++r) {
            for (int j = 0; j < nx; ++j) a(r, j) = phi(j, k, line.components[static_cast<std::size_t>(c)]) / size;
            a(r, nx) = -on_line(c) / size;
        }
    }
    const auto knot = [&](const Eigen::VectorXd& target, Eigen::Index k) {
        const double size = target.norm() / line_fit_knot_weight;
        for (int i = 0; i < nx; ++i, ++r) {
            for (int j = 0; j < nx; ++j) a(r, j) = phi(j, k, i) / size;
            b(r) = target(i) / size;
        }
    };
    if (before != nullptr) knot(before->costates.row(before->costates.rows() - 1).transpose(), 0);
    if (after != nullptr) knot(after->costates.row(0).transpose(), n - 1);
    const Eigen::VectorXd z = a.colPivHouseholderQr().solve(b);
    Eigen::MatrixXd out(n, nx);
    for (Eigen::Index k = 0; k < n; ++k) out.row(k) = (transitions[static_cast<std::size_t>(k)] * z.head(nx)).transpose();
    return out;
}

/// Periodic controls of one phase on one branch: each node's control moved by whole
/// periods to the one nearest the node before. The NLP sees only f(wrap(u)), so each
/// node may sit on any branch at no cost (measured: a double-rendezvous segment whose
/// wrapped cone angle runs smoothly from -0.21 to -0.95 rad had a Legendre tail of
/// 0.16 on the NLP's values and 7.2e-7 on one branch); interpolating such nodes (a
/// warm start on a new mesh) or measuring their Legendre tail needs one branch.
void one_branch(Eigen::MatrixXd& u, const model& m)
{
    std::vector<double> lo(static_cast<std::size_t>(u.cols())), hi(lo.size());
    m.control_bounds(lo, hi);
    for (Eigen::Index c = 0; c < u.cols(); ++c)
        for (Eigen::Index k = 1; k < u.rows(); ++k)
            u(k, c) = nearest_branch(u(k, c), u(k - 1, c), lo[static_cast<std::size_t>(c)], hi[static_cast<std::size_t>(c)]);
}

/// The NLP's controls as the model takes them: wrapped into the model's bounds
/// with periodic controls, as they are otherwise.
Eigen::MatrixXd model_controls(const Eigen::MatrixXd& u, const model& m, bool periodic)
{
    if (!periodic) return u;
    std::vector<double> lo(static_cast<std::size_t>(u.cols())), hi(lo.size());
    m.control_bounds(lo, hi);
    Eigen::MatrixXd out = u;
    for (Eigen::Index c = 0; c < u.cols(); ++c)
        for (Eigen::Index k = 0; k < u.rows(); ++k)
            out(k, c) = wrap_control(u(k, c), lo[static_cast<std::size_t>(c)], hi[static_cast<std::size_t>(c)]);
    return out;
}

/// Phase @p p of the NLP's solution @p x: its LGL times, states and controls (as the NLP
/// holds them).
ps_phase_result phase_at_solution(const ps_nlp& nlp, const std::vector<double>& x, int p, int nx, int nu)
{
    const int n = nlp.layout(p).n;
    ps_phase_result r;
    r.time = lgl_times(n, x[static_cast<std::size_t>(nlp.t0i(p))], x[static_cast<std::size_t>(nlp.tfi(p))]);
    r.states.resize(n, nx);
    r.controls.resize(n, nu);
    for (int k = 0; k < n; ++k) {
        for (int j = 0; j < nx; ++j) r.states(k, j) = x[static_cast<std::size_t>(nlp.xi(p, k, j))];
        for (int c = 0; c < nu; ++c) r.controls(k, c) = x[static_cast<std::size_t>(nlp.ui(p, k, c))];
    }
    return r;
}

/// H = F + lambda . f at the nodes of @p r (its states, controls as the model takes them
/// and costates).
Eigen::VectorXd node_hamiltonians(const model& m, const ps_phase_result& r, bool periodic, double running)
{
    const auto nx = static_cast<std::size_t>(r.states.cols()), nu = static_cast<std::size_t>(r.controls.cols());
    const Eigen::MatrixXd u_model = model_controls(r.controls, m, periodic);
    Eigen::VectorXd h(r.time.size());
    for (Eigen::Index k = 0; k < r.time.size(); ++k) {
        const Eigen::VectorXd xs = r.states.row(k).transpose(), us = u_model.row(k).transpose(),
                              ls = r.costates.row(k).transpose();
        h(k) = m.hamiltonian({xs.data(), nx}, {us.data(), nu}, {ls.data(), nx}, running);
    }
    return h;
}

// NOTE: the periodic extension is valid and C^1 when f and df/du agree at the two
// bounds; for the sail both vanish there (edge-on: cos^3 and cos^2 sin and their
// alpha derivatives are 0 at +-pi/2). Compared relative to max(1, |f|, |df/du|)
// at 1e-12: a few ulps of cos(+-pi/2) = 6e-17.
constexpr double periodic_match_tolerance = 1e-12;

} // namespace

double wrap_control(double u, double lo, double hi)
{
    if (u >= lo && u < hi) return u;
    const double period = hi - lo;
    return lo + (u - lo - period * std::floor((u - lo) / period));
}

double nearest_branch(double u, double reference, double lo, double hi)
{
    const double period = hi - lo;
    return u + period * std::round((reference - u) / period);
}

void require_periodic_controls(const model& m, const ps_problem& problem)
{
    const int nx = m.nx(), nu = m.nu();
    std::vector<double> lo(static_cast<std::size_t>(nu)), hi(lo.size());
    m.control_bounds(lo, hi);
    for (const auto& ph : problem.phases)
        for (int c = 0; c < nu; ++c) {
            const auto ci = static_cast<std::size_t>(c);
            const auto at = [&](double uc) {
                std::vector<double> x(ph.guess_x0.data(), ph.guess_x0.data() + nx),
                    u(ph.guess_control.data(), ph.guess_control.data() + nu), f(static_cast<std::size_t>(nx)),
                    unit(static_cast<std::size_t>(nx)), g(static_cast<std::size_t>(nu));
                u[ci] = uc;
                m.dynamics(x, u, f);
                std::vector<double> values = f;
                for (int i = 0; i < nx; ++i) {
                    std::fill(unit.begin(), unit.end(), 0.0);
                    unit[static_cast<std::size_t>(i)] = 1.0;
                    m.hamiltonian_gradient_u(x, u, unit, g);
                    values.push_back(g[ci]);
                }
                return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())).eval();
            };
            const Eigen::VectorXd a = at(lo[ci]), b = at(hi[ci]);
            const double scale = std::max({1.0, a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff()});
            if (!std::isfinite(lo[ci]) || !std::isfinite(hi[ci]) || (a - b).cwiseAbs().maxCoeff() > periodic_match_tolerance * scale)
                throw_input_error(fmt::format("model '{}', control '{}', phase '{}' guess", m.id(),
                                              m.control_names()[ci], ph.name),
                                  fmt::format("f and df/du differ by {:.3g} between the bounds {:g} and {:g}",
                                              (a - b).cwiseAbs().maxCoeff(), lo[ci], hi[ci]),
                                  "finite bounds spanning one period (equal f and df/du at both) for periodic_controls");
        }
}

std::string producer_text(const ps_settings& s, const std::string& status, const std::vector<int>& nodes,
                          bool fixed_branches)
{
    const bool uniform = std::all_of(nodes.begin(), nodes.end(), [&](int n) { return n == s.nodes; });
    const auto node_text =
        uniform ? fmt::format("{} LGL nodes per phase", s.nodes) : fmt::format("LGL nodes per phase {}", fmt::join(nodes, ", "));
    return fmt::format(
        "ocpaudit_optimize {}: Legendre pseudospectral (DIDO-style LGL collocation per phase, defects "
        "D X - ((tf - t0)/2) f = 0), {}, IPOPT 3.11 (MUMPS, exact sparse Jacobian, {}, "
        "tol {:g}, constr_viol_tol {:g}, IPOPT status {}){}; costates by the covector mapping lambda_k = -nu_k / w_k{}",
        "0.2", node_text,
        s.newton_hessian ? "Hessian of the Lagrangian by central differences of the exact Jacobian"
                         : fmt::format("hessian_approximation limited-memory, history {}", s.lbfgs_history),
        s.tolerance, s.constraint_tolerance, status,
        !s.periodic_controls ? ""
        : fixed_branches     ? ", controls periodic over their bounds (unbounded in the NLP and wrapped, but bounded "
                               "to one branch on the segments at wrap knots)"
                             : ", controls periodic over their bounds (unbounded in the NLP, wrapped)",
        s.costates == costate_estimate::closure ? " with the closure conditions (least squares over the KKT rows)"
                                                : " (no closure conditions)");
}

ps_result solve_pseudospectral(const ps_problem& problem, const ps_settings& settings, const ps_result* warm_start)
{
    if (settings.nodes < 3) throw_input_error("nodes", std::to_string(settings.nodes), "at least 3 LGL nodes");
    if (problem.phases.empty()) throw_input_error(fmt::format("problem '{}'", problem.name), "no phase", "one or more");
    if (problem.knots.size() + 1 != problem.phases.size())
        throw_input_error(fmt::format("problem '{}'", problem.name), fmt::format("{} knots", problem.knots.size()),
                          fmt::format("{} (phases - 1)", problem.phases.size() - 1));
    const auto m = make_model(problem.model, problem.parameters);
    const int nx = m->nx(), nu = m->nu();
    for (const auto& ph : problem.phases)
        if (ph.guess_x0.size() != nx || ph.guess_xf.size() != nx || ph.guess_control.size() != nu)
            throw_input_error(fmt::format("problem '{}', phase '{}'", problem.name, ph.name), "guess sizes",
                              fmt::format("{} states and {} controls", nx, nu));
    if (warm_start != nullptr && warm_start->phases.size() != problem.phases.size())
        throw_input_error("warm start", fmt::format("{} phases", warm_start->phases.size()),
                          fmt::format("{} phases", problem.phases.size()));
    if (settings.periodic_controls) require_periodic_controls(*m, problem);
    if (settings.periodic_controls && warm_start == nullptr) {
        // NOTE: from a cold guess the unbounded angles wander (the cycler from its
        // linear guess: Infeasible_Problem_Detected after 203 iterations, bounded:
        // Solve_Succeeded after 217), so a cold periodic solve is a continuation:
        // bounded first, then periodic from that solution.
        auto bounded_settings = settings;
        bounded_settings.periodic_controls = false;
        const auto bounded = solve_pseudospectral(problem, bounded_settings);
        if (!bounded.converged) return bounded;
        auto out = solve_pseudospectral(problem, settings, &bounded);
        out.iterations += bounded.iterations;
        out.seconds += bounded.seconds;
        return out;
    }

    Ipopt::SmartPtr<ps_nlp> nlp = new ps_nlp(problem, *m, settings, warm_start);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetStringValue("sb", "yes");
    app->Options()->SetIntegerValue("print_level", settings.print_level);
    app->Options()->SetStringValue("hessian_approximation", settings.newton_hessian ? "exact" : "limited-memory");
    app->Options()->SetNumericValue("tol", settings.tolerance);
    app->Options()->SetNumericValue("constr_viol_tol", settings.constraint_tolerance);
    app->Options()->SetIntegerValue("max_iter", settings.max_iterations);
    if (settings.mu_init > 0.0) app->Options()->SetNumericValue("mu_init", settings.mu_init);
    // NOTE: IPOPT's default bound_relax_factor (1e-8) stays: an active inequality
    // (the minimum-beta cycler's stay >= 0) may end 1e-8 TU on the wrong side, far
    // inside the cases' event tolerance (1e-6); with 0 the stay problem's path
    // changed and ended at a local optimum 3.5 % long.
    app->Options()->SetIntegerValue("limited_memory_max_history", settings.lbfgs_history);
    if (settings.derivative_test) {
        app->Options()->SetStringValue("derivative_test", settings.newton_hessian ? "second-order" : "first-order");
        app->Options()->SetNumericValue("derivative_test_tol", 1e-5);
    }

    ps_result out;
    if (app->Initialize() != Ipopt::Solve_Succeeded) {
        out.status = "IPOPT initialisation failed";
        return out;
    }
    const auto start = std::chrono::steady_clock::now();
    const auto status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.status = status_text(status);
    out.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
    out.iterations = nlp->iterations();
    if (nlp->x().empty()) return out;

    const auto& x = nlp->x();
    const int phases = static_cast<int>(problem.phases.size());
    const auto sp = evaluate_solution(*nlp);
    auto closure_sys = closure_of(*nlp, sp, phases, nx, nu);
    // A steering-line phase: its line at the solution and the costate equation's transition
    // matrices through it; between two phases it carries the costate from one to the other.
    std::vector<steering_line> lines(static_cast<std::size_t>(phases));
    std::vector<std::vector<Eigen::MatrixXd>> transitions(static_cast<std::size_t>(phases));
    for (int p = 0; p < phases; ++p) {
        const auto& spec = problem.phases[static_cast<std::size_t>(p)];
        if (!spec.steering) continue;
        const auto& l = nlp->layout(p);
        const auto seg = phase_at_solution(*nlp, x, p, nx, nu);
        auto& line = lines[static_cast<std::size_t>(p)];
        line = *spec.steering;
        nlp->line_at(p, x.data(), line.value, line.slope);
        auto& through = transitions[static_cast<std::size_t>(p)];
        through = costate_transitions(*m, seg, line);
        if (p == 0 || p + 1 == phases) continue;
        closure_link link;
        link.from = p - 1;
        link.through = p;
        link.to = p + 1;
        link.transitions = through;
        link.t0_variable = static_cast<int>(nlp->t0i(p));
        link.tf_variable = static_cast<int>(nlp->tfi(p));
        Eigen::MatrixXd a(nx, nx), b(nx, nu);
        link.f_first.resize(nx);
        link.f_last.resize(nx);
        nlp->node_jacobian(p, 0, x.data(), link.f_first, a, b);
        nlp->node_jacobian(p, l.n - 1, x.data(), link.f_last, a, b);
        closure_sys.links.push_back(std::move(link));
    }
    const auto closure = close_costates(closure_sys);
    out.closure_residual_multipliers = closure.raw_closure_residual;
    out.closure_residual = settings.costates == costate_estimate::closure ? closure.closure_residual
                                                                          : closure.raw_closure_residual;
    const double f_run = running_cost(problem.cost);
    for (int p = 0; p < phases; ++p) {
        const auto& l = nlp->layout(p);
        auto r = phase_at_solution(*nlp, x, p, nx, nu);
        // (A fixed-branch phase is on one branch already, within its bounds.)
        if (settings.periodic_controls && !problem.phases[static_cast<std::size_t>(p)].fixed_branch)
            one_branch(r.controls, *m);
        for (int k = 0; k < l.n; ++k)
            for (int c = 0; c < nu; ++c) out.branch_overshoot = std::max(out.branch_overshoot, nlp->branch_overshoot(p, k, c, x));
        r.raw_costates = closure.raw_costates[static_cast<std::size_t>(p)];
        r.costates = settings.costates == costate_estimate::closure ? closure.costates[static_cast<std::size_t>(p)]
                                                                    : r.raw_costates;
        if (problem.phases[static_cast<std::size_t>(p)].steering) {
            r.line_value = lines[static_cast<std::size_t>(p)].value;
            r.line_slope = lines[static_cast<std::size_t>(p)].slope;
        } else {
            r.hamiltonian = node_hamiltonians(*m, r, settings.periodic_controls, f_run);
        }
        out.phases.push_back(std::move(r));
    }
    // Steering-line phases: their costates fitted to the line and to the neighbours'
    // (line_costates), which the closure carried through them (closure_link).
    for (int p = 0; p < phases; ++p) {
        if (!problem.phases[static_cast<std::size_t>(p)].steering) continue;
        auto& r = out.phases[static_cast<std::size_t>(p)];
        const ps_phase_result* before = p > 0 ? &out.phases[static_cast<std::size_t>(p - 1)] : nullptr;
        const ps_phase_result* after = p + 1 < phases ? &out.phases[static_cast<std::size_t>(p + 1)] : nullptr;
        r.costates = line_costates(r, lines[static_cast<std::size_t>(p)], transitions[static_cast<std::size_t>(p)],
                                   before, after);
        r.raw_costates = r.costates;
        r.hamiltonian = node_hamiltonians(*m, r, settings.periodic_controls, f_run);
    }
    if (out.branch_overshoot > fixed_branch_margin) {
        out.converged = false;
        out.status = fmt::format("{}, but a control {:.3g} rad beyond its fixed branch", out.status, out.branch_overshoot);
    }
    out.parameters.resize(static_cast<Eigen::Index>(problem.free_parameters.size()));
    for (Eigen::Index i = 0; i < out.parameters.size(); ++i)
        out.parameters(i) = x[static_cast<std::size_t>(nlp->param_offset() + i)];
    nlp->eval_f(nlp->variables(), x.data(), true, out.objective);
    for (std::size_t i = 0; i < sp.g.size(); ++i)
        out.max_violation = std::max({out.max_violation, sp.gl[i] - sp.g[i], sp.g[i] - sp.gu[i]});
    out.events.resize(static_cast<Eigen::Index>(problem.constraints.size()));
    for (Eigen::Index i = 0; i < out.events.size(); ++i)
        out.events(i) = sp.g[static_cast<std::size_t>(nlp->event_row() + i)];
    return out;
}

solution to_solution(const ps_problem& problem, const ps_settings& settings, const ps_result& result)
{
    solution sol;
    sol.model = problem.model;
    sol.cost = problem.cost;
    std::vector<int> nodes;
    for (const auto& ph : result.phases) nodes.push_back(static_cast<int>(ph.time.size()));
    sol.producer = producer_text(settings, result.status, nodes,
                                 std::any_of(problem.phases.begin(), problem.phases.end(),
                                             [](const ps_phase& ph) { return ph.fixed_branch; }));
    std::vector<std::size_t> lines, held;
    for (std::size_t p = 0; p < problem.phases.size(); ++p) {
        if (problem.phases[p].steering) lines.push_back(p);
        if (problem.phases[p].hold_first_control || problem.phases[p].hold_last_control) held.push_back(p);
    }
    if (!held.empty())
        sol.producer += fmt::format("; phase {}: the controls at a wrap knot held on their branch's bound (edge-on)",
                                    fmt::join(held, ", "));
    if (!lines.empty())
        sol.producer += fmt::format("; phase {} on the steering law of a costate line the NLP decides (dynamics collocated "
                                    "at its first N - 1 nodes, costates carried through it by the costate equation and "
                                    "fitted to the line)", fmt::join(lines, ", "));
    sol.parameters = problem.parameters;
    const auto m = make_model(problem.model, problem.parameters);
    for (std::size_t p = 0; p < result.phases.size(); ++p) {
        const auto& r = result.phases[p];
        phase ph;
        ph.name = problem.phases[p].name;
        ph.time = r.time;
        ph.states = r.states;
        ph.controls = model_controls(r.controls, *m, settings.periodic_controls);
        ph.costates = r.costates;
        ph.hamiltonian = r.hamiltonian;
        sol.phases.push_back(std::move(ph));
    }
    for (std::size_t k = 0; k < problem.knots.size(); ++k) {
        knot kn = problem.knots[k];
        // NOTE: the solver's own jump, x(k+1, first node) - x(k, last node), as the
        // format defines delta_v; a stay's theta advance is part of it.
        if (kn.kind != knot_kind::continuous) {
            const auto& a = result.phases[k].states;
            const auto& b = result.phases[k + 1].states;
            kn.delta_v = (b.row(0) - a.row(a.rows() - 1)).transpose();
        }
        sol.knots.push_back(std::move(kn));
    }
    return sol;
}

} // namespace ocpaudit::optimizer
