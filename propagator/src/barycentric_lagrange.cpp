#include "ocpaudit/propagator/interpolant.hpp"

#include "ocpaudit/core/lgl.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace ocpaudit {

barycentric_lagrange::barycentric_lagrange(Eigen::VectorXd nodes, Eigen::MatrixXd values)
    : m_nodes(std::move(nodes)), m_values(std::move(values))
{
    if (m_nodes.size() < 1)
        throw std::invalid_argument("barycentric_lagrange: found no nodes, expected at least one");
    if (m_values.rows() != m_nodes.size())
        throw std::invalid_argument(fmt::format("barycentric_lagrange: found {} value rows, expected {} (one per node)",
                                                m_values.rows(), m_nodes.size()));
    for (Eigen::Index j = 1; j < m_nodes.size(); ++j)
        if (!(m_nodes(j) > m_nodes(j - 1)))
            throw std::invalid_argument(
                fmt::format("barycentric_lagrange: node {} = {:.17g} does not exceed node {} = {:.17g}, expected "
                            "strictly increasing nodes",
                            j, m_nodes(j), j - 1, m_nodes(j - 1)));
    m_weights = barycentric_weights(m_nodes);
    m_values_by_node = m_values.transpose();
}

void barycentric_lagrange::evaluate(double t, std::span<double> out) const
{
    const Eigen::Index n = m_nodes.size();
    const Eigen::Index m = m_values.cols();
    const double* nodes = m_nodes.data();
    const double* weights = m_weights.data();
    const double* values = m_values_by_node.data();
    for (Eigen::Index k = 0; k < m; ++k) out[static_cast<std::size_t>(k)] = 0.0;
    double denominator = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
        const double dt = t - nodes[j];
        if (dt == 0.0) {
            for (Eigen::Index k = 0; k < m; ++k) out[static_cast<std::size_t>(k)] = values[j * m + k];
            return;
        }
        const double c = weights[j] / dt;
        denominator += c;
        for (Eigen::Index k = 0; k < m; ++k) out[static_cast<std::size_t>(k)] += c * values[j * m + k];
    }
    const double inv = 1.0 / denominator;
    for (Eigen::Index k = 0; k < m; ++k) out[static_cast<std::size_t>(k)] *= inv;
}

Eigen::MatrixXd barycentric_lagrange::evaluate_many(const Eigen::VectorXd& times) const
{
    const Eigen::Index n = m_nodes.size();
    // NOTE: W(i, j) = (w_j / (t_i - t_j)) / sum_k (w_k / (t_i - t_k)); a time
    // equal to a node gives the unit row, so the product is exact there too.
    Eigen::MatrixXd w(times.size(), n);
    for (Eigen::Index i = 0; i < times.size(); ++i) {
        Eigen::Index exact = -1;
        for (Eigen::Index j = 0; j < n && exact < 0; ++j)
            if (times(i) == m_nodes(j)) exact = j;
        if (exact >= 0) {
            w.row(i).setZero();
            w(i, exact) = 1.0;
            continue;
        }
        w.row(i) = (m_weights.array() / (times(i) - m_nodes.array())).matrix().transpose();
        w.row(i) /= w.row(i).sum();
    }
    return w * m_values;
}

} // namespace ocpaudit
