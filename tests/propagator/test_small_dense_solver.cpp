// small_dense_solver promises SUNLinSol_Dense's factorisation and solve bit for
// bit. Oracle: SUNDIALS' own SUNDlsMat_denseGETRF and SUNDlsMat_denseGETRS (what
// SUNLinSol_Dense calls) on the same random matrices: every factor entry, every
// pivot, every solution bit and the zero-pivot return must agree. The CVODE BDF
// propagation of the flyby on it is compared with SUNLinSol_Dense's in
// test_small_nvector (same_propagation).

#include "small_dense_solver.hpp"

#include <sundials/sundials_context.hpp>
#include <sundials/sundials_dense.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using namespace ocpaudit::detail;

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

/// A column-major n x n matrix of the kind CVODE factors, I - gamma J: a unit
/// diagonal plus random entries over several binades, with exact zeros (whose
/// columns the elimination skips) and ties in magnitude (which the pivot
/// search breaks towards the first row) mixed in.
std::vector<double> random_matrix(std::mt19937_64& rng, sunindextype n, double gamma)
{
    std::uniform_int_distribution<int> pick(0, 7);
    std::uniform_real_distribution<double> mantissa(-2.0, 2.0);
    std::uniform_int_distribution<int> exponent(-6, 6);
    std::vector<double> a(static_cast<std::size_t>(n * n));
    for (sunindextype j = 0; j < n; ++j)
        for (sunindextype i = 0; i < n; ++i) {
            double v = 0.0;
            switch (pick(rng)) {
            case 0: v = 0.0; break;
            case 1: v = 1.0; break;
            case 2: v = -1.0; break;
            default: v = std::ldexp(mantissa(rng), exponent(rng));
            }
            a[static_cast<std::size_t>(j * n + i)] = (i == j ? 1.0 : 0.0) - gamma * v;
        }
    return a;
}

struct factored {
    std::vector<double> a;
    std::vector<sunindextype> pivots;
    sunindextype flag;
};

factored sundials_factor(std::vector<double> a, sunindextype n)
{
    std::vector<double*> cols(static_cast<std::size_t>(n));
    for (sunindextype j = 0; j < n; ++j) cols[static_cast<std::size_t>(j)] = a.data() + j * n;
    std::vector<sunindextype> p(static_cast<std::size_t>(n), -1);
    const sunindextype flag = SUNDlsMat_denseGETRF(cols.data(), n, n, p.data());
    return {std::move(a), std::move(p), flag};
}

std::vector<double> sundials_solve(std::vector<double> a, sunindextype n, std::vector<sunindextype> p,
                                   std::vector<double> b)
{
    std::vector<double*> cols(static_cast<std::size_t>(n));
    for (sunindextype j = 0; j < n; ++j) cols[static_cast<std::size_t>(j)] = a.data() + j * n;
    SUNDlsMat_denseGETRS(cols.data(), n, p.data(), b.data());
    return b;
}

TEST(small_dense_solver, factors_and_solves_bitwise_as_sundials)
{
    std::mt19937_64 rng(21u);
    std::uniform_real_distribution<double> rhs(-3.0, 3.0);
    int compared = 0;
    for (const sunindextype n : {1, 2, 4, 5, 8, 13, 20})
        for (const double gamma : {1e-3, 0.1, 1.0, 30.0})
            for (int draw = 0; draw < 25; ++draw) {
                const std::vector<double> a = random_matrix(rng, n, gamma);
                const factored expected = sundials_factor(a, n);
                factored got{a, std::vector<sunindextype>(static_cast<std::size_t>(n), -1), 0};
                got.flag = dense_lu_factor(got.a.data(), n, got.pivots.data());
                ASSERT_EQ(got.flag, expected.flag) << "n = " << n;
                if (expected.flag != 0) continue;
                for (std::size_t k = 0; k < a.size(); ++k)
                    ASSERT_EQ(bits(got.a[k]), bits(expected.a[k])) << "factor entry " << k << ", n = " << n;
                ASSERT_EQ(got.pivots, expected.pivots) << "n = " << n;
                std::vector<double> b(static_cast<std::size_t>(n));
                for (double& v : b) v = rhs(rng);
                const std::vector<double> x_expected = sundials_solve(expected.a, n, expected.pivots, b);
                dense_lu_solve(got.a.data(), n, got.pivots.data(), b.data());
                for (std::size_t k = 0; k < b.size(); ++k)
                    ASSERT_EQ(bits(b[k]), bits(x_expected[k])) << "solution entry " << k << ", n = " << n;
                ++compared;
            }
    EXPECT_GT(compared, 600);
}

TEST(small_dense_solver, a_zero_pivot_stops_with_its_index_as_sundials)
{
    // Column 1 becomes zero below and on the diagonal after eliminating column 0.
    const sunindextype n = 3;
    const std::vector<double> a{1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.5, 1.0, 7.0};
    const factored expected = sundials_factor(a, n);
    std::vector<double> mine = a;
    std::vector<sunindextype> p(3, -1);
    EXPECT_EQ(dense_lu_factor(mine.data(), n, p.data()), expected.flag);
    EXPECT_EQ(expected.flag, 2);
}

