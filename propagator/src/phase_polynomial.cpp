#include "ocpaudit/propagator/interpolant.hpp"

#include <algorithm>

namespace ocpaudit {

namespace {

/// NOTE: four nodes, a cubic: the order of the piecewise interpolants
/// (pchip, cubic-spline) with no derivative estimate, exact for cubics.
constexpr Eigen::Index local_nodes = 4;

} // namespace

phase_polynomial::phase_polynomial(const Eigen::VectorXd& time, const Eigen::MatrixXd& values,
                                   const phase_representation& r)
{
    const Eigen::Index n = time.size();
    const auto add = [&](Eigen::Index first, Eigen::Index last, double end) {
        m_pieces.emplace_back(time.segment(first, last - first + 1), values.middleRows(first, last - first + 1));
        m_ends.push_back(end);
    };
    if (r.from == phase_representation::source::none || r.mesh.intervals() == 0) {
        // The node interval [t_i, t_(i+1)] through the nearest local_nodes nodes.
        for (Eigen::Index i = 0; i + 1 < n; ++i) {
            const Eigen::Index width = std::min(local_nodes, n);
            const Eigen::Index first = std::clamp<Eigen::Index>(i - (width / 2 - 1), 0, n - width);
            add(first, first + width - 1, time(i + 1));
        }
        if (n == 1) add(0, 0, time(0));
        return;
    }
    for (std::size_t j = 0; j < r.mesh.intervals(); ++j) {
        const auto [first, last] = r.mesh.interval(j, n);
        add(first, last, time(last));
    }
}

phase_polynomial::phase_polynomial(const phase& ph, const Eigen::MatrixXd& values)
    : phase_polynomial(ph.time, values, represent(ph))
{
}

std::size_t phase_polynomial::piece_at(double t) const
{
    // The first piece whose end is at or after t (the last beyond tf).
    const auto it = std::lower_bound(m_ends.begin(), m_ends.end(), t);
    return std::min(static_cast<std::size_t>(it - m_ends.begin()), m_pieces.size() - 1);
}

Eigen::Index phase_polynomial::degree_at(double t) const { return m_pieces[piece_at(t)].nodes().size() - 1; }

void phase_polynomial::evaluate(double t, std::span<double> out) const { m_pieces[piece_at(t)].evaluate(t, out); }

Eigen::MatrixXd phase_polynomial::evaluate_many(const Eigen::VectorXd& times) const
{
    if (m_pieces.size() == 1) return m_pieces.front().evaluate_many(times);
    Eigen::MatrixXd rows;
    for (Eigen::Index i = 0; i < times.size(); ++i) {
        const Eigen::MatrixXd row = m_pieces[piece_at(times(i))].evaluate_many(times.segment(i, 1));
        if (rows.size() == 0) rows.resize(times.size(), row.cols());
        rows.row(i) = row.row(0);
    }
    return rows;
}

} // namespace ocpaudit
