// small_nvector promises nvector_serial's arithmetic bit for bit. Oracle:
// nvector_serial itself (the installed SUNDIALS, fused operations on). Every
// operation runs on two sets of vectors holding the same random data, one of
// each kind, with the same aliasing of arguments and the same coefficients
// (1, -1 and 0 among them, since nvector_serial's special cases hang on them);
// every output vector and every returned value must agree in every bit. Then
// the CVODE and ARKODE propagations of the flyby on either vector must agree
// in every state bit and every step count.

#include "sail_flyby_phase.hpp"

#include "arkode_integrator.hpp"
#include "cvode_integrator.hpp"
#include "small_nvector.hpp"

#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.hpp>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace ocpaudit;
using detail::nvector_kind;

constexpr std::array<sunindextype, 5> lengths{1, 4, 6, 8, 13};
// NOTE: a rounding difference (c (x + y) against c x + c y, an order of
// summation) shows on a fraction of random draws; 12 draws of each case at
// every length make a miss unlikely, and the draws are fixed by the seed.
constexpr int draws = 12;

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

/// Random values over many binades, with exact zeros, ones and negatives mixed in.
double random_value(std::mt19937_64& rng)
{
    std::uniform_int_distribution<int> pick(0, 9);
    std::uniform_real_distribution<double> mantissa(-2.0, 2.0);
    std::uniform_int_distribution<int> exponent(-8, 8);
    switch (pick(rng)) {
    case 0: return 0.0;
    case 1: return 1.0;
    case 2: return -1.0;
    default: return std::ldexp(mantissa(rng), exponent(rng));
    }
}

/// What one operation does to a set of vectors: the values it returns.
using operation = std::function<std::vector<double>(std::vector<N_Vector>& v)>;

class small_nvector_test : public ::testing::Test {
protected:
    sundials::Context m_context;
    std::mt19937_64 m_rng{20261218u};

    /// Runs @p op on @p count vectors of each kind filled alike (by @p fill,
    /// else random values), and compares outputs and returns bit for bit.
    void expect_same(const std::string& what, int count, const operation& op,
                     const std::function<double(int vector, sunindextype element)>& fill = nullptr)
    {
        for (const sunindextype n : lengths) {
            for (int draw = 0; draw < draws; ++draw) {
                std::vector<N_Vector> serial, small;
                for (int k = 0; k < count; ++k) {
                    serial.push_back(detail::new_nvector(nvector_kind::serial, n, m_context));
                    small.push_back(detail::new_nvector(nvector_kind::small, n, m_context));
                    for (sunindextype i = 0; i < n; ++i) {
                        const double v = fill ? fill(k, i) : random_value(m_rng);
                        N_VGetArrayPointer(serial.back())[i] = v;
                        N_VGetArrayPointer(small.back())[i] = v;
                    }
                }
                const std::vector<double> serial_out = op(serial);
                const std::vector<double> small_out = op(small);
                ASSERT_EQ(serial_out.size(), small_out.size()) << what;
                for (std::size_t r = 0; r < serial_out.size(); ++r)
                    ASSERT_EQ(bits(serial_out[r]), bits(small_out[r]))
                        << what << ", length " << n << ", draw " << draw << ", returned value " << r << ": "
                        << serial_out[r] << " against " << small_out[r];
                for (int k = 0; k < count; ++k)
                    for (sunindextype i = 0; i < n; ++i) {
                        const double s = N_VGetArrayPointer(serial[k])[i];
                        const double m = N_VGetArrayPointer(small[k])[i];
                        ASSERT_EQ(bits(s), bits(m)) << what << ", length " << n << ", draw " << draw << ", vector "
                                                    << k << ", element " << i << ": " << s << " against " << m;
                    }
                for (int k = 0; k < count; ++k) {
                    N_VDestroy(serial[k]);
                    N_VDestroy(small[k]);
                }
            }
        }
    }

