#include "ocpaudit/optimizer/costate_closure.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>

namespace ocpaudit::optimizer {

namespace {

/// Closure residual of phase @p ph at end node k for costate component j:
/// (D lambda)_kj + (Delta/2) ((df/dx)_k^T lambda_k)_j, as a row over the phase's lambda
/// (lambda(i, s) at s N + i, like the defects).
Eigen::RowVectorXd closure_row(const closure_phase& ph, int nx, int k, int j)
{
    const int n = ph.nodes;
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(nx * n);
    for (int i = 0; i < n; ++i) row(j * n + i) += ph.differentiation(k, i);
    const Eigen::MatrixXd& a = k == 0 ? ph.dfdx_first : ph.dfdx_last;
    for (int s = 0; s < nx; ++s) row(s * n + k) += 0.5 * ph.duration * a(s, j);
    return row;
}

} // namespace

closure_result close_costates(const closure_system& sys)
{
    const int nx = sys.nx;
    const Eigen::Index n_var = sys.jacobian.cols();
    std::vector<int> lambda_offset;
    int n_lambda = 0;
    for (const auto& ph : sys.phases) {
        lambda_offset.push_back(n_lambda);
        n_lambda += nx * ph.nodes;
    }
    const int n_mu = static_cast<int>(sys.event_rows.size());
    const int n_unknown = n_lambda + n_mu;
    // The unknown of lambda(phase p, node k, component j), and of a link's `from` last node.
    const auto unknown = [&](int p, int j, int k) {
        return lambda_offset[static_cast<std::size_t>(p)] + j * sys.phases[static_cast<std::size_t>(p)].nodes + k;
    };
    const auto from_last = [&](const closure_link& link, int j) {
        return unknown(link.from, j, sys.phases[static_cast<std::size_t>(link.from)].nodes - 1);
    };

    // Column of every NLP row among the unknowns, with its factor: a defect row
    // (phase p, state j, node k) carries nu = -w_k lambda(k, j); an event row mu.
    std::vector<int> column(static_cast<std::size_t>(sys.jacobian.rows()), -1);
    std::vector<double> factor(column.size(), 0.0);
    for (std::size_t p = 0; p < sys.phases.size(); ++p) {
        const auto& ph = sys.phases[p];
        const int m = ph.collocated > 0 ? ph.collocated : ph.nodes;
        for (int j = 0; j < nx; ++j)
            for (int k = 0; k < m; ++k) {
                const auto r = static_cast<std::size_t>(ph.defect_row + j * m + k);
                column[r] = lambda_offset[p] + j * ph.nodes + k;
                factor[r] = -ph.weights(k);
            }
    }
    for (int e = 0; e < n_mu; ++e) {
        column[static_cast<std::size_t>(sys.event_rows[static_cast<std::size_t>(e)])] = n_lambda + e;
        factor[static_cast<std::size_t>(sys.event_rows[static_cast<std::size_t>(e)])] = 1.0;
    }

    // The costate unknowns of a phase carried by a link (see closure_link).
    std::vector<const closure_link*> carried(static_cast<std::size_t>(n_unknown), nullptr);
    for (const auto& link : sys.links)
        for (int i = 0; i < nx * sys.phases[static_cast<std::size_t>(link.through)].nodes; ++i)
            carried[static_cast<std::size_t>(lambda_offset[static_cast<std::size_t>(link.through)] + i)] = &link;

    // KKT rows: d(objective)/dv + sum_c multiplier_c dg_c/dv = 0 for each free v.
    std::vector<Eigen::Index> free_rows;
    for (Eigen::Index v = 0; v < n_var; ++v)
        if (sys.free_variable[static_cast<std::size_t>(v)]) free_rows.push_back(v);
    const int n_closure = nx * static_cast<int>(2 * sys.phases.size() + sys.links.size());
    const auto n_kkt = static_cast<Eigen::Index>(free_rows.size());
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n_kkt + n_closure, n_unknown);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n_kkt + n_closure);
    std::vector<Eigen::Index> row_of(static_cast<std::size_t>(n_var), -1);
    for (Eigen::Index i = 0; i < n_kkt; ++i) row_of[static_cast<std::size_t>(free_rows[static_cast<std::size_t>(i)])] = i;
    const Eigen::SparseMatrix<double> jt = sys.jacobian.transpose();
    for (Eigen::Index c = 0; c < jt.outerSize(); ++c)
        for (Eigen::SparseMatrix<double>::InnerIterator it(jt, c); it; ++it) {
            const Eigen::Index r = row_of[static_cast<std::size_t>(it.row())];
            const int col = column[static_cast<std::size_t>(c)];
            if (r < 0 || col < 0) continue;
            const double v = factor[static_cast<std::size_t>(c)] * it.value();
            if (const auto* link = carried[static_cast<std::size_t>(col)]) {
                if (it.row() == link->t0_variable || it.row() == link->tf_variable) continue; // see closure_link
                // lambda(through, k, j) = sum_i T_k(j, i) lambda(from, last, i)
                const int local = col - lambda_offset[static_cast<std::size_t>(link->through)];
                const int n_through = sys.phases[static_cast<std::size_t>(link->through)].nodes;
                const int j = local / n_through, k = local % n_through;
                for (int i = 0; i < nx; ++i) a(r, from_last(*link, i)) += v * link->transitions[static_cast<std::size_t>(k)](j, i);
                continue;
            }
            a(r, col) += v;
        }
    for (Eigen::Index i = 0; i < n_kkt; ++i) b(i) = -sys.objective_gradient(free_rows[static_cast<std::size_t>(i)]);
    for (const auto& link : sys.links) {
        const Eigen::RowVectorXd h_first = -link.f_first.transpose(),
                                 h_last = link.f_last.transpose() * link.transitions.back();
        for (const auto& [v, h] : {std::pair{link.t0_variable, h_first}, std::pair{link.tf_variable, h_last}}) {
            const Eigen::Index r = v < 0 ? -1 : row_of[static_cast<std::size_t>(v)];
            if (r < 0) continue;
            for (int i = 0; i < nx; ++i) a(r, from_last(link, i)) += h(i);
        }
    }

    // NOTE: the closure rows are weighted by w_end like the KKT rows of the end
    // nodes (w_k times the costate-equation residual), so both measure the same
    // discrete L2 quantity; the alternating mode moves a weighted closure row by its
    // own amplitude (w_end P'_{N-1}(+/-1) = +/-1).
    Eigen::Index r = n_kkt;
    Eigen::VectorXd closure_weight(n_closure);
    for (std::size_t p = 0; p < sys.phases.size(); ++p) {
        const auto& ph = sys.phases[p];
        for (int end = 0; end < 2; ++end) {
            const int k = end == 0 ? 0 : ph.nodes - 1;
            for (int j = 0; j < nx; ++j, ++r) {
                closure_weight(r - n_kkt) = ph.weights(k);
                a.row(r).segment(lambda_offset[p], nx * ph.nodes) = ph.weights(k) * closure_row(ph, nx, k, j);
            }
        }
    }

    for (const auto& link : sys.links) {
        const auto& from = sys.phases[static_cast<std::size_t>(link.from)];
        const double w = from.weights(from.nodes - 1);
        for (int i = 0; i < nx; ++i, ++r) {
            closure_weight(r - n_kkt) = w;
            a(r, unknown(link.to, i, 0)) += w;
            for (int j = 0; j < nx; ++j) a(r, from_last(link, j)) -= w * link.transitions.back()(i, j);
        }
    }
    Eigen::VectorXd raw = Eigen::VectorXd::Zero(n_unknown); // 0 where a node has no multiplier
    for (std::size_t c = 0; c < column.size(); ++c)
        if (column[c] >= 0) raw(column[c]) = sys.multipliers(static_cast<Eigen::Index>(c)) / factor[c];
    const Eigen::VectorXd closed = a.completeOrthogonalDecomposition().solve(b);

    // A carried phase's costates from its link (its own unknowns are in no row).
    Eigen::VectorXd closed_all = closed;
    for (const auto& link : sys.links) {
        const int n_through = sys.phases[static_cast<std::size_t>(link.through)].nodes;
        Eigen::VectorXd start(nx);
        for (int i = 0; i < nx; ++i) start(i) = closed(from_last(link, i));
        for (int k = 0; k < n_through; ++k) {
            const Eigen::VectorXd l = link.transitions[static_cast<std::size_t>(k)] * start;
            for (int j = 0; j < nx; ++j) closed_all(unknown(link.through, j, k)) = l(j);
        }
    }
    closure_result out;
    const auto closure_max = [&](const Eigen::VectorXd& x) {
        return n_closure == 0 ? 0.0 : (a.bottomRows(n_closure) * x).cwiseQuotient(closure_weight).cwiseAbs().maxCoeff();
    };
    out.raw_closure_residual = closure_max(raw);
    out.closure_residual = closure_max(closed);
    out.kkt_residual = n_kkt == 0 ? 0.0 : (a.topRows(n_kkt) * closed - b.head(n_kkt)).cwiseAbs().maxCoeff();
    for (std::size_t p = 0; p < sys.phases.size(); ++p) {
        const auto& ph = sys.phases[p];
        Eigen::MatrixXd l0(ph.nodes, nx), l1(ph.nodes, nx);
        for (int j = 0; j < nx; ++j)
            for (int k = 0; k < ph.nodes; ++k) {
                l0(k, j) = raw(lambda_offset[p] + j * ph.nodes + k);
                l1(k, j) = closed_all(lambda_offset[p] + j * ph.nodes + k);
            }
        out.raw_costates.push_back(std::move(l0));
        out.costates.push_back(std::move(l1));
    }
    return out;
}

} // namespace ocpaudit::optimizer
