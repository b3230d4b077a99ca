#include "ocpaudit/optimizer/pseudospectral.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/model_registry.hpp"

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

namespace ocpaudit::optimizer {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// NOTE: tf is bounded only to keep IPOPT away from tf <= 0, where the scaled
// dynamics degenerate; the optimal times (2.8 and 7.0 TU) are far inside.
constexpr double tf_lower = 1e-2;
constexpr double tf_upper = 1e3;
// IPOPT's value for "no bound".
constexpr double no_bound = 2e19;

/// Node values of the dynamics and their derivatives, through the model interface.
struct node_derivatives {
    Eigen::MatrixXd f;      ///< N x nx
    std::vector<Eigen::MatrixXd> dfdx; ///< per node, nx x nx
    std::vector<Eigen::MatrixXd> dfdu; ///< per node, nx x nu
};

/// The transcribed NLP. Variable layout: X(k, j) at j N + k, U(k, c) at
/// nx N + c N + k, tf last. Constraint layout: defect (state j, node k) at
/// j N + k, then the nx initial conditions, then the fixed final components.
class ps_nlp final : public Ipopt::TNLP {
public:
    ps_nlp(const ps_transfer& transfer, const model& m, int nodes)
        : m_transfer(transfer), m_model(m), m_n(nodes), m_nx(m.nx()), m_nu(m.nu()),
          m_tau(lgl_nodes(nodes)), m_d(lgl_differentiation_matrix(nodes))
    {
    }

    [[nodiscard]] Index xi(int k, int j) const { return j * m_n + k; }
    [[nodiscard]] Index ui(int k, int c) const { return m_nx * m_n + c * m_n + k; }
    [[nodiscard]] Index tfi() const { return (m_nx + m_nu) * m_n; }
    [[nodiscard]] Index variables() const { return tfi() + 1; }
    [[nodiscard]] Index constraints() const
    {
        return m_nx * m_n + m_nx + static_cast<Index>(m_transfer.final_fixed.size());
    }
    [[nodiscard]] Index defect_nonzeros() const { return m_n + (m_nx - 1) + m_nu + 1; }

    bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override
    {
        n = variables();
        m = constraints();
        nnz_jac_g = m_nx * m_n * defect_nonzeros() + m_nx + static_cast<Index>(m_transfer.final_fixed.size());
        nnz_h_lag = 0; // limited-memory Hessian
        style = C_STYLE;
        return true;
    }

    bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override
    {
        std::fill(x_l, x_l + n, -no_bound);
        std::fill(x_u, x_u + n, no_bound);
        std::vector<double> lo(static_cast<std::size_t>(m_nu)), hi(static_cast<std::size_t>(m_nu));
        m_model.control_bounds(lo, hi);
        for (int c = 0; c < m_nu; ++c)
            for (int k = 0; k < m_n; ++k) {
                x_l[ui(k, c)] = lo[static_cast<std::size_t>(c)];
                x_u[ui(k, c)] = hi[static_cast<std::size_t>(c)];
            }
        x_l[tfi()] = tf_lower;
        x_u[tfi()] = tf_upper;
        std::fill(g_l, g_l + m, 0.0);
        std::fill(g_u, g_u + m, 0.0);
        Index row = m_nx * m_n;
        for (int j = 0; j < m_nx; ++j, ++row) g_l[row] = g_u[row] = m_transfer.x0(j);
        for (const auto& [j, value] : m_transfer.final_fixed) {
            g_l[row] = g_u[row] = value;
            ++row;
        }
        return true;
    }

    bool get_starting_point(Index /*n*/, bool init_x, Number* x, bool init_z, Number* /*z_L*/, Number* /*z_U*/,
                            Index /*m*/, bool init_lambda, Number* /*lambda*/) override
    {
        if (!init_x || init_z || init_lambda) return false;
        for (int k = 0; k < m_n; ++k) {
            const double s = 0.5 * (m_tau(k) + 1.0);
            for (int j = 0; j < m_nx; ++j)
                x[xi(k, j)] = m_transfer.x0(j) + s * (m_transfer.guess_xf(j) - m_transfer.x0(j));
            for (int c = 0; c < m_nu; ++c) x[ui(k, c)] = m_transfer.guess_control(c);
        }
        x[tfi()] = m_transfer.guess_tf;
        return true;
    }

    bool eval_f(Index /*n*/, const Number* x, bool /*new_x*/, Number& obj_value) override
    {
        obj_value = x[tfi()];
        return true;
    }

    bool eval_grad_f(Index n, const Number* /*x*/, bool /*new_x*/, Number* grad_f) override
    {
        std::fill(grad_f, grad_f + n, 0.0);
        grad_f[tfi()] = 1.0;
        return true;
    }