    /// Coefficients: nvector_serial's special values and random ones.
    std::vector<double> coefficients()
    {
        std::uniform_real_distribution<double> u(-3.0, 3.0);
        return {1.0, -1.0, 0.0, 0.75, -0.75, u(m_rng), u(m_rng)};
    }
};

TEST_F(small_nvector_test, reports_the_serial_id_and_clones_its_length)
{
    for (const sunindextype n : lengths) {
        N_Vector v = detail::new_small_nvector(n, m_context);
        ASSERT_NE(v, nullptr);
        EXPECT_EQ(N_VGetVectorID(v), SUNDIALS_NVEC_SERIAL);
        EXPECT_EQ(N_VGetLength(v), n);
        EXPECT_EQ(NV_LENGTH_S(v), n) << "the content is a serial vector's";
        EXPECT_EQ(NV_DATA_S(v), N_VGetArrayPointer(v));
        sunindextype lrw = 0, liw = 0;
        N_VSpace(v, &lrw, &liw);
        EXPECT_EQ(lrw, n);
        EXPECT_EQ(liw, 1);
        N_Vector c = N_VClone(v);
        ASSERT_NE(c, nullptr);
        EXPECT_EQ(N_VGetLength(c), n);
        EXPECT_NE(N_VGetArrayPointer(c), N_VGetArrayPointer(v));
        N_VConst(2.5, c); // writes all n elements of its own array
        EXPECT_EQ(N_VGetArrayPointer(c)[n - 1], 2.5);
        N_Vector e = N_VCloneEmpty(v);
        ASSERT_NE(e, nullptr);
        EXPECT_EQ(N_VGetArrayPointer(e), nullptr);
        N_VSetArrayPointer(N_VGetArrayPointer(c), e);
        EXPECT_EQ(N_VGetArrayPointer(e), N_VGetArrayPointer(c));
        N_VDestroy(e); // must not free c's array
        EXPECT_EQ(N_VGetArrayPointer(c)[0], 2.5);
        N_VDestroy(c);
        N_VDestroy(v);
    }
}

