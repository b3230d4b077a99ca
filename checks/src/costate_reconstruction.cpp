#include "ocpaudit/checks/costate_reconstruction.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/propagator/chained_propagation.hpp"

#include <Eigen/SVD>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace ocpaudit {

const char* to_string(costate_scale_rule rule)
{
    switch (rule) {
    case costate_scale_rule::hamiltonian_zero: return "H = 0 (free final time, F = 1)";
    case costate_scale_rule::unit_norm: return "|lambda0| = 1, the sign under which the node controls minimise H";
    }
    return "?";
}

bool well_posed(const phase_costate_reconstruction& r, double uncertainty_limit)
{
    // NOTE: under the unit-norm rule, no gap for either sign means the control does
    // not enter H at the nodes: the minimum principle fixes no sign.
    return r.success && r.uncertainty <= uncertainty_limit
           && (r.scale_rule != costate_scale_rule::unit_norm || r.other_sign_gap > 0.0);
}

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
/// NOTE: the same margin as second_order's: a control this close to a bound is
/// on it, and its node gives no stationarity equation (the minimum may sit there).
constexpr double on_bound_margin = 1e-6;
/// NOTE: refinement passes (steering between the nodes by the law at the last
/// pass's costates) stop when lambda0 moves by less than this, relative; the
/// exact extremals settle in 3 to 5.
constexpr int max_refinements = 12;
constexpr double refinement_tolerance = 1e-12;
constexpr std::size_t max_n = static_cast<std::size_t>(std::max(max_model_states, max_model_controls));

using row_major = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::span<const double> span_of(const Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }

/// g(lambda) linear in lambda: g(a + 2 b) = g(a) + 2 g(b) and g(0) = 0 to rounding, at two fixed directions.
template <class G>
bool linear_in_lambda(int nx, int out, G g)
{
    Eigen::VectorXd a(nx), b(nx), ab(nx);
    for (int j = 0; j < nx; ++j) {
        a(j) = 1.0 + 0.37 * j;
        b(j) = (j % 2 ? -0.61 : 0.83) / (1.0 + j);
    }
    ab = a + 2.0 * b;
    Eigen::VectorXd ga(out), gb(out), gab(out), g0(out);
    g(span_of(a), ga);
    g(span_of(b), gb);
    g(span_of(ab), gab);
    g(span_of(Eigen::VectorXd::Zero(nx).eval()), g0);
    const double scale = std::max({ga.cwiseAbs().maxCoeff(), gb.cwiseAbs().maxCoeff(), 1e-300});
    return (gab - ga - 2.0 * gb).cwiseAbs().maxCoeff() <= 1e-9 * scale && g0.cwiseAbs().maxCoeff() <= 1e-12 * scale;
}

} // namespace