TEST(small_dense_solver, as_a_sunlinearsolver_it_solves_in_x_and_reports_a_singular_matrix)
{
    const sundials::Context context;
    const sunindextype n = 3;
    SUNLinearSolver s = new_small_dense_solver(n, context);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(SUNLinSolGetType(s), SUNLINEARSOLVER_DIRECT);
    SUNMatrix a = SUNDenseMatrix(n, n, context);
    N_Vector x = N_VNew_Serial(n, context), b = N_VNew_Serial(n, context);
    const double m[9] = {4.0, 1.0, 0.0, 1.0, 3.0, 1.0, 0.0, 1.0, 2.0}; // column-major, symmetric
    for (int k = 0; k < 9; ++k) SUNDenseMatrix_Data(a)[k] = m[k];
    const double want[3] = {1.0, -2.0, 0.5};
    for (int i = 0; i < 3; ++i) {
        double sum = 0.0;
        for (int j = 0; j < 3; ++j) sum += m[j * 3 + i] * want[j];
        NV_Ith_S(b, i) = sum;
    }
    EXPECT_EQ(SUNLinSolInitialize(s), SUNLS_SUCCESS);
    EXPECT_EQ(SUNLinSolSetup(s, a), SUNLS_SUCCESS);
    EXPECT_EQ(SUNLinSolSolve(s, a, x, b, 0.0), SUNLS_SUCCESS);
    // NOTE: a well-conditioned 3 x 3 system: a few ulp of the O(1) solution.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(NV_Ith_S(x, i), want[i], 1e-14);
    EXPECT_EQ(NV_Ith_S(b, 0), 4.0 * 1.0 + 1.0 * -2.0) << "b is left as it was";
    for (int k = 0; k < 9; ++k) SUNDenseMatrix_Data(a)[k] = 0.0;
    EXPECT_EQ(SUNLinSolSetup(s, a), SUNLS_LUFACT_FAIL);
    EXPECT_EQ(SUNLinSolLastFlag(s), 1);
    N_VDestroy(x);
    N_VDestroy(b);
    SUNMatDestroy(a);
    EXPECT_EQ(SUNLinSolFree(s), SUNLS_SUCCESS);
}

TEST(small_dense_matrix, zero_copy_scale_add_identity_and_clone_are_bitwise_sundials)
{
    const sundials::Context context;
    std::mt19937_64 rng(5u);
    for (const sunindextype n : {1, 4, 7}) {
        SUNMatrix mine = new_small_dense_matrix(n, context), theirs = SUNDenseMatrix(n, n, context);
        ASSERT_NE(mine, nullptr);
        EXPECT_EQ(SUNMatGetID(mine), SUNMATRIX_DENSE);
        const std::vector<double> a = random_matrix(rng, n, 3.7);
        const auto load = [&](SUNMatrix m) {
            for (std::size_t k = 0; k < a.size(); ++k) SUNDenseMatrix_Data(m)[k] = a[k];
        };
        const auto same = [&](const char* what) {
            for (sunindextype k = 0; k < n * n; ++k)
                ASSERT_EQ(bits(SUNDenseMatrix_Data(mine)[k]), bits(SUNDenseMatrix_Data(theirs)[k]))
                    << what << ", entry " << k << ", n = " << n;
        };
        for (const double c : {-0.37, 1.0, 0.0, -1e-3}) {
            load(mine);
            load(theirs);
            ASSERT_EQ(SUNMatScaleAddI(c, mine), SUNMAT_SUCCESS);
            ASSERT_EQ(SUNMatScaleAddI(c, theirs), SUNMAT_SUCCESS);
            same("scale_add_identity");
        }
        SUNMatrix clone = SUNMatClone(mine);
        ASSERT_NE(clone, nullptr);
        EXPECT_EQ(clone->ops->scaleaddi, mine->ops->scaleaddi) << "a clone keeps the small operations";
        ASSERT_EQ(SUNMatCopy(mine, clone), SUNMAT_SUCCESS);
        for (sunindextype k = 0; k < n * n; ++k)
            ASSERT_EQ(bits(SUNDenseMatrix_Data(clone)[k]), bits(SUNDenseMatrix_Data(mine)[k])) << "copy";
        ASSERT_EQ(SUNMatZero(clone), SUNMAT_SUCCESS);
        for (sunindextype k = 0; k < n * n; ++k) ASSERT_EQ(bits(SUNDenseMatrix_Data(clone)[k]), bits(0.0));
        SUNMatrix other = SUNDenseMatrix(n + 1, n + 1, context);
        EXPECT_EQ(SUNMatCopy(mine, other), SUNMAT_ILL_INPUT) << "a matrix of another size";
        SUNMatDestroy(other);
        SUNMatDestroy(clone);
        SUNMatDestroy(mine);
        SUNMatDestroy(theirs);
    }
}

} // namespace