// The integrators must find every operation nvector_serial offers with its
// fused operations on: a missing one would make SUNDIALS fall back to its
// generic loops (another summation, another cost) or refuse the vector.
TEST_F(small_nvector_test, offers_every_operation_the_fused_serial_vector_offers)
{
    N_Vector serial = detail::new_nvector(nvector_kind::serial, 4, m_context);
    N_Vector small = detail::new_nvector(nvector_kind::small, 4, m_context);
#define OCPAUDIT_SAME_OP(field)                                                                                  \
    EXPECT_EQ(serial->ops->field != nullptr, small->ops->field != nullptr) << #field;
    OCPAUDIT_SAME_OP(nvgetvectorid)
    OCPAUDIT_SAME_OP(nvclone)
    OCPAUDIT_SAME_OP(nvcloneempty)
    OCPAUDIT_SAME_OP(nvdestroy)
    OCPAUDIT_SAME_OP(nvspace)
    OCPAUDIT_SAME_OP(nvgetarraypointer)
    OCPAUDIT_SAME_OP(nvgetdevicearraypointer)
    OCPAUDIT_SAME_OP(nvsetarraypointer)
    OCPAUDIT_SAME_OP(nvgetcommunicator)
    OCPAUDIT_SAME_OP(nvgetlength)
    OCPAUDIT_SAME_OP(nvgetlocallength)
    OCPAUDIT_SAME_OP(nvlinearsum)
    OCPAUDIT_SAME_OP(nvconst)
    OCPAUDIT_SAME_OP(nvprod)
    OCPAUDIT_SAME_OP(nvdiv)
    OCPAUDIT_SAME_OP(nvscale)
    OCPAUDIT_SAME_OP(nvabs)
    OCPAUDIT_SAME_OP(nvinv)
    OCPAUDIT_SAME_OP(nvaddconst)
    OCPAUDIT_SAME_OP(nvdotprod)
    OCPAUDIT_SAME_OP(nvmaxnorm)
    OCPAUDIT_SAME_OP(nvwrmsnorm)
    OCPAUDIT_SAME_OP(nvwrmsnormmask)
    OCPAUDIT_SAME_OP(nvmin)
    OCPAUDIT_SAME_OP(nvwl2norm)
    OCPAUDIT_SAME_OP(nvl1norm)
    OCPAUDIT_SAME_OP(nvcompare)
    OCPAUDIT_SAME_OP(nvinvtest)
    OCPAUDIT_SAME_OP(nvconstrmask)
    OCPAUDIT_SAME_OP(nvminquotient)
    OCPAUDIT_SAME_OP(nvlinearcombination)
    OCPAUDIT_SAME_OP(nvscaleaddmulti)
    OCPAUDIT_SAME_OP(nvdotprodmulti)
    OCPAUDIT_SAME_OP(nvlinearsumvectorarray)
    OCPAUDIT_SAME_OP(nvscalevectorarray)
    OCPAUDIT_SAME_OP(nvconstvectorarray)
    OCPAUDIT_SAME_OP(nvwrmsnormvectorarray)
    OCPAUDIT_SAME_OP(nvwrmsnormmaskvectorarray)
    OCPAUDIT_SAME_OP(nvscaleaddmultivectorarray)
    OCPAUDIT_SAME_OP(nvlinearcombinationvectorarray)
    OCPAUDIT_SAME_OP(nvdotprodlocal)
    OCPAUDIT_SAME_OP(nvmaxnormlocal)
    OCPAUDIT_SAME_OP(nvminlocal)
    OCPAUDIT_SAME_OP(nvl1normlocal)
    OCPAUDIT_SAME_OP(nvinvtestlocal)
    OCPAUDIT_SAME_OP(nvconstrmasklocal)
    OCPAUDIT_SAME_OP(nvminquotientlocal)
    OCPAUDIT_SAME_OP(nvwsqrsumlocal)
    OCPAUDIT_SAME_OP(nvwsqrsummasklocal)
    OCPAUDIT_SAME_OP(nvdotprodmultilocal)
    OCPAUDIT_SAME_OP(nvdotprodmultiallreduce)
#undef OCPAUDIT_SAME_OP
    // Not provided: printing and XBraid's buffers, which no integrator here uses.
    EXPECT_NE(serial->ops->nvbufsize, nullptr);
    EXPECT_EQ(small->ops->nvbufsize, nullptr);
    N_VDestroy(serial);
    N_VDestroy(small);
}

// Argument patterns of a three-vector operation: (x, y, z) as indices into the set.
constexpr std::array<std::array<int, 3>, 5> xyz_aliasing{{{0, 1, 2}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, {0, 0, 0}}};

TEST_F(small_nvector_test, linear_sum)
{
    for (const double a : coefficients())
        for (const double b : coefficients())
            for (const auto& [x, y, z] : xyz_aliasing)
                expect_same(fmt::format("N_VLinearSum a={} b={} ({},{},{})", a, b, x, y, z), 3, [&](auto& v) {
                    N_VLinearSum(a, v[x], b, v[y], v[z]);
                    return std::vector<double>{};
                });
}

