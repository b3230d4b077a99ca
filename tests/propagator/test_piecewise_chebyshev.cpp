// piecewise_chebyshev: a phase_polynomial re-expanded per node interval (the
// steering law's costates). Oracles: the phase_polynomial itself (the same
// function to about its own rounding), exact node values, exactness on
// polynomials of the pieces' degree, and the series being short where the
// function is smooth (the point of it).

#include "piecewise_chebyshev.hpp"
#include "sail_flyby_phase.hpp"

#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/node_sets.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

namespace ocpaudit {
namespace {

using detail::piecewise_chebyshev;

constexpr double plateau_ulp = piecewise_chebyshev::plateau_tolerance / 2.220446049250313e-16;

// NOTE: the agreement asked of the series with the barycentric formula, relative
// to each component's largest node magnitude: both carry rounding of a few ulp
// and the series is cut at plateau_tolerance (16 ulp); 64 ulp leaves room for the
// sum of the cut coefficients and Clenshaw's own rounding. Measured on the flyby:
// 14.5 to 15.4 ulp.
constexpr double agreement = 64.0 * 2.220446049250313e-16;

/// The phase polynomial of @p values at @p time, with the phase's own representation.
phase_polynomial polynomial_of(const Eigen::VectorXd& time, const Eigen::MatrixXd& values)
{
    phase ph;
    ph.time = time;
    ph.states = values;
    ph.controls = Eigen::MatrixXd::Zero(time.size(), 1);
    return phase_polynomial(ph, values);
}

/// The largest |series - polynomial| / scale over 20 random times per node
/// interval, the ends of the phase included.
double largest_relative_gap(const Eigen::VectorXd& time, const Eigen::MatrixXd& values, const phase_polynomial& p,
                            const piecewise_chebyshev& s)
{
    const Eigen::ArrayXd scale = values.cwiseAbs().colwise().maxCoeff().transpose().array().max(1e-300);
    std::mt19937_64 rng(3u);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::array<double, 8> a{}, b{};
    const std::span<double> av(a.data(), static_cast<std::size_t>(values.cols())),
        bv(b.data(), static_cast<std::size_t>(values.cols()));
    double worst = 0.0;
    for (Eigen::Index i = 0; i + 1 < time.size(); ++i)
        for (int k = 0; k < 20; ++k) {
            const double t = time(i) + (time(i + 1) - time(i)) * unit(rng);
            p.evaluate(t, av);
            s.evaluate(t, bv);
            for (Eigen::Index q = 0; q < values.cols(); ++q)
                worst = std::max(worst, std::abs(a[static_cast<std::size_t>(q)] - b[static_cast<std::size_t>(q)])
                                            / scale(q));
        }
    return worst;
}

/// The largest error / scale against the exact polynomial through the nodes
/// (the barycentric formula in long double, 64-bit mantissa: 11 bits beyond
/// double), for the series (first) and for the double barycentric formula.
std::pair<double, double> errors_against_exact(const Eigen::VectorXd& time, const Eigen::MatrixXd& values,
                                               const phase_polynomial& p, const piecewise_chebyshev& s)
{
    const Eigen::Index n = time.size(), m = values.cols();
    std::vector<long double> w(static_cast<std::size_t>(n));
    for (Eigen::Index j = 0; j < n; ++j) {
        long double product = 1.0L;
        for (Eigen::Index k = 0; k < n; ++k)
            if (k != j) product *= static_cast<long double>(time(j)) - static_cast<long double>(time(k));
        w[static_cast<std::size_t>(j)] = 1.0L / product;
    }
    const Eigen::ArrayXd scale = values.cwiseAbs().colwise().maxCoeff().transpose().array().max(1e-300);
    std::mt19937_64 rng(5u);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::array<double, 8> a{}, b{};
    const std::span<double> av(a.data(), static_cast<std::size_t>(m)), bv(b.data(), static_cast<std::size_t>(m));
    double series = 0.0, barycentric = 0.0;
    for (Eigen::Index i = 0; i + 1 < n; ++i)
        for (int k = 0; k < 20; ++k) {
            const double t = time(i) + (time(i + 1) - time(i)) * unit(rng);
            s.evaluate(t, av);
            p.evaluate(t, bv);
            for (Eigen::Index q = 0; q < m; ++q) {
                long double num = 0.0L, den = 0.0L;
                for (Eigen::Index j = 0; j < n; ++j) {
                    const long double c = w[static_cast<std::size_t>(j)] / (t - static_cast<long double>(time(j)));
                    num += c * values(j, q);
                    den += c;
                }
                const long double exact = num / den;
                const auto uq = static_cast<std::size_t>(q);
                series = std::max(series, static_cast<double>(std::fabs(a[uq] - exact)) / scale(q));
                barycentric = std::max(barycentric, static_cast<double>(std::fabs(b[uq] - exact)) / scale(q));
            }
        }
    return {series, barycentric};
}

// NOTE: the error asked of the series against the exact polynomial: the cut's
// plateau_tolerance (16 ulp) plus the samples' and Clenshaw's rounding, allowed
// 16 more. Measured: 13 to 17 ulp on the flyby, where the barycentric formula
// itself errs by 2 to 8 (both relative to the component's largest node magnitude).
constexpr double exact_agreement = 32.0 * 2.220446049250313e-16;

TEST(piecewise_chebyshev, is_the_flyby_costate_polynomial_to_its_rounding_with_short_series)
{
    const sail2d_polar m(0.17, 1.0);
    for (int n : {24, 40, 100}) {
        const phase ph = ocpaudit::testing::make_sail_flyby_phase(m, n);
        const phase_polynomial p(ph, *ph.costates);
        const piecewise_chebyshev s(ph.time, *ph.costates, p);
        const double gap = largest_relative_gap(ph.time, *ph.costates, p, s);
        int longest = 0;
        for (Eigen::Index i = 0; i + 1 < n; ++i) longest = std::max(longest, s.terms(i));
        std::printf("[ figures  ] flyby %d nodes: gap %.2e of scale (%.1f ulp), longest series %d terms\n", n, gap,
                    gap / 2.220446049250313e-16, longest);
        EXPECT_LE(gap, agreement) << n << " nodes";
        const auto [series, barycentric] = errors_against_exact(ph.time, *ph.costates, p, s);
        std::printf("[ figures  ] flyby %d nodes against the exact polynomial: series %.1f ulp, barycentric %.1f ulp\n",
                    n, series / 2.220446049250313e-16, barycentric / 2.220446049250313e-16);
        EXPECT_LE(series, exact_agreement) << n << " nodes";
        // The point of the series: fewer terms than the n of the barycentric sum
        // (15 of 24, 8 of 40, 7 of 100 measured), and no divisions.
        EXPECT_GT(longest, 0) << n << " nodes: series made";
        EXPECT_LE(3 * longest, 2 * n) << n << " nodes";
    }
}

TEST(piecewise_chebyshev, random_node_data_still_agrees)
{
    // Random node values: a degree-23 polynomial with no smoothness to speak of.
    // On a node interval (a fifteenth of the phase mid-way, far less at the ends)
    // even it decays, so the series is cut; the gap must hold all the same.
    std::mt19937_64 rng(11u);
    std::uniform_real_distribution<double> v(-10.0, 10.0);
    const int n = 24;
    const Eigen::VectorXd t = lgl_times(n, 0.3, 2.9);
    Eigen::MatrixXd values(n, 3);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index q = 0; q < 3; ++q) values(i, q) = v(rng);
    const phase_polynomial p = polynomial_of(t, values);
    const piecewise_chebyshev s(t, values, p);
    const double gap = largest_relative_gap(t, values, p, s);
    const auto [series, barycentric] = errors_against_exact(t, values, p, s);
    std::printf("[ figures  ] random 24 nodes: gap %.2e of scale, against the exact polynomial series %.1f ulp, "
                "barycentric %.1f ulp\n",
                gap, series / 2.220446049250313e-16, barycentric / 2.220446049250313e-16);
    EXPECT_LE(gap, agreement);
    // NOTE: here the samples' rounding is the barycentric formula's (16 ulp measured),
    // not its 2 to 8 on smooth data; the series may not add more than the cut's 16.
    EXPECT_LE(series, barycentric + plateau_ulp * 2.220446049250313e-16 + exact_agreement / 2.0);
}

TEST(piecewise_chebyshev, low_degree_pieces_are_the_polynomial_itself)
{
    // 5 LGR intervals of 4 nodes (cubic pieces, as an hp mesh has) and a
    // 16-node LGL phase: short barycentric sums, left to the polynomial, so the
    // answers are its own, bit for bit, at the nodes and between them.
    const meshed_times mt = mesh_times(mesh_points::lgr, 5, 4, 0.0, 2.0);
    const sail2d_polar model(0.17, 1.0);
    const phase flyby = ocpaudit::testing::make_sail_flyby_phase(model, 16);
    for (const Eigen::VectorXd& time : {mt.time, flyby.time}) {
        const Eigen::Index n = time.size();
        Eigen::MatrixXd values(n, 2);
        for (Eigen::Index i = 0; i < n; ++i) {
            values(i, 0) = std::exp(time(i));
            values(i, 1) = std::sin(3.0 * time(i));
        }
        const phase_polynomial p = polynomial_of(time, values);
        const piecewise_chebyshev s(time, values, p);
        for (Eigen::Index i = 0; i + 1 < n; ++i) EXPECT_EQ(s.terms(i), 0) << n << " nodes, interval " << i;
        EXPECT_EQ(largest_relative_gap(time, values, p, s), 0.0) << n << " nodes";
        std::array<double, 2> out{};
        for (Eigen::Index i = 0; i < n; ++i) {
            s.evaluate(time(i), out);
            EXPECT_EQ(out[0], values(i, 0)) << "node " << i;
            EXPECT_EQ(out[1], values(i, 1)) << "node " << i;
        }
    }
}

TEST(piecewise_chebyshev, exact_at_the_nodes_where_it_makes_series)
{
    const sail2d_polar model(0.17, 1.0);
    const phase ph = ocpaudit::testing::make_sail_flyby_phase(model, 40);
    const piecewise_chebyshev s(ph.time, *ph.costates, phase_polynomial(ph, *ph.costates));
    std::array<double, 4> out{};
    for (Eigen::Index i = 0; i < ph.nodes(); ++i) {
        s.evaluate(ph.time(i), out);
        for (Eigen::Index q = 0; q < 4; ++q)
            EXPECT_EQ(out[static_cast<std::size_t>(q)], (*ph.costates)(i, q)) << "node " << i;
    }
}

TEST(piecewise_chebyshev, a_polynomial_of_the_pieces_degree_is_reproduced)
{
    // One global piece through 30 LGL nodes of a degree-29 polynomial: the series
    // reproduce it on every node interval to rounding, away from the nodes too.
    const int n = 30;
    const Eigen::VectorXd t = lgl_times(n, -1.0, 1.0);
    const auto f = [](double x) {
        return 0.3 - x + 2.0 * std::pow(x, 5) - 0.7 * std::pow(x, 11) + 0.05 * std::pow(x, 29);
    };
    Eigen::MatrixXd values(n, 1);
    for (Eigen::Index i = 0; i < n; ++i) values(i, 0) = f(t(i));
    const phase_polynomial p = polynomial_of(t, values);
    const piecewise_chebyshev s(t, values, p);
    EXPECT_GT(s.terms(n / 2), 0) << "a series mid-phase";
    double worst = 0.0;
    for (int k = 0; k <= 999; ++k) {
        const double x = -1.0 + 2.0 * (k + 0.5) / 1000.0;
        double y = 0.0;
        s.evaluate(x, {&y, 1});
        worst = std::max(worst, std::abs(y - f(x)));
    }
    // NOTE: |f| reaches 1.65 on [-1, 1]; 1e-14 is about 27 ulp of it.
    EXPECT_LE(worst, 1e-14);
}

} // namespace
} // namespace ocpaudit
