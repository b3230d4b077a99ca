#include "control_interpolants.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <boost/math/interpolators/cubic_hermite.hpp>

#include <stdexcept>
#include <vector>

namespace ocpaudit::detail {

namespace {

using hermite_type = boost::math::interpolators::cubic_hermite<std::vector<double>>;

/// Node slopes of the C2 cubic spline through (x_i, y_i) with not-a-knot ends
/// (the third derivative is continuous at x_1 and x_{N-2}), so the spline is
/// exact on cubics. Fewer than 4 nodes: the interpolating line or parabola.
Eigen::VectorXd not_a_knot_slopes(const Eigen::VectorXd& x, const Eigen::VectorXd& y)
{
    const Eigen::Index n = x.size();
    const Eigen::VectorXd h = x.tail(n - 1) - x.head(n - 1);
    const Eigen::VectorXd delta = (y.tail(n - 1) - y.head(n - 1)).cwiseQuotient(h);
    Eigen::VectorXd s(n);
    if (n == 2) {
        s.setConstant(delta(0));
        return s;
    }
    if (n == 3) {
        const double c = (delta(1) - delta(0)) / (x(2) - x(0));
        for (Eigen::Index i = 0; i < 3; ++i) s(i) = delta(0) + c * (2.0 * x(i) - x(0) - x(1));
        return s;
    }
    // NOTE: slope form of the continuity of y'' at interior nodes,
    //   h_i s_{i-1} + 2 (h_{i-1} + h_i) s_i + h_{i-1} s_{i+1} = 3 (h_i delta_{i-1} + h_{i-1} delta_i),
    // closed by the not-a-knot rows (de Boor, A Practical Guide to Splines, ch. IV).
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<std::size_t>(3 * n));
    Eigen::VectorXd rhs(n);
    const double x31 = h(0) + h(1);
    entries.emplace_back(0, 0, h(1));
    entries.emplace_back(0, 1, x31);
    rhs(0) = ((h(0) + 2.0 * x31) * h(1) * delta(0) + h(0) * h(0) * delta(1)) / x31;
    for (Eigen::Index i = 1; i < n - 1; ++i) {
        entries.emplace_back(i, i - 1, h(i));
        entries.emplace_back(i, i, 2.0 * (h(i - 1) + h(i)));
        entries.emplace_back(i, i + 1, h(i - 1));
        rhs(i) = 3.0 * (h(i) * delta(i - 1) + h(i - 1) * delta(i));
    }
    const double hl = h(n - 2), hp = h(n - 3), xn = hl + hp;
    entries.emplace_back(n - 1, n - 2, xn);
    entries.emplace_back(n - 1, n - 1, hp);
    rhs(n - 1) = (hl * hl * delta(n - 3) + (2.0 * xn + hl) * hp * delta(n - 2)) / xn;

    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(a);
    if (lu.info() != Eigen::Success)
        throw std::invalid_argument("cubic spline: the not-a-knot system is singular (repeated node times?)");
    s = lu.solve(rhs);
    return s;
}

} // namespace

std::unique_ptr<control_interpolant> make_cubic_spline_interpolant(const phase& ph)
{
    const std::vector<double> times(ph.time.data(), ph.time.data() + ph.time.size());
    std::vector<hermite_type> components;
    components.reserve(static_cast<std::size_t>(ph.controls.cols()));
    for (Eigen::Index k = 0; k < ph.controls.cols(); ++k) {
        const Eigen::VectorXd values = ph.controls.col(k);
        const Eigen::VectorXd slopes = not_a_knot_slopes(ph.time, values);
        std::vector<double> x = times;
        std::vector<double> y(values.data(), values.data() + values.size());
        std::vector<double> dydx(slopes.data(), slopes.data() + slopes.size());
        components.emplace_back(std::move(x), std::move(y), std::move(dydx));
    }
    return std::make_unique<per_component_interpolant<hermite_type>>(interpolant_kind::cubic_spline, ph,
                                                                     std::move(components));
}

} // namespace ocpaudit::detail
