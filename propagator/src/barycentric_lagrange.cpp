#include "ocpaudit/propagator/interpolant.hpp"

#include "ocpaudit/core/lgl.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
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
}

void barycentric_lagrange::evaluate(double t, std::span<double> out) const
{
    // NOTE: hot path of every re-propagation. The node terms c_j = w_j / (t - t_j)
    // are formed a block at a time in a stack buffer, so Eigen vectorises the
    // divisions and the reductions (no allocation, no branch in the loop). A t
    // equal to a node makes a c_j infinite; that is detected once, afterwards.
    constexpr Eigen::Index block = 64;
    alignas(64) std::array<double, block> buffer;
    const Eigen::Index n = m_nodes.size();
    const Eigen::Index m = m_values.cols();
    double denominator = 0.0;
    for (Eigen::Index k = 0; k < m; ++k) out[static_cast<std::size_t>(k)] = 0.0;
    for (Eigen::Index j0 = 0; j0 < n; j0 += block) {
        const Eigen::Index len = std::min(block, n - j0);
        Eigen::Map<Eigen::ArrayXd> c(buffer.data(), len);
        c = m_weights.segment(j0, len).array() / (t - m_nodes.segment(j0, len).array());
        denominator += c.sum();
        for (Eigen::Index k = 0; k < m; ++k)
            out[static_cast<std::size_t>(k)] += c.matrix().dot(m_values.col(k).segment(j0, len));
    }
    if (std::isfinite(denominator)) {
        const double inv = 1.0 / denominator;
        for (Eigen::Index k = 0; k < m; ++k) out[static_cast<std::size_t>(k)] *= inv;
        return;
    }
    if (std::isnan(t)) {
        for (Eigen::Index k = 0; k < m; ++k) out[static_cast<std::size_t>(k)] = t;
        return;
    }
    // t is a node (or within an underflow of one): its value, exactly.
    Eigen::Index nearest = 0;
    (m_nodes.array() - t).abs().minCoeff(&nearest);
    for (Eigen::Index k = 0; k < m; ++k) out[static_cast<std::size_t>(k)] = m_values(nearest, k);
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
