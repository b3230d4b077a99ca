// The optimizer's steering-law derivatives (producers/optimizer, control_jacobians.hpp)
// against oracles that do not share their algebra: central differences of the model's
// own steering law (sail2d-polar, Stevens 2002 ch. III eq. 3) and its closed-form slope
// through edge-on; the bang-bang law of sail2d-rate (thesis III.E), constant on each side
// of its switching surface; and the registry's lookup by model id.

#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/core/sail2d_rate.hpp"
#include "ocpaudit/optimizer/control_jacobians.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace {

using ocpaudit::sail2d_polar;
using ocpaudit::optimizer::find_control_jacobian;
using ocpaudit::optimizer::optimal_control_jacobian;

constexpr double half_pi = 1.57079632679489661923;
constexpr double beta = 0.17; // thesis value for the Earth-Mars case
constexpr double mu = 1.0;    // canonical units
constexpr int samples = 200;

struct sample {
    std::array<double, 4> x;
    std::array<double, 4> lambda;
};

/// States in a heliocentric band r in [0.5, 2] AU with sub-escape speeds,
/// costates of the magnitude the thesis solutions show (|lambda| <= 15).
std::vector<sample> random_samples(unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> r(0.5, 2.0), th(0.0, 6.283), vr(-0.3, 0.3), vt(0.5, 1.5),
        lam(-15.0, 15.0), alpha(-half_pi, half_pi);
    std::vector<sample> out;
    // NOTE: a control drawn and unused, so the samples are those the test had in core.
    for (int i = 0; i < samples; ++i) {
        out.push_back({{r(rng), th(rng), vr(rng), vt(rng)}, {lam(rng), lam(rng), lam(rng), lam(rng)}});
        (void)alpha(rng);
    }
    return out;
}

/// The steering law's angle difference taken modulo pi (alpha and alpha + pi are one
/// sail), so a difference across edge-on is the short way round.
double law_difference(double a, double b) { return std::remainder(a - b, 2.0 * half_pi); }

} // namespace

TEST(control_jacobians, sail2d_polar_is_registered_and_an_unknown_model_is_not)
{
    EXPECT_NE(find_control_jacobian(sail2d_polar::model_id), nullptr);
    EXPECT_EQ(find_control_jacobian("no-such-model"), nullptr);
}

TEST(control_jacobians, sail2d_polar_matches_central_differences)
{
    const sail2d_polar m(beta, mu);
    // NOTE: the law is homogeneous of degree 0 in (lambda_u, lambda_v), smooth away from
    // their null, with curvature ~ 1 / |lambda|^2. A relative step 1e-5 of |lambda|
    // (~cbrt(eps)) leaves a truncation error ~1e-10 relative; 1e-7 of the slope scale
    // 1 / |lambda| is a thousand times that.
    constexpr double relative_step = 1e-5, tolerance = 1e-7;
    int checked = 0;
    for (const sample& s : random_samples(6)) {
        std::array<double, 4> du_dx{}, du_dl{};
        ASSERT_TRUE(optimal_control_jacobian(m, s.x, s.lambda, du_dx, du_dl));
        for (const double v : du_dx) EXPECT_EQ(v, 0.0);
        const double size = std::hypot(s.lambda[2], s.lambda[3]), h = relative_step * size;
        for (int j = 0; j < 4; ++j) {
            auto lp = s.lambda, lm = s.lambda;
            lp[j] += h;
            lm[j] -= h;
            std::array<double, 1> up{}, um{};
            m.optimal_control(s.x, lp, up);
            m.optimal_control(s.x, lm, um);
            EXPECT_NEAR(du_dl[j], law_difference(up[0], um[0]) / (2.0 * h), tolerance / size)
                << "component " << j << " at lambda_u = " << s.lambda[2] << ", lambda_v = " << s.lambda[3];
        }
        ++checked;
    }
    EXPECT_EQ(checked, samples);
}

TEST(control_jacobians, sail2d_polar_through_edge_on)
{
    // lambda_v = 0 with lambda_u > 0: edge-on. Near it 2 lv T^2 + 3 lu T - lv = 0 gives
    // cot(alpha) = -2 lv / (3 lu) + O(lv^3), so alpha passes pi/2 at d alpha / d lv =
    // 2 / (3 lu) exactly, and does not depend on lambda_u there.
    const sail2d_polar m(beta, mu);
    const std::array<double, 4> x{1.2, 0.3, 0.01, 0.9};
    for (const double lu : {0.05, 1.0, 7.0}) {
        std::array<double, 4> du_dx{}, du_dl{};
        ASSERT_TRUE(optimal_control_jacobian(m, x, std::array<double, 4>{3.0, -1.0, lu, 0.0}, du_dx, du_dl));
        EXPECT_NEAR(du_dl[3], 2.0 / (3.0 * lu), 1e-15 / lu);
        EXPECT_NEAR(du_dl[2], 0.0, 1e-15 / lu);
    }
    std::array<double, 4> du_dx{}, du_dl{};
    EXPECT_FALSE(optimal_control_jacobian(m, x, std::array<double, 4>{3.0, -1.0, 0.0, 0.0}, du_dx, du_dl))
        << "no derivative at the primer's null";
}

TEST(control_jacobians, sail2d_rate_is_zero_off_the_switching_surface_and_undefined_on_it)
{
    // alpha_dot* = -alpha_dot_max sign(lambda_alpha): the law does not move under any
    // perturbation that keeps the sign of lambda_alpha, so its derivative is exactly 0
    // there; the central differences of the model's own law say the same.
    using ocpaudit::sail2d_rate;
    const sail2d_rate m(beta, mu, 1.0);
    EXPECT_NE(find_control_jacobian(sail2d_rate::model_id), nullptr);
    const std::array<double, 5> x{1.2, 0.3, 0.01, 0.9, 0.4};
    for (const double la : {-2.0, -1e-6, 1e-6, 3.0}) {
        const std::array<double, 5> lambda{3.0, -1.0, 0.5, -7.0, la};
        std::array<double, 5> du_dx{}, du_dl{};
        du_dx.fill(1.0);
        du_dl.fill(1.0);
        ASSERT_TRUE(optimal_control_jacobian(m, x, lambda, du_dx, du_dl)) << "lambda_alpha = " << la;
        for (int j = 0; j < 5; ++j) {
            EXPECT_EQ(du_dx[j], 0.0);
            EXPECT_EQ(du_dl[j], 0.0);
            const double h = 1e-3 * std::abs(la);
            auto lp = lambda, lm = lambda;
            lp[j] += h;
            lm[j] -= h;
            std::array<double, 1> up{}, um{};
            m.optimal_control(x, lp, up);
            m.optimal_control(x, lm, um);
            EXPECT_EQ(up[0], um[0]) << "component " << j;
        }
    }
    std::array<double, 5> du_dx{}, du_dl{};
    EXPECT_FALSE(optimal_control_jacobian(m, x, std::array<double, 5>{3.0, -1.0, 0.5, -7.0, 0.0}, du_dx, du_dl))
        << "no derivative on the switching surface (a switch or a singular arc)";
}