TEST_F(small_nvector_test, element_wise_operations)
{
    for (const auto& [x, y, z] : xyz_aliasing) {
        const std::string args = fmt::format("({},{},{})", x, y, z);
        expect_same("N_VProd " + args, 3, [&](auto& v) { N_VProd(v[x], v[y], v[z]); return std::vector<double>{}; });
        expect_same("N_VDiv " + args, 3, [&](auto& v) { N_VDiv(v[x], v[y], v[z]); return std::vector<double>{}; });
    }
    for (const double c : coefficients())
        for (const int z : {0, 1}) {
            const std::string args = fmt::format("c={} z={}", c, z);
            expect_same("N_VScale " + args, 2, [&](auto& v) { N_VScale(c, v[0], v[z]); return std::vector<double>{}; });
            expect_same("N_VAddConst " + args, 2,
                        [&](auto& v) { N_VAddConst(v[0], c, v[z]); return std::vector<double>{}; });
            expect_same("N_VConst " + args, 2, [&](auto& v) { N_VConst(c, v[z]); return std::vector<double>{}; });
            expect_same("N_VCompare " + args, 2,
                        [&](auto& v) { N_VCompare(std::fabs(c), v[0], v[z]); return std::vector<double>{}; });
        }
    for (const int z : {0, 1}) {
        expect_same("N_VAbs", 2, [&](auto& v) { N_VAbs(v[0], v[z]); return std::vector<double>{}; });
        expect_same("N_VInv", 2, [&](auto& v) { N_VInv(v[0], v[z]); return std::vector<double>{}; });
        expect_same("N_VInvTest", 2, [&](auto& v) { return std::vector<double>{double(N_VInvTest(v[0], v[z]))}; });
        expect_same("N_VInvTestLocal", 2,
                    [&](auto& v) { return std::vector<double>{double(N_VInvTestLocal(v[0], v[z]))}; });
        // without zeros: the other answer
        expect_same(
            "N_VInvTest, no zero", 2, [&](auto& v) { return std::vector<double>{double(N_VInvTest(v[0], v[z]))}; },
            [](int k, sunindextype i) { return 0.5 + k + 0.25 * static_cast<double>(i); });
    }
}

TEST_F(small_nvector_test, reductions)
{
    expect_same("reductions", 3, [](auto& v) {
        return std::vector<double>{N_VDotProd(v[0], v[1]),
                                   N_VDotProd(v[0], v[0]),
                                   N_VMaxNorm(v[0]),
                                   N_VWrmsNorm(v[0], v[1]),
                                   N_VWrmsNormMask(v[0], v[1], v[2]),
                                   N_VMin(v[0]),
                                   N_VWL2Norm(v[0], v[1]),
                                   N_VL1Norm(v[0]),
                                   N_VMinQuotient(v[0], v[1]),
                                   N_VDotProdLocal(v[0], v[1]),
                                   N_VMaxNormLocal(v[0]),
                                   N_VMinLocal(v[0]),
                                   N_VL1NormLocal(v[0]),
                                   N_VMinQuotientLocal(v[0], v[1]),
                                   N_VWSqrSumLocal(v[0], v[1]),
                                   N_VWSqrSumMaskLocal(v[0], v[1], v[2])};
    });
    // every denominator zero: nvector_serial's "no quotient" value
    expect_same(
        "N_VMinQuotient, zero denominators", 2,
        [](auto& v) { return std::vector<double>{N_VMinQuotient(v[0], v[1])}; },
        [](int k, sunindextype i) { return k == 0 ? 1.0 + static_cast<double>(i) : 0.0; });
}

TEST_F(small_nvector_test, constraint_mask)
{
    // c in {0, +-1, +-2} (none, >= 0 / <= 0, > 0 / < 0) against x of either sign or zero
    std::uniform_int_distribution<int> constraint(-2, 2), sign(-1, 1);
    std::mt19937_64 rng(5u);
    expect_same(
        "N_VConstrMask", 3,
        [](auto& v) {
            return std::vector<double>{double(N_VConstrMask(v[0], v[1], v[2])),
                                       double(N_VConstrMaskLocal(v[0], v[1], v[2]))};
        },
        [&](int k, sunindextype) {
            return k == 0 ? static_cast<double>(constraint(rng)) : 0.5 * static_cast<double>(sign(rng));
        });
}

