#include "piecewise_chebyshev.hpp"

#include "control_interpolants.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

namespace ocpaudit::detail {

namespace {

/// NOTE: the first expansion's degree; doubled (up to the piece's own degree,
/// where the expansion is exact, or max_series_degree) while its tail has not
/// reached the plateau. The flyby's costates keep 5 to 8 terms at 40 nodes
/// (propagator/NOTES.md).
constexpr Eigen::Index first_degree = 11;
/// NOTE: pieces of lower degree are left to the barycentric formula, whose sum
/// is short there: on the flyby's whole audit the series cost more to make than
/// they saved below 24 nodes (propagator/NOTES.md).
constexpr Eigen::Index min_series_degree = 23;
/// NOTE: no series beyond this degree is tried: one that needs more does not pay
/// against the barycentric sum it replaces, and trying the piece's own degree on
/// every interval of noisy node data would cost O(N^2) samples, O(N^3) work.
constexpr Eigen::Index max_series_degree = 32;
/// Trailing coefficients that must all be below the tolerance before a series
/// of less than the piece's degree is tried: one small coefficient can be a
/// chance zero of a slowly decaying series.
constexpr Eigen::Index tail_checked = 3;

/// The (d + 1) x (d + 1) map from values at the Chebyshev points x_k = cos(pi k / d)
/// to the coefficients of the degree-d interpolant sum_j a_j T_j (the DCT-I with
/// the end terms halved).
Eigen::MatrixXd values_to_coefficients(Eigen::Index d)
{
    Eigen::MatrixXd m(d + 1, d + 1);
    for (Eigen::Index j = 0; j <= d; ++j)
        for (Eigen::Index k = 0; k <= d; ++k) {
            const double end = (k == 0 || k == d) ? 0.5 : 1.0;
            m(j, k) = (2.0 / static_cast<double>(d)) * end
                      * std::cos(std::numbers::pi * static_cast<double>(j * k) / static_cast<double>(d));
        }
    m.row(0) *= 0.5;
    m.row(d) *= 0.5;
    return m;
}

/// sum_j a_j T_j(x) for each of the m columns of the row-major terms x m
/// coefficients @p c, into @p out, by Clenshaw's recurrence: b_j = a_j + 2x
/// b_(j+1) - b_(j+2), the sum a_0 + x b_1 - b_2. Width M when M > 0, else @p m.
template <std::size_t M>
void clenshaw_rows(const double* c, std::size_t terms, double x, double* out, std::size_t m = M)
{
    constexpr std::size_t capacity = M > 0 ? M : max_stack_components;
    const std::size_t width = M > 0 ? M : m;
    std::array<double, capacity> b1, b2; // the first width entries are zeroed here
    for (std::size_t q = 0; q < width; ++q) b1[q] = b2[q] = 0.0;
    const double two_x = 2.0 * x;
    for (std::size_t j = terms - 1; j >= 1; --j)
        for (std::size_t q = 0; q < width; ++q) {
            const double b = c[j * width + q] + two_x * b1[q] - b2[q];
            b2[q] = b1[q];
            b1[q] = b;
        }
    for (std::size_t q = 0; q < width; ++q) out[q] = c[q] + x * b1[q] - b2[q];
}

/// Coefficients of one interval's series: terms x m, row-major as m_coefficients.
using coefficients = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

} // namespace

piecewise_chebyshev::piecewise_chebyshev(const Eigen::VectorXd& time, const Eigen::MatrixXd& values,
                                         phase_polynomial p)
    : m_polynomial(std::move(p)), m_times(time.data(), time.data() + time.size()),
      m_width(static_cast<std::size_t>(values.cols()))
{
    const Eigen::Index n = time.size(), m = values.cols();
    m_node_values.resize(static_cast<std::size_t>(n * m));
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index k = 0; k < m; ++k) m_node_values[static_cast<std::size_t>(i * m + k)] = values(i, k);
    Eigen::ArrayXd tolerance = Eigen::ArrayXd::Zero(m);
    if (n > 0) tolerance = plateau_tolerance * values.cwiseAbs().colwise().maxCoeff().transpose().array();

