// Legendre-Gauss-Lobatto nodes, weights and differentiation matrix against
// closed forms and exactness on polynomials (Canuto et al., Spectral Methods,
// sec. 2.2): the n-point LGL rule integrates degree 2n - 3 exactly and the
// differentiation matrix is exact on degree < n.

#include "ocpaudit/core/lgl.hpp"

#include <gtest/gtest.h>

#include <vector>

#include <cmath>
#include <limits>
#include <random>

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
// NOTE: closed-form nodes and weights are correctly rounded; the Newton
// iteration and the weight formula leave a few ulps.
constexpr double closed_form_tol = 8 * eps;

TEST(lgl, three_nodes_match_closed_form)
{
    const Eigen::VectorXd x = ocpaudit::lgl_nodes(3), w = ocpaudit::lgl_weights(3);
    EXPECT_EQ(x(0), -1.0);
    EXPECT_NEAR(x(1), 0.0, closed_form_tol);
    EXPECT_EQ(x(2), 1.0);
    EXPECT_NEAR(w(0), 1.0 / 3.0, closed_form_tol);
    EXPECT_NEAR(w(1), 4.0 / 3.0, closed_form_tol);
    EXPECT_NEAR(w(2), 1.0 / 3.0, closed_form_tol);
}

TEST(lgl, five_nodes_match_closed_form)
{
    const Eigen::VectorXd x = ocpaudit::lgl_nodes(5), w = ocpaudit::lgl_weights(5);
    const double a = std::sqrt(3.0 / 7.0);
    const double nodes[] = {-1.0, -a, 0.0, a, 1.0};
    const double weights[] = {1.0 / 10.0, 49.0 / 90.0, 32.0 / 45.0, 49.0 / 90.0, 1.0 / 10.0};
    for (int i = 0; i < 5; ++i) {
        EXPECT_NEAR(x(i), nodes[i], closed_form_tol) << "node " << i;
        EXPECT_NEAR(w(i), weights[i], closed_form_tol) << "weight " << i;
    }
}

class lgl_order : public ::testing::TestWithParam<int> {};

TEST_P(lgl_order, nodes_ascending_and_symmetric)
{
    const int n = GetParam();
    const Eigen::VectorXd x = ocpaudit::lgl_nodes(n);
    ASSERT_EQ(x.size(), n);
    for (int i = 1; i < n; ++i) EXPECT_GT(x(i), x(i - 1)) << "node " << i;
    for (int i = 0; i < n; ++i) EXPECT_NEAR(x(i), -x(n - 1 - i), 4 * eps) << "node " << i;
}

TEST_P(lgl_order, interior_nodes_are_roots_of_legendre_derivative)
{
    // P'_{n-1}(x) = (n-1) (x P_{n-1} - P_{n-2}) / (x^2 - 1); its zeros are the interior nodes.
    const int n = GetParam();
    const Eigen::VectorXd x = ocpaudit::lgl_nodes(n);
    const int order = n - 1;
    for (int i = 1; i < n - 1; ++i) {
        const double xi = x(i);
        const double dp = order * (xi * ocpaudit::legendre(order, xi) - ocpaudit::legendre(order - 1, xi)) / (xi * xi - 1.0);
        // NOTE: |P''| <= N^2 (N+1)^2 / 4 bounds how far a root is from its
        // rounded value; an ulp in x moves P' by at most that times eps.
        EXPECT_LE(std::abs(dp), 4.0 * order * order * (order + 1.0) * (order + 1.0) / 4.0 * eps) << "node " << i;
    }
}

TEST_P(lgl_order, weights_sum_to_two_and_integrate_degree_2n_minus_3)
{
    const int n = GetParam();
    const Eigen::VectorXd x = ocpaudit::lgl_nodes(n), w = ocpaudit::lgl_weights(n);
    // NOTE: each sum has n terms of magnitude <= 2 (w_i > 0, |x_i| <= 1): n ulps of 2.
    const double tol = 2.0 * n * eps;
    EXPECT_NEAR(w.sum(), 2.0, tol);
    for (int k = 0; k <= 2 * n - 3; ++k) {
        double q = 0.0;
        for (int i = 0; i < n; ++i) q += w(i) * std::pow(x(i), k);
        const double exact = (k % 2 == 0) ? 2.0 / (k + 1.0) : 0.0;
        EXPECT_NEAR(q, exact, tol) << "x^" << k;
    }
    // One degree higher it is not exact: with N = n - 1 the rule gives 2 / N for
    // the integral of P_N^2, which is 2 / (2N + 1), so the test could fail.
    const int order = n - 1;
    double q = 0.0;
    for (int i = 0; i < n; ++i) q += w(i) * std::pow(ocpaudit::legendre(order, x(i)), 2);
    EXPECT_NEAR(q, 2.0 / order, tol) << "LGL quadrature of P_N^2";
    EXPECT_GT(std::abs(q - 2.0 / (2.0 * order + 1.0)), 0.5 / order);
}