TEST_F(small_nvector_test, linear_combination)
{
    for (int nvec = 1; nvec <= 5; ++nvec)
        for (const double c0 : {1.0, -1.0, 0.0, 0.3})
            // z: a separate vector, X[0], or (from 3 terms) a later term X[2]
            for (const int z : {nvec, 0, 2}) {
                if (z == 2 && nvec < 3) continue;
                std::vector<double> c = coefficients();
                c[0] = c0;
                expect_same(fmt::format("N_VLinearCombination nvec={} c0={} z={}", nvec, c0, z), nvec + 1,
                            [&](auto& v) {
                                std::vector<N_Vector> X(v.begin(), v.begin() + nvec);
                                N_VLinearCombination(nvec, c.data(), X.data(), v[z]);
                                return std::vector<double>{};
                            });
            }
}

TEST_F(small_nvector_test, scale_add_multi_and_dot_prod_multi)
{
    for (int nvec = 1; nvec <= 4; ++nvec)
        for (const int pattern : {0, 1, 2, 3}) {
            // 0: Z separate, 1: Z is the array Y, 2: another array of Y's vectors, 3: x is Y[0], in place
            std::vector<double> a = coefficients();
            expect_same(fmt::format("N_VScaleAddMulti nvec={} pattern={}", nvec, pattern), 2 * nvec + 1,
                        [&](auto& v) {
                            std::vector<N_Vector> Y(v.begin() + 1, v.begin() + 1 + nvec);
                            std::vector<N_Vector> Z(v.begin() + 1 + nvec, v.begin() + 1 + 2 * nvec);
                            std::vector<N_Vector> Y_again = Y;
                            N_Vector x = pattern == 3 ? Y[0] : v[0];
                            N_Vector* z = pattern == 0 ? Z.data() : pattern == 2 ? Y_again.data() : Y.data();
                            N_VScaleAddMulti(nvec, a.data(), x, Y.data(), z);
                            return std::vector<double>{};
                        });
            expect_same(fmt::format("N_VDotProdMulti nvec={}", nvec), nvec + 1, [&](auto& v) {
                std::vector<N_Vector> Y(v.begin() + 1, v.end());
                std::vector<double> dots(static_cast<std::size_t>(nvec)), local(dots.size());
                N_VDotProdMulti(nvec, v[0], Y.data(), dots.data());
                N_VDotProdMultiLocal(nvec, v[0], Y.data(), local.data());
                dots.insert(dots.end(), local.begin(), local.end());
                return dots;
            });
        }
}

TEST_F(small_nvector_test, vector_array_operations)
{
    for (int nvec = 1; nvec <= 3; ++nvec) {
        for (const double a : coefficients())
            for (const double b : coefficients())
                for (const int pattern : {0, 1, 2}) { // Z separate, Z is Y, Z is X
                    expect_same(fmt::format("N_VLinearSumVectorArray nvec={} a={} b={} pattern={}", nvec, a, b, pattern),
                                3 * nvec, [&](auto& v) {
                                    std::vector<N_Vector> X(v.begin(), v.begin() + nvec);
                                    std::vector<N_Vector> Y(v.begin() + nvec, v.begin() + 2 * nvec);
                                    std::vector<N_Vector> Z(v.begin() + 2 * nvec, v.end());
                                    N_Vector* z = pattern == 0 ? Z.data() : pattern == 1 ? Y.data() : X.data();
                                    N_VLinearSumVectorArray(nvec, a, X.data(), b, Y.data(), z);
                                    return std::vector<double>{};
                                });
                }
        for (const bool in_place : {false, true}) {
            std::vector<double> c = coefficients();
            expect_same(fmt::format("N_VScaleVectorArray nvec={} in_place={}", nvec, in_place), 2 * nvec,
                        [&](auto& v) {
                            std::vector<N_Vector> X(v.begin(), v.begin() + nvec);
                            std::vector<N_Vector> Z(v.begin() + nvec, v.end());
                            N_VScaleVectorArray(nvec, c.data(), X.data(), in_place ? X.data() : Z.data());
                            return std::vector<double>{};
                        });
        }
        expect_same(fmt::format("N_VConstVectorArray nvec={}", nvec), nvec, [&](auto& v) {
            N_VConstVectorArray(nvec, -0.375, v.data());
            return std::vector<double>{};
        });
        expect_same(fmt::format("N_VWrmsNorm(Mask)VectorArray nvec={}", nvec), 2 * nvec + 1, [&](auto& v) {
            std::vector<N_Vector> X(v.begin(), v.begin() + nvec);
            std::vector<N_Vector> W(v.begin() + nvec, v.begin() + 2 * nvec);
            std::vector<double> norms(static_cast<std::size_t>(nvec)), masked(norms.size());
            N_VWrmsNormVectorArray(nvec, X.data(), W.data(), norms.data());
            N_VWrmsNormMaskVectorArray(nvec, X.data(), W.data(), v.back(), masked.data());
            norms.insert(norms.end(), masked.begin(), masked.end());
            return norms;
        });
    }
}