    bool eval_g(Index /*n*/, const Number* x, bool /*new_x*/, Index /*m*/, Number* g) override
    {
        const auto nd = derivatives(x, false);
        const double half_tf = 0.5 * x[tfi()];
        for (int j = 0; j < m_nx; ++j)
            for (int k = 0; k < m_n; ++k) {
                double dx = 0.0;
                for (int i = 0; i < m_n; ++i) dx += m_d(k, i) * x[xi(i, j)];
                g[j * m_n + k] = dx - half_tf * nd.f(k, j);
            }
        Index row = m_nx * m_n;
        for (int j = 0; j < m_nx; ++j) g[row++] = x[xi(0, j)];
        for (const auto& [j, value] : m_transfer.final_fixed) g[row++] = x[xi(m_n - 1, j)];
        return true;
    }

    bool eval_jac_g(Index /*n*/, const Number* x, bool /*new_x*/, Index /*m*/, Index /*nele_jac*/, Index* i_row,
                    Index* j_col, Number* values) override
    {
        const bool structure = values == nullptr;
        node_derivatives nd;
        if (!structure) nd = derivatives(x, true);
        const double half_tf = structure ? 0.0 : 0.5 * x[tfi()];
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
        for (int j = 0; j < m_nx; ++j)
            for (int k = 0; k < m_n; ++k) {
                const Index row = j * m_n + k;
                for (int i = 0; i < m_n; ++i)
                    put(row, xi(i, j), structure ? 0.0 : m_d(k, i) - (i == k ? half_tf * nd.dfdx[k](j, j) : 0.0));
                for (int s = 0; s < m_nx; ++s)
                    if (s != j) put(row, xi(k, s), structure ? 0.0 : -half_tf * nd.dfdx[k](j, s));
                for (int c = 0; c < m_nu; ++c) put(row, ui(k, c), structure ? 0.0 : -half_tf * nd.dfdu[k](j, c));
                put(row, tfi(), structure ? 0.0 : -0.5 * nd.f(k, j));
            }
        Index row = m_nx * m_n;
        for (int j = 0; j < m_nx; ++j) put(row++, xi(0, j), 1.0);
        for (const auto& [j, value] : m_transfer.final_fixed) put(row++, xi(m_n - 1, j), 1.0);
        return true;
    }