    std::map<Eigen::Index, Eigen::MatrixXd> maps; // by degree: the few the intervals use
    std::array<double, max_stack_components> row{}, sum{};
    const std::span<double> row_view(row.data(), m_width);
    // The degree-d series of node interval [a, b]: samples at its Chebyshev
    // points (the ends are the nodes themselves), mapped to coefficients.
    const auto series = [&](Eigen::Index i, Eigen::Index d, double mid, double half) {
        Eigen::MatrixXd v(d + 1, m);
        v.row(0) = values.row(i + 1);
        v.row(d) = values.row(i);
        for (Eigen::Index k = 1; k < d; ++k) {
            m_polynomial.evaluate(
                mid + half * std::cos(std::numbers::pi * static_cast<double>(k) / static_cast<double>(d)), row_view);
            for (Eigen::Index q = 0; q < m; ++q) v(k, q) = row[static_cast<std::size_t>(q)];
        }
        auto found = maps.find(d);
        if (found == maps.end()) found = maps.emplace(d, values_to_coefficients(d)).first;
        // NOTE: the product into a column-major matrix, then copied: Eigen's kernel
        // for a row-major result sums in another order (coefficients differing in
        // the last bits).
        const Eigen::MatrixXd product = found->second * v;
        return coefficients(product);
    };
    // A small tail is a hint, not a proof (a slowly decaying series can alias
    // into it): a series is taken only where it also meets the polynomial within
    // the tolerance half-way, in angle, between its Chebyshev points, where an
    // interpolant's error peaks: next to either end and mid-way (its error
    // equioscillates, so any of its lobes shows it).
    const auto meets = [&](const coefficients& c, double mid, double half) {
        const Eigen::Index d = c.rows() - 1;
        for (const Eigen::Index k : {Eigen::Index{0}, d / 2, d - 1}) {
            const double x = std::cos(std::numbers::pi * (static_cast<double>(k) + 0.5) / static_cast<double>(d));
            m_polynomial.evaluate(mid + half * x, row_view);
            clenshaw_rows<0>(c.data(), static_cast<std::size_t>(c.rows()), x, sum.data(), m_width);
            for (Eigen::Index q = 0; q < m; ++q) {
                const auto uq = static_cast<std::size_t>(q);
                if (!(std::abs(sum[uq] - row[uq]) <= tolerance(q))) return false;
            }
        }
        return true;
    };
    const auto small_tail = [&](const coefficients& c) {
        for (Eigen::Index j = std::max<Eigen::Index>(c.rows() - tail_checked, 1); j < c.rows(); ++j)
            if (!(c.row(j).transpose().array().abs() <= tolerance).all()) return false;
        return true;
    };
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
        const double a = time(i), b = time(i + 1), mid = 0.5 * (a + b), half = 0.5 * (b - a);
        const Eigen::Index exact = m_polynomial.degree_at(mid);
        const Eigen::Index largest = std::min(exact, max_series_degree);
        m_mid.push_back(mid);
        m_inv_half.push_back(1.0 / half);
        m_offset.push_back(m_coefficients.size());
        coefficients c;
        bool found = false;
        if (exact >= min_series_degree)
            for (Eigen::Index d = std::min(first_degree, largest);; d = std::min(2 * d, largest)) {
                c = series(i, d, mid, half);
                if ((d == exact || small_tail(c)) && meets(c, mid, half)) {
                    found = true;
                    break;
                }
                if (d == largest) break;
            }
        if (!found) {
            // NOTE: a piece of low degree, or one whose samples' rounding is above
            // the tolerance (node data with no smoothness): the polynomial itself
            // answers on this interval.
            m_terms.push_back(0);
            continue;
        }
        m_any_series = true;
        // Cut trailing coefficients while those cut, summed, stay within the tolerance
        // (|T_j| <= 1, so the sum bounds what the cut changes).
        Eigen::Index keep = c.rows();
        Eigen::ArrayXd cut = Eigen::ArrayXd::Zero(m);
        while (keep > 1) {
            const Eigen::ArrayXd more = cut + c.row(keep - 1).transpose().array().abs();
            if (!(more <= tolerance).all()) break;
            cut = more;
            --keep;
        }
        m_terms.push_back(static_cast<int>(keep));
        m_coefficients.insert(m_coefficients.end(), c.data(), c.data() + keep * m);
    }
}

void piecewise_chebyshev::evaluate(double t, std::span<double> out) const
{
    const std::size_t n = m_times.size(), m = m_width;
    if (!m_any_series) {
        m_polynomial.evaluate(t, out);
        return;
    }
    // The interval [t_i, t_(i+1)) holding t, the end ones extending beyond the
    // phase; a propagation asks near its last time, so that interval is tried first.
    std::size_t i = m_last;
    if (!((i == 0 || m_times[i] <= t) && (i + 2 == n || t < m_times[i + 1]))) {
        const auto it = std::upper_bound(m_times.begin() + 1, m_times.end() - 1, t);
        i = static_cast<std::size_t>(it - (m_times.begin() + 1));
        m_last = i;
    }
    if (t == m_times[i] || t == m_times[i + 1]) {
        const std::size_t node = t == m_times[i] ? i : i + 1;
        for (std::size_t q = 0; q < m; ++q) out[q] = m_node_values[node * m + q];
        return;
    }
    const auto terms = static_cast<std::size_t>(m_terms[i]);
    if (terms == 0) {
        m_polynomial.evaluate(t, out);
        return;
    }
    const double x = (t - m_mid[i]) * m_inv_half[i];
    const double* c = m_coefficients.data() + m_offset[i];
    // NOTE: the widths of the planar and the 3-D costates get their own loops,
    // whose fixed trip count keeps b_1 and b_2 in registers.
    switch (m) {
    case 4: clenshaw_rows<4>(c, terms, x, out.data()); return;
    case 6: clenshaw_rows<6>(c, terms, x, out.data()); return;
    default: clenshaw_rows<0>(c, terms, x, out.data(), m); return;
    }
}

} // namespace ocpaudit::detail