TEST_F(small_nvector_test, scale_add_multi_vector_array)
{
    for (int nvec = 1; nvec <= 3; ++nvec)
        for (int nsum = 1; nsum <= 3; ++nsum)
            for (const bool in_place : {false, true}) {
                // X: nvec vectors; Y[j], Z[j]: nvec vectors each, j < nsum
                std::vector<double> a = coefficients();
                expect_same(fmt::format("N_VScaleAddMultiVectorArray nvec={} nsum={} in_place={}", nvec, nsum, in_place),
                            nvec * (1 + 2 * nsum), [&](auto& v) {
                                std::vector<N_Vector> X(v.begin(), v.begin() + nvec);
                                std::vector<std::vector<N_Vector>> ys, zs;
                                for (int j = 0; j < nsum; ++j) {
                                    ys.emplace_back(v.begin() + nvec * (1 + j), v.begin() + nvec * (2 + j));
                                    zs.emplace_back(v.begin() + nvec * (1 + nsum + j),
                                                    v.begin() + nvec * (2 + nsum + j));
                                }
                                std::vector<N_Vector*> Y, Z;
                                for (int j = 0; j < nsum; ++j) {
                                    Y.push_back(ys[j].data());
                                    Z.push_back(zs[j].data());
                                }
                                N_VScaleAddMultiVectorArray(nvec, nsum, a.data(), X.data(), Y.data(),
                                                            in_place ? Y.data() : Z.data());
                                return std::vector<double>{};
                            });
            }
}

TEST_F(small_nvector_test, linear_combination_vector_array)
{
    for (int nvec = 1; nvec <= 3; ++nvec)
        for (int nsum = 1; nsum <= 4; ++nsum)
            for (const double c0 : {1.0, -1.0, 0.3})
                for (const bool z_is_x0 : {false, true}) {
                    std::vector<double> c = coefficients();
                    c[0] = c0;
                    expect_same(
                        fmt::format("N_VLinearCombinationVectorArray nvec={} nsum={} c0={} Z=X[0]:{}", nvec, nsum, c0,
                                    z_is_x0),
                        nvec * (nsum + 1), [&](auto& v) {
                            std::vector<std::vector<N_Vector>> xs;
                            for (int i = 0; i < nsum; ++i)
                                xs.emplace_back(v.begin() + nvec * i, v.begin() + nvec * (i + 1));
                            std::vector<N_Vector> Z(v.begin() + nvec * nsum, v.end());
                            std::vector<N_Vector*> X;
                            for (auto& x : xs) X.push_back(x.data());
                            N_VLinearCombinationVectorArray(nvec, nsum, c.data(), X.data(), z_is_x0 ? X[0] : Z.data());
                            return std::vector<double>{};
                        });
                }
}

// ---- the integrators on either vector ------------------------------------------