    void finalize_solution(Ipopt::SolverReturn /*status*/, Index n, const Number* x, const Number* /*z_L*/,
                           const Number* /*z_U*/, Index m, const Number* /*g*/, const Number* lambda,
                           Number /*obj_value*/, const Ipopt::IpoptData* ip_data,
                           Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override
    {
        m_x.assign(x, x + n);
        m_lambda.assign(lambda, lambda + m);
        m_iterations = ip_data != nullptr ? ip_data->iter_count() : 0;
    }

    [[nodiscard]] node_derivatives derivatives(const Number* x, bool with_jacobians) const
    {
        node_derivatives nd;
        nd.f.resize(m_n, m_nx);
        std::vector<double> xk(static_cast<std::size_t>(m_nx)), uk(static_cast<std::size_t>(m_nu)),
            fk(static_cast<std::size_t>(m_nx)), jac(static_cast<std::size_t>(m_nx * m_nx)),
            unit(static_cast<std::size_t>(m_nx)), grad(static_cast<std::size_t>(m_nu));
        for (int k = 0; k < m_n; ++k) {
            for (int j = 0; j < m_nx; ++j) xk[static_cast<std::size_t>(j)] = x[xi(k, j)];
            for (int c = 0; c < m_nu; ++c) uk[static_cast<std::size_t>(c)] = x[ui(k, c)];
            m_model.dynamics(xk, uk, fk);
            for (int j = 0; j < m_nx; ++j) nd.f(k, j) = fk[static_cast<std::size_t>(j)];
            if (!with_jacobians) continue;
            Eigen::MatrixXd a(m_nx, m_nx), b(m_nx, m_nu);
            if (!m_model.dynamics_jacobian(xk, uk, jac))
                throw_input_error(fmt::format("model '{}'", m_model.id()), "no analytic dynamics_jacobian",
                                  "a model with exact df/dx (the optimizer uses exact first derivatives)");
            for (int i = 0; i < m_nx; ++i)
                for (int j = 0; j < m_nx; ++j) a(i, j) = jac[static_cast<std::size_t>(i * m_nx + j)];
            // NOTE: df_i/du is dH/du with lambda = e_i (H is linear in lambda), so the
            // model's exact control gradient gives the control columns.
            for (int i = 0; i < m_nx; ++i) {
                std::fill(unit.begin(), unit.end(), 0.0);
                unit[static_cast<std::size_t>(i)] = 1.0;
                m_model.hamiltonian_gradient_u(xk, uk, unit, grad);
                for (int c = 0; c < m_nu; ++c) b(i, c) = grad[static_cast<std::size_t>(c)];
            }
            nd.dfdx.push_back(std::move(a));
            nd.dfdu.push_back(std::move(b));
        }
        return nd;
    }

    [[nodiscard]] const std::vector<double>& x() const { return m_x; }
    [[nodiscard]] const std::vector<double>& multipliers() const { return m_lambda; }
    [[nodiscard]] int iterations() const { return m_iterations; }

private:
    const ps_transfer& m_transfer;
    const model& m_model;
    int m_n, m_nx, m_nu;
    Eigen::VectorXd m_tau;
    Eigen::MatrixXd m_d;
    std::vector<double> m_x, m_lambda;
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

} // namespace

std::string producer_text(const ps_settings& s, const std::string& status)
{
    return fmt::format(
        "ocpaudit_optimize {}: Legendre pseudospectral (DIDO-style LGL collocation, defects D X - (tf/2) f = 0), "
        "{} LGL nodes, IPOPT 3.11 (MUMPS, exact sparse Jacobian, hessian_approximation limited-memory, "
        "limited_memory_max_history {}, tol {:g}, constr_viol_tol {:g}, IPOPT status {}); "
        "costates by the covector mapping lambda_k = -nu_k / w_k",
        "0.1", s.nodes, s.lbfgs_history, s.tolerance, s.constraint_tolerance, status);
}

ps_result solve_pseudospectral(const ps_transfer& transfer, const ps_settings& settings)
{
    if (settings.nodes < 3)
        throw_input_error("nodes", std::to_string(settings.nodes), "at least 3 LGL nodes");
    const auto m = make_model(transfer.model, transfer.parameters);
    if (transfer.x0.size() != m->nx() || transfer.guess_xf.size() != m->nx() ||
        transfer.guess_control.size() != m->nu())
        throw_input_error(fmt::format("transfer '{}'", transfer.name), "initial state, guess or control sizes",
                          fmt::format("{} states and {} controls", m->nx(), m->nu()));

    Ipopt::SmartPtr<ps_nlp> nlp = new ps_nlp(transfer, *m, settings.nodes);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetStringValue("sb", "yes");
    app->Options()->SetIntegerValue("print_level", settings.print_level);
    app->Options()->SetStringValue("hessian_approximation", "limited-memory");
    app->Options()->SetNumericValue("tol", settings.tolerance);
    app->Options()->SetNumericValue("constr_viol_tol", settings.constraint_tolerance);
    app->Options()->SetIntegerValue("max_iter", settings.max_iterations);
    app->Options()->SetIntegerValue("limited_memory_max_history", settings.lbfgs_history);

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

    const int n = settings.nodes, nx = m->nx(), nu = m->nu();
    const auto& x = nlp->x();
    const auto& nu_g = nlp->multipliers();
    out.tf = x[static_cast<std::size_t>(nlp->tfi())];
    out.time = lgl_times(n, 0.0, out.tf);
    out.states.resize(n, nx);
    out.controls.resize(n, nu);
    out.costates.resize(n, nx);
    out.hamiltonian.resize(n);
    const Eigen::VectorXd w = lgl_weights(n);
    for (int k = 0; k < n; ++k) {
        for (int j = 0; j < nx; ++j) {
            out.states(k, j) = x[static_cast<std::size_t>(nlp->xi(k, j))];
            // NOTE: IPOPT's Lagrangian is tf + nu^T g. Stationarity in tf gives
            // 1 = (1/2) sum_jk nu_jk f_j(k); with nu = c W lambda and H = 1 + lambda.f = 0
            // (sum w_k = 2) this is 1 = -c, so c = -1 for the defect D X - (tf/2) f.
            out.costates(k, j) = -nu_g[static_cast<std::size_t>(j * n + k)] / w(k);
        }
        for (int c = 0; c < nu; ++c) out.controls(k, c) = x[static_cast<std::size_t>(nlp->ui(k, c))];
    }
    for (int k = 0; k < n; ++k) {
        const Eigen::VectorXd xs = out.states.row(k).transpose(), us = out.controls.row(k).transpose(),
                              ls = out.costates.row(k).transpose();
        out.hamiltonian(k) = m->hamiltonian({xs.data(), static_cast<std::size_t>(nx)},
                                            {us.data(), static_cast<std::size_t>(nu)},
                                            {ls.data(), static_cast<std::size_t>(nx)}, running_cost(cost_kind::minimum_time));
    }
    std::vector<double> g(static_cast<std::size_t>(nlp->constraints()));
    nlp->eval_g(nlp->variables(), x.data(), true, nlp->constraints(), g.data());
    std::vector<double> gl(g.size()), gu(g.size()), xl(x.size()), xu(x.size());
    nlp->get_bounds_info(nlp->variables(), xl.data(), xu.data(), nlp->constraints(), gl.data(), gu.data());
    for (std::size_t i = 0; i < g.size(); ++i) out.max_defect = std::max(out.max_defect, std::abs(g[i] - gl[i]));
    return out;
}

solution to_solution(const ps_transfer& transfer, const ps_settings& settings, const ps_result& result)
{
    solution sol;
    sol.model = transfer.model;
    sol.cost = cost_kind::minimum_time;
    sol.producer = producer_text(settings, result.status);
    sol.parameters = transfer.parameters;
    phase ph;
    ph.time = result.time;
    ph.states = result.states;
    ph.controls = result.controls;
    ph.costates = result.costates;
    ph.hamiltonian = result.hamiltonian;
    sol.phases.push_back(std::move(ph));
    return sol;
}

} // namespace ocpaudit::optimizer