phase_costate_reconstruction reconstruct_phase_costates(const model& m, const phase& ph, cost_kind cost,
                                                        const costate_reconstruction_settings& settings,
                                                        std::span<const double> max_steps)
{
    const int nx = m.nx(), nu = m.nu();
    const Eigen::Index n = ph.nodes();
    const std::string where = ph.name.empty() ? std::string("phase") : fmt::format("phase '{}'", ph.name);
    if (settings.controls == interpolant_kind::steering)
        throw_input_error(where + ": costate reconstruction", "the steering interpolant",
                          "a node-value interpolant (the steering law needs the costates being reconstructed)");
    if (n < 2 || ph.states.rows() != n || ph.states.cols() != nx || ph.controls.rows() != n || ph.controls.cols() != nu)
        throw_input_error(where + ": states, controls",
                          fmt::format("{} x {}, {} x {} for {} nodes", ph.states.rows(), ph.states.cols(),
                                      ph.controls.rows(), ph.controls.cols(), n),
                          fmt::format("N x {}, N x {} with N >= 2 (nx, nu of {})", nx, nu, m.id()));

    phase_costate_reconstruction out;
    const double F = running_cost(cost);
    const bool h_zero = cost == cost_kind::minimum_time && settings.hamiltonian_zero;
    out.scale_rule = h_zero ? costate_scale_rule::hamiltonian_zero : costate_scale_rule::unit_norm;

    // The model's costate equation and dH/du must be linear in lambda (H = F + lambda . f).
    {
        const Eigen::VectorXd x0 = ph.states.row(0).transpose(), u0 = ph.controls.row(0).transpose();
        const bool costate_linear = linear_in_lambda(nx, nx, [&](std::span<const double> l, Eigen::VectorXd& g) {
            m.costate_dynamics(span_of(x0), span_of(u0), l, std::span<double>(g.data(), g.size()));
        });
        const bool gradient_linear = linear_in_lambda(nx, nu, [&](std::span<const double> l, Eigen::VectorXd& g) {
            m.hamiltonian_gradient_u(span_of(x0), span_of(u0), l, std::span<double>(g.data(), g.size()));
        });
        if (!costate_linear || !gradient_linear) {
            out.message = fmt::format("model '{}': {} is not linear in the costates at the first node; the "
                                      "reconstruction assumes H = F + lambda . f",
                                      m.id(), costate_linear ? "dH/du" : "the costate equation");
            return out;
        }
    }

    // Phi' = -dH/dx(x(t), u(t), Phi), column by column; x' = f(x, u) restarted
    // from the file's state at every node (so the path between two nodes is the
    // flow out of the first one, and no drift carries over); u(t) the
    // interpolated node controls (@p lambda0 null) or, in a refinement pass, the
    // steering law at lambda = Phi lambda0 (lambda obeys the same linear equation)
    // plus the node controls' offsets from it.
    const auto controls = make_control_interpolant(settings.controls, ph, m);
    const phase_representation representation = represent(ph);
    const auto ux = static_cast<std::size_t>(nx), uu = static_cast<std::size_t>(nu);
    std::vector<std::pair<double, std::unique_ptr<integrator>>> integrators;
    const auto integrator_for = [&](double max_step) -> const integrator& {
        for (const auto& [step, integ] : integrators)
            if (step == max_step) return *integ;
        integrator_settings s = settings.integrator;
        s.max_step = max_step;
        integrators.emplace_back(max_step, make_integrator(s));
        return *integrators.back().second;
    };
    std::vector<double> lower(uu), upper(uu);
    m.control_bounds(lower, upper);
    const std::vector<double>& periods = m.capabilities().control_periods;
    // A control back into its box: a periodic one by its period (the sail at
    // +pi/2 + e is the sail at -pi/2 + e), any other clamped.
    const auto into_bounds = [&](std::span<double> u) {
        for (std::size_t k = 0; k < uu; ++k) {
            const double period = k < periods.size() ? periods[k] : 0.0;
            if (period > 0.0)
                u[k] = lower[k] + (u[k] - lower[k]) - period * std::floor((u[k] - lower[k]) / period);
            else
                u[k] = std::clamp(u[k], lower[k], upper[k]);
        }
    };
    const auto transition = [&](const Eigen::VectorXd* lambda0, std::vector<Eigen::MatrixXd>& phi) {
        // NOTE: a refinement pass steers by the law plus the Lagrange interpolant
        // (per interval of the phase's representation) of the node controls' offsets from it (u_i - law_i, a periodic control's on its
        // circle), so u(t_i) = u_i: the law shapes the control between the nodes and
        // the file's node controls stay what they are (a file edge-on at every node
        // keeps coasting; an exact extremal has no offsets and flies the law).
        std::optional<phase_polynomial> offsets;
        if (lambda0) {
            Eigen::MatrixXd d(n, nu);
            Eigen::VectorXd curvature(n);
            std::array<double, max_n> law{};
            std::array<double, max_n * max_n> hess{};
            for (Eigen::Index i = 0; i < n; ++i) {
                const Eigen::VectorXd x = ph.states.row(i).transpose();
                const Eigen::VectorXd l = phi[static_cast<std::size_t>(i)] * *lambda0;
                const std::span<double> law_view(law.data(), uu);
                m.optimal_control(span_of(x), span_of(l), law_view);
                m.hamiltonian_hessian_u(span_of(x), law_view, span_of(l), std::span<double>(hess.data(), uu * uu));
                curvature(i) = Eigen::Map<const Eigen::VectorXd>(hess.data(), nu * nu).cwiseAbs().maxCoeff();
                for (std::size_t k = 0; k < uu; ++k) {
                    const double period = k < periods.size() ? periods[k] : 0.0;
                    const double diff = ph.controls(i, static_cast<Eigen::Index>(k)) - law[k];
                    d(i, static_cast<Eigen::Index>(k)) = period > 0.0 ? std::remainder(diff, period) : diff;
                }
            }
            // NOTE: where H hardly depends on the control (|d2H/du2| under 1e-6 of its
            // largest node value, as the steering interpolant's end window: a flyby's
            // final node, where lambda_u = lambda_v = 0) the law is the ratio of two
            // rounding errors; its offset there is taken as 0 (the law's limit).
            const double flat = 1e-6 * curvature.maxCoeff();
            for (Eigen::Index i = 0; i < n; ++i)
                if (!(curvature(i) > flat)) d.row(i).setZero();
            offsets.emplace(ph.time, d, representation);
        }
        const rhs_function rhs = [&](double t, std::span<const double> y, std::span<double> dydt) {
            std::array<double, max_n> u{}, col{}, dcol{}, off{};
            const std::span<double> us(u.data(), uu);
            const std::span<const double> xs = y.first(ux);
            const double* p = y.data() + ux;
            if (lambda0) {
                for (std::size_t i = 0; i < ux; ++i) {
                    double l = 0.0;
                    for (std::size_t j = 0; j < ux; ++j) l += p[i * ux + j] * (*lambda0)(static_cast<Eigen::Index>(j));
                    col[i] = l;
                }
                m.optimal_control(xs, std::span<const double>(col.data(), ux), us);
                offsets->evaluate(std::clamp(t, ph.t0(), ph.tf()), std::span<double>(off.data(), uu));
                for (std::size_t k = 0; k < uu; ++k) u[k] += off[k];
                into_bounds(us);
            } else {
                controls->evaluate(t, xs, us);
            }
            m.dynamics(xs, us, dydt.first(ux));
            // NOTE: Phi is held row-major after x (y[nx + i nx + j] = Phi_ij): column j is strided.
            for (std::size_t j = 0; j < ux; ++j) {
                for (std::size_t i = 0; i < ux; ++i) col[i] = p[i * ux + j];
                m.costate_dynamics(xs, us, std::span<const double>(col.data(), ux), std::span<double>(dcol.data(), ux));
                for (std::size_t i = 0; i < ux; ++i) dydt[ux + i * ux + j] = dcol[i];
            }
        };
        phi.assign(static_cast<std::size_t>(n), Eigen::MatrixXd());
        phi[0] = Eigen::MatrixXd::Identity(nx, nx);
        std::vector<double> y(ux + ux * ux, 0.0);
        for (Eigen::Index i = 0; i + 1 < n; ++i) {
            for (Eigen::Index j = 0; j < nx; ++j) y[static_cast<std::size_t>(j)] = ph.states(i, j);
            const Eigen::MatrixXd& start = phi[static_cast<std::size_t>(i)];
            for (Eigen::Index a = 0; a < nx; ++a)
                for (Eigen::Index b = 0; b < nx; ++b) y[ux + static_cast<std::size_t>(a * nx + b)] = start(a, b);
            const double bound = max_steps.empty() ? settings.integrator.max_step
                                                   : max_steps[static_cast<std::size_t>(i)];
            const std::array<double, 2> span{ph.time(i), ph.time(i + 1)};
            const integration_result r = integrator_for(bound).integrate(rhs, y, span);
            out.stats.steps += r.stats.steps;
            out.stats.rhs_calls += r.stats.rhs_calls;
            if (!r.success) {
                out.message = fmt::format("the costate transition matrix did not integrate over node interval {} "
                                          "({}): {}",
                                          i, to_string(settings.integrator.kind), r.message);
                return false;
            }
            Eigen::MatrixXd next(nx, nx);
            for (Eigen::Index a = 0; a < nx; ++a)
                for (Eigen::Index b = 0; b < nx; ++b) next(a, b) = r.y(1, nx + a * nx + b);
            phi[static_cast<std::size_t>(i + 1)] = std::move(next);
        }
        return true;
    };

    // The node data. G_i(k, j) = dH/du_k(x_i, u_i, e_j), so dH/du = G_i lambda_i.
    std::vector<Eigen::MatrixXd> g(static_cast<std::size_t>(n));
    std::vector<Eigen::VectorXd> f(static_cast<std::size_t>(n));
    std::vector<bool> interior(static_cast<std::size_t>(n), false);
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto si = static_cast<std::size_t>(i);
        const Eigen::VectorXd x = ph.states.row(i).transpose(), u = ph.controls.row(i).transpose();
        f[si].resize(nx);
        m.dynamics(span_of(x), span_of(u), std::span<double>(f[si].data(), ux));
        g[si].resize(nu, nx);
        Eigen::VectorXd e = Eigen::VectorXd::Zero(nx), gk(nu);
        for (int j = 0; j < nx; ++j) {
            e(j) = 1.0;
            m.hamiltonian_gradient_u(span_of(x), span_of(u), span_of(e), std::span<double>(gk.data(), uu));
            g[si].col(j) = gk;
            e(j) = 0.0;
        }
        bool inside = true;
        for (int k = 0; k < nu; ++k)
            inside = inside && u(k) > lower[static_cast<std::size_t>(k)] + on_bound_margin
                     && u(k) < upper[static_cast<std::size_t>(k)] - on_bound_margin;
        interior[si] = inside;
        if (inside) ++out.interior_nodes;
    }
    out.stationarity_rows = out.interior_nodes * nu;
    out.hamiltonian_rows = h_zero ? static_cast<int>(n) : 0;

    const auto costates_for = [&](const std::vector<Eigen::MatrixXd>& phi, const Eigen::VectorXd& l0) {
        Eigen::MatrixXd lam(n, nx);
        for (Eigen::Index i = 0; i < n; ++i) lam.row(i) = (phi[static_cast<std::size_t>(i)] * l0).transpose();
        return lam;
    };
    // Sum over the nodes of H(u_i) - min_u H at the costates sign * lam, relative to max |lambda . f|.
    const auto minimum_principle_gap = [&](const Eigen::MatrixXd& lam, double sign) {
        double sum = 0.0, lf = 0.0;
        std::array<double, max_n> best{};
        for (Eigen::Index i = 0; i < n; ++i) {
            const Eigen::VectorXd x = ph.states.row(i).transpose(), u = ph.controls.row(i).transpose();
            const Eigen::VectorXd l = sign * lam.row(i).transpose();
            m.optimal_control(span_of(x), span_of(l), std::span<double>(best.data(), uu));
            sum += m.hamiltonian(span_of(x), span_of(u), span_of(l), F)
                   - m.hamiltonian(span_of(x), std::span<const double>(best.data(), uu), span_of(l), F);
            lf = std::max(lf, std::abs(f[static_cast<std::size_t>(i)].dot(l)));
        }
        return sum / std::max(lf, std::numeric_limits<double>::min());
    };

    // The least-squares lambda0 of the node equations for the transition matrices phi.
    const auto fit = [&](const std::vector<Eigen::MatrixXd>& phi, Eigen::VectorXd& lambda0) {
        std::vector<Eigen::RowVectorXd> rows;
        std::vector<double> values;
        for (Eigen::Index i = 0; i < n; ++i) {
            const auto si = static_cast<std::size_t>(i);
            if (interior[si]) {
                const Eigen::MatrixXd a = g[si] * phi[si];
                for (int k = 0; k < nu; ++k) {
                    rows.push_back(a.row(k));
                    values.push_back(0.0);
                }
            }
            if (h_zero) {
                rows.push_back(f[si].transpose() * phi[si]);
                values.push_back(-F);
            }
        }
        // NOTE: every row to unit norm (a stationarity row and an H row weigh alike,
        // whatever their units), then every column (lambda_r and lambda_theta may
        // differ by orders of magnitude); a zero row says nothing and is dropped.
        std::vector<std::size_t> kept;
        for (std::size_t q = 0; q < rows.size(); ++q)
            if (rows[q].norm() > 0.0) kept.push_back(q);
        const auto m_rows = static_cast<Eigen::Index>(kept.size());
        const Eigen::Index needed = h_zero ? nx : nx - 1;
        if (m_rows < std::max<Eigen::Index>(needed, 1)) {
            out.message = fmt::format("{} equations ({} nodes with the controls off their bounds{}) for the {} "
                                      "unknowns of lambda(t0){}",
                                      m_rows, out.interior_nodes, h_zero ? ", H = 0 at every node" : "", nx,
                                      h_zero ? "" : " up to scale");
            return false;
        }
        Eigen::MatrixXd a(m_rows, nx);
        Eigen::VectorXd b(m_rows);
        for (Eigen::Index q = 0; q < m_rows; ++q) {
            const std::size_t src = kept[static_cast<std::size_t>(q)];
            const double norm = rows[src].norm();
            a.row(q) = rows[src] / norm;
            b(q) = values[src] / norm;
        }
        Eigen::VectorXd column_scale(nx);
        for (int j = 0; j < nx; ++j) {
            const double norm = a.col(j).norm();
            column_scale(j) = norm > 0.0 ? 1.0 / norm : 1.0;
        }
        const Eigen::MatrixXd scaled = a * column_scale.asDiagonal();
        if (h_zero) {
            const Eigen::JacobiSVD<Eigen::MatrixXd, Eigen::ColPivHouseholderQRPreconditioner> svd(
                scaled, Eigen::ComputeThinU | Eigen::ComputeThinV);
            const Eigen::VectorXd& s = svd.singularValues();
            out.determinacy = s(0) > 0.0 ? s(nx - 1) / s(0) : 0.0;
            lambda0 = column_scale.asDiagonal() * svd.solve(b);
            return true;
        }
        const Eigen::JacobiSVD<Eigen::MatrixXd, Eigen::ColPivHouseholderQRPreconditioner> svd(scaled,
                                                                                              Eigen::ComputeFullV);
        const Eigen::VectorXd& s = svd.singularValues();
        // NOTE: fewer rows than unknowns leaves more than one free direction.
        out.determinacy = (s.size() < nx || s(0) <= 0.0) ? 0.0 : (nx >= 2 ? s(nx - 2) / s(0) : 1.0);
        lambda0 = column_scale.asDiagonal() * svd.matrixV().col(nx - 1);
        lambda0 /= lambda0.norm();
        // The minimum principle's sign: the one under which the node controls minimise H.
        const Eigen::MatrixXd lam = costates_for(phi, lambda0);
        const double plus = minimum_principle_gap(lam, 1.0), minus = minimum_principle_gap(lam, -1.0);
        out.minimum_principle_gap = std::min(plus, minus);
        out.other_sign_gap = std::max(plus, minus);
        if (minus < plus) lambda0 = -lambda0;
        return true;
    };

    // NOTE: the first pass steers between the nodes by the interpolated node
    // controls; on the exact rendezvous extremal at 40 nodes their error across
    // the sharp turn leaves 1e-4 in the costates. Each refinement steers by the
    // law at the costates of the previous pass (the extremal's own control
    // between the nodes; at the nodes the equations keep the file's controls),
    // until lambda0 moves by less than refinement_tolerance.
    std::vector<Eigen::MatrixXd> phi;
    Eigen::VectorXd lambda0, previous;
    if (!transition(nullptr, phi) || !fit(phi, lambda0)) return out;
    for (out.refinements = 0; out.refinements < max_refinements; ++out.refinements) {
        previous = lambda0;
        if (!transition(&previous, phi) || !fit(phi, lambda0)) return out;
        out.refinement_change = (lambda0 - previous).norm() / std::max(lambda0.norm(), 1e-300);
        if (out.refinement_change <= refinement_tolerance) {
            ++out.refinements;
            break;
        }
    }
    Eigen::MatrixXd lam = costates_for(phi, lambda0);
    if (h_zero) out.minimum_principle_gap = out.other_sign_gap = nan;

    // Residuals of what was fitted.
    double stationarity = 0.0, terms = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto si = static_cast<std::size_t>(i);
        if (!interior[si]) continue;
        const Eigen::RowVectorXd l = lam.row(i);
        for (int k = 0; k < nu; ++k) {
            const double r = std::abs(g[si].row(k).dot(l));
            if (r > stationarity || out.stationarity_node < 0) {
                stationarity = r;
                out.stationarity_node = static_cast<int>(i);
            }
            terms = std::max(terms, g[si].row(k).cwiseProduct(l).cwiseAbs().sum());
        }
    }
    out.stationarity_residual =
        out.interior_nodes == 0 ? nan : stationarity / std::max(terms, std::numeric_limits<double>::min());
    if (h_zero) {
        double h_max = 0.0, lf = 0.0;
        for (Eigen::Index i = 0; i < n; ++i) {
            const double lfi = f[static_cast<std::size_t>(i)].dot(lam.row(i).transpose());
            if (std::abs(F + lfi) > h_max || out.hamiltonian_node < 0) {
                h_max = std::abs(F + lfi);
                out.hamiltonian_node = static_cast<int>(i);
            }
            lf = std::max(lf, std::abs(lfi));
        }
        out.hamiltonian_residual = h_max / std::max({std::abs(F), lf, std::numeric_limits<double>::min()});
    } else {
        out.hamiltonian_residual = nan;
    }
    double error = std::max(settings.integrator.rel_tol, std::isnan(out.stationarity_residual) ? 0.0
                                                                                              : out.stationarity_residual);
    if (h_zero) error = std::max(error, out.hamiltonian_residual);
    out.uncertainty = out.determinacy > 0.0 ? error / out.determinacy : std::numeric_limits<double>::infinity();
    out.initial = lambda0;
    out.costates = std::move(lam);
    out.success = true;
    return out;
}

} // namespace ocpaudit