using propagation_param = std::tuple<integrator_kind, bool>;
class same_propagation : public ::testing::TestWithParam<propagation_param> {};

integration_result propagate_with(nvector_kind vectors, const integrator_settings& s, const rhs_function& rhs,
                                  std::span<const double> y0, std::span<const double> times)
{
    if (s.kind == integrator_kind::arkode_erk8) return detail::arkode_integrator(s, vectors).integrate(rhs, y0, times);
    return detail::cvode_integrator(s, vectors).integrate(rhs, y0, times);
}

void expect_bitwise_equal(const integration_result& serial, const integration_result& small, const char* what)
{
    ASSERT_TRUE(serial.success) << what << ": " << serial.message;
    ASSERT_TRUE(small.success) << what << ": " << small.message;
    EXPECT_EQ(serial.stats.steps, small.stats.steps) << what;
    EXPECT_EQ(serial.stats.rhs_calls, small.stats.rhs_calls) << what;
    ASSERT_EQ(serial.y.rows(), small.y.rows());
    ASSERT_EQ(serial.y.cols(), small.y.cols());
    for (Eigen::Index i = 0; i < serial.y.rows(); ++i)
        for (Eigen::Index j = 0; j < serial.y.cols(); ++j)
            ASSERT_EQ(bits(serial.y(i, j)), bits(small.y(i, j)))
                << what << ": row " << i << ", component " << j << ": " << serial.y(i, j) << " against "
                << small.y(i, j);
}

// The flyby's states and costates together (8 components), and its states
// (4 components) under the steering law's interpolated control as the audit
// propagates them, at the audit's tolerances.
TEST_P(same_propagation, flyby_states_and_step_counts_are_bitwise_those_of_nvector_serial)
{
    const auto [kind, node_to_node] = GetParam();
    const sail2d_polar m(0.17, 1.0);
    const phase ph = ocpaudit::testing::make_sail_flyby_phase(m, 16);
    integrator_settings s;
    s.kind = kind;
    s.node_to_node = node_to_node;
    const std::span<const double> times(ph.time.data(), static_cast<std::size_t>(ph.time.size()));

    const rhs_function full = [&m](double, std::span<const double> y, std::span<double> dydt) {
        std::array<double, 1> u{};
        m.optimal_control(y.first(4), y.subspan(4, 4), u);
        m.dynamics(y.first(4), u, dydt.first(4));
        m.costate_dynamics(y.first(4), u, y.subspan(4, 4), dydt.subspan(4, 4));
    };
    expect_bitwise_equal(propagate_with(nvector_kind::serial, s, full, ocpaudit::testing::flyby_start, times),
                         propagate_with(nvector_kind::small, s, full, ocpaudit::testing::flyby_start, times),
                         "states and costates");

    const auto law = make_control_interpolant(interpolant_kind::steering, ph, m);
    const rhs_function steered = [&](double t, std::span<const double> y, std::span<double> dydt) {
        std::array<double, 1> u{};
        law->evaluate(t, y, u);
        m.dynamics(y, u, dydt);
    };
    const std::array<double, 4> x0{ph.states(0, 0), ph.states(0, 1), ph.states(0, 2), ph.states(0, 3)};
    expect_bitwise_equal(propagate_with(nvector_kind::serial, s, steered, x0, times),
                         propagate_with(nvector_kind::small, s, steered, x0, times), "states, steering law");
}

INSTANTIATE_TEST_SUITE_P(sundials, same_propagation,
                         ::testing::Combine(::testing::Values(integrator_kind::cvode_bdf, integrator_kind::cvode_adams,
                                                              integrator_kind::arkode_erk8),
                                            ::testing::Bool()),
                         [](const auto& info) {
                             std::string name = to_string(std::get<0>(info.param));
                             for (char& ch : name)
                                 if (ch == '-') ch = '_';
                             return name + (std::get<1>(info.param) ? "_node_to_node" : "_dense_output");
                         });

} // namespace