TEST_P(lgl_order, differentiation_matrix_exact_below_degree_n)
{
    const int n = GetParam();
    const Eigen::VectorXd x = ocpaudit::lgl_nodes(n);
    const Eigen::MatrixXd d = ocpaudit::lgl_differentiation_matrix(n);
    std::mt19937_64 rng(1234u + static_cast<unsigned>(n));
    std::uniform_real_distribution<double> coef(-1.0, 1.0);
    const double d_norm = d.cwiseAbs().rowwise().sum().maxCoeff();
    for (int trial = 0; trial < 5; ++trial) {
        Eigen::VectorXd c(n); // degree n - 1
        for (int k = 0; k < n; ++k) c(k) = coef(rng);
        Eigen::VectorXd f(n), df(n);
        for (int i = 0; i < n; ++i) {
            double p = 0.0, dp = 0.0;
            for (int k = n - 1; k >= 0; --k) {
                dp = dp * x(i) + p;
                p = p * x(i) + c(k);
            }
            f(i) = p;
            df(i) = dp;
        }
        // NOTE: |D f - f'| <= ||D||_inf (rounding of f and of D's entries, n ulps
        // each) + rounding of the reference f' (n^2 ulps of sum |c_k|).
        const double tol = (2.0 * n * d_norm * c.cwiseAbs().sum() + n * n * c.cwiseAbs().sum()) * eps;
        const Eigen::VectorXd err = d * f - df;
        EXPECT_LE(err.cwiseAbs().maxCoeff(), tol) << "trial " << trial;
    }
}

INSTANTIATE_TEST_SUITE_P(orders, lgl_order, ::testing::Values(2, 3, 4, 5, 8, 13, 20, 40, 64));

TEST(lgl, times_map_onto_interval)
{
    const Eigen::VectorXd t = ocpaudit::lgl_times(7, 0.5, 3.0);
    EXPECT_DOUBLE_EQ(t(0), 0.5);
    EXPECT_DOUBLE_EQ(t(6), 3.0);
    EXPECT_NEAR(t(3), 1.75, 4 * eps);
}

TEST(lgl, barycentric_weights_match_definition)
{
    // w_j = c / prod_{k != j} (x_j - x_k) on [-1, 1] nodes, one c > 0 for all j.
    const Eigen::VectorXd x = ocpaudit::lgl_nodes(9);
    const Eigen::VectorXd w = ocpaudit::barycentric_weights(x);
    std::vector<double> c(9);
    for (int j = 0; j < 9; ++j) {
        double p = 1.0;
        for (int k = 0; k < 9; ++k)
            if (k != j) p *= x(j) - x(k);
        c[j] = w(j) * p;
    }
    EXPECT_GT(c[0], 0.0);
    for (int j = 0; j < 9; ++j) EXPECT_NEAR(c[j] / c[0], 1.0, 32 * eps) << "weight " << j;
    EXPECT_DOUBLE_EQ(w.cwiseAbs().maxCoeff(), 1.0);
}

TEST(lgl, barycentric_weights_stay_finite_and_exact_for_thousands_of_nodes)
{
    // The plain products overflow past ~700 LGL nodes (1000 nodes: 437 infinite weights).
    for (int n : {1000, 3000}) {
        const Eigen::VectorXd x = ocpaudit::lgl_nodes(n);
        const Eigen::VectorXd w = ocpaudit::barycentric_weights(x);
        ASSERT_TRUE(w.allFinite()) << n;
        ASSERT_GT(w.cwiseAbs().minCoeff(), 0.0) << n;
        // Second barycentric form on p(x) = x^3 - 2x + 1, exact for any n > 3.
        for (double t : {-0.9371, 0.123456, 0.77}) {
            double num = 0.0, den = 0.0;
            for (int j = 0; j < n; ++j) {
                const double c = w(j) / (t - x(j));
                num += c * (x(j) * x(j) * x(j) - 2.0 * x(j) + 1.0);
                den += c;
            }
            // NOTE: the second form's error grows with the Lebesgue constant,
            // O(log n) for LGL nodes; 1e-11 is ~50000 ulps of the O(1) values.
            EXPECT_NEAR(num / den, t * t * t - 2.0 * t + 1.0, 1e-11) << "n = " << n << ", t = " << t;
        }
    }
}

} // namespace
