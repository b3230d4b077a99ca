// The planar sail model (Stevens 2002, ch. III, eq. 2-3) against oracles that
// do not share its algebra: central finite differences of H for dH/dalpha,
// d2H/dalpha2 and the costate equations lambda' = -dH/dx, brute-force
// minimisation of H over alpha for the steering law, and Kepler for beta = 0.

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/core/validate_solution.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {

using ocpaudit::sail2d_polar;

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double half_pi = 1.57079632679489661923;
constexpr double beta = 0.17; // thesis value for the Earth-Mars case
constexpr double mu = 1.0;    // canonical units
constexpr int samples = 200;

struct sample {
    std::array<double, 4> x;
    std::array<double, 4> lambda;
    double alpha;
};

/// States in a heliocentric band r in [0.5, 2] AU with sub-escape speeds,
/// costates of the magnitude the thesis solutions show (|lambda| <= 15).
std::vector<sample> random_samples(unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> r(0.5, 2.0), th(0.0, 6.283), vr(-0.3, 0.3), vt(0.5, 1.5),
        lam(-15.0, 15.0), alpha(-half_pi, half_pi);
    std::vector<sample> out;
    for (int i = 0; i < samples; ++i)
        out.push_back({{r(rng), th(rng), vr(rng), vt(rng)}, {lam(rng), lam(rng), lam(rng), lam(rng)}, alpha(rng)});
    return out;
}

double hamiltonian(const sail2d_polar& m, const std::array<double, 4>& x, double alpha,
                   const std::array<double, 4>& lambda)
{
    const std::array<double, 1> u{alpha};
    return m.hamiltonian(x, u, lambda, 1.0);
}

/// Scale of the alpha-dependent part of H: beta mu / r^2 (|lambda_u| + |lambda_v|).
/// With g(alpha) = lu cos^3 + lv cos^2 sin = (lu (3c + cos 3a) + lv (s + sin 3a)) / 4,
/// the k-th alpha-derivative of H is bounded by (3 + 3^k) / 4 times it.
double sail_scale(const sample& s) { return beta * mu / (s.x[0] * s.x[0]) * (std::abs(s.lambda[2]) + std::abs(s.lambda[3])); }

TEST(sail2d_polar, gradient_u_matches_central_difference_of_h)
{
    const sail2d_polar m(beta, mu);
    // NOTE: h = 1e-5 ~ cbrt(eps) balances truncation h^2/6 |H'''| against
    // rounding eps |H| / h; the tolerance is 10 times that bound.
    constexpr double h = 1e-5;
    for (const sample& s : random_samples(1)) {
        const std::array<double, 1> u{s.alpha};
        std::array<double, 1> grad{};
        m.hamiltonian_gradient_u(s.x, u, s.lambda, grad);
        const double fd = (hamiltonian(m, s.x, s.alpha + h, s.lambda) - hamiltonian(m, s.x, s.alpha - h, s.lambda)) / (2 * h);
        const double H = std::abs(hamiltonian(m, s.x, s.alpha, s.lambda)) + 1.0;
        const double tol = 10.0 * (h * h / 6.0 * 7.5 * sail_scale(s) + 4.0 * eps * H / h);
        EXPECT_NEAR(grad[0], fd, tol) << "alpha = " << s.alpha;
    }
}

TEST(sail2d_polar, hessian_u_matches_second_central_difference_of_h)
{
    const sail2d_polar m(beta, mu);
    // NOTE: h = 2e-4 ~ (eps |H| / S)^(1/4) balances truncation h^2/12 |H''''|
    // against rounding 4 eps |H| / h^2; the tolerance is 10 times that bound.
    constexpr double h = 2e-4;
    for (const sample& s : random_samples(2)) {
        const std::array<double, 1> u{s.alpha};
        std::array<double, 1> hess{};
        m.hamiltonian_hessian_u(s.x, u, s.lambda, hess);
        const double h0 = hamiltonian(m, s.x, s.alpha, s.lambda);
        const double fd = (hamiltonian(m, s.x, s.alpha + h, s.lambda) - 2.0 * h0 + hamiltonian(m, s.x, s.alpha - h, s.lambda)) / (h * h);
        const double tol = 10.0 * (h * h / 12.0 * 21.0 * sail_scale(s) + 8.0 * eps * (std::abs(h0) + 1.0) / (h * h));
        EXPECT_NEAR(hess[0], fd, tol) << "alpha = " << s.alpha;
    }
}

TEST(sail2d_polar, costate_dynamics_are_minus_dh_dx)
{
    const sail2d_polar m(beta, mu);
    // NOTE: h = 1e-6 per component. On r >= 0.5 the third x-derivatives of H
    // stay below ~1e4 (the worst term is 24 mu lambda_u / r^5), so truncation is
    // below 1e4 h^2 / 6 ~ 2e-9, and rounding below 4 eps |H| / h ~ 1e-8 for |H| <= 20.
    constexpr double h = 1e-6;
    constexpr double tol = 1e-7;
    for (const sample& s : random_samples(3)) {
        const std::array<double, 1> u{s.alpha};
        std::array<double, 4> dlambda{};
        m.costate_dynamics(s.x, u, s.lambda, dlambda);
        for (int j = 0; j < 4; ++j) {
            auto xp = s.x, xm = s.x;
            xp[j] += h;
            xm[j] -= h;
            const double fd = (hamiltonian(m, xp, s.alpha, s.lambda) - hamiltonian(m, xm, s.alpha, s.lambda)) / (xp[j] - xm[j]);
            EXPECT_NEAR(dlambda[j], -fd, tol) << "component " << j << " at r = " << s.x[0];
        }
    }
}

TEST(sail2d_polar, steering_law_minimises_h_over_a_fine_grid)
{
    const sail2d_polar m(beta, mu);
    constexpr int grid = 200001;
    constexpr double spacing = 2 * half_pi / (grid - 1);
    // NOTE: H at the law's angle may exceed the exact minimum only by rounding
    // of H itself: a few ulps of the largest term of lambda . f.
    constexpr double rounding_ulps = 16.0;
    // NOTE: a minimum counts as unique when every grid angle farther than
    // 0.01 rad from the argmin has H above it by 1e-6 of the sail scale; near a
    // minimum of curvature ~ S that margin is crossed at ~1.4e-3 rad.
    constexpr double unique_radius = 0.01, unique_margin = 1e-6;
    int unique_checked = 0;
    for (const sample& s : random_samples(4)) {
        std::array<double, 1> u{};
        m.optimal_control(s.x, s.lambda, u);
        ASSERT_GE(u[0], -half_pi);
        ASSERT_LE(u[0], half_pi);
        const double h_law = hamiltonian(m, s.x, u[0], s.lambda);
        double h_min = std::numeric_limits<double>::infinity(), a_min = 0.0;
        std::vector<double> hs(grid);
        for (int i = 0; i < grid; ++i) {
            const double a = -half_pi + i * spacing;
            hs[i] = hamiltonian(m, s.x, a, s.lambda);
            if (hs[i] < h_min) {
                h_min = hs[i];
                a_min = a;
            }
        }
        const double scale = std::abs(s.lambda[0] * s.x[2]) + std::abs(s.lambda[1] * s.x[3] / s.x[0])
                             + std::abs(s.lambda[2]) * (s.x[3] * s.x[3] / s.x[0] + mu / (s.x[0] * s.x[0]))
                             + std::abs(s.lambda[3] * s.x[2] * s.x[3] / s.x[0]) + sail_scale(s);
        EXPECT_LE(h_law, h_min + rounding_ulps * eps * scale) << "law alpha = " << u[0] << ", grid alpha = " << a_min;
        double h_far = std::numeric_limits<double>::infinity();
        for (int i = 0; i < grid; ++i)
            if (std::abs(-half_pi + i * spacing - a_min) > unique_radius) h_far = std::min(h_far, hs[i]);
        if (h_far > h_min + unique_margin * sail_scale(s)) {
            ++unique_checked;
            EXPECT_LE(std::abs(u[0] - a_min), spacing) << "law alpha = " << u[0] << ", grid alpha = " << a_min;
        }
    }
    EXPECT_GT(unique_checked, samples / 2) << "too few samples with a unique minimum to check the angle";
}

/// The law's angle by brute force over its candidates: g = lu c^3 + lv c^2 s
/// evaluated (in trigonometric form) at both stationary points and the less one
/// kept when negative, -pi/2 (edge-on) otherwise. The roots are the law's own
/// product form (the textbook formula cancels to 0 when |lv| << |lu|): what is
/// compared is the choice between them.
double law_by_both_roots(double lu, double lv)
{
    auto g = [&](double a) { return lu * std::pow(std::cos(a), 3) + lv * std::pow(std::cos(a), 2) * std::sin(a); };
    std::vector<double> candidates{0.0};
    if (lv != 0.0) {
        const double disc = std::sqrt(9.0 * lu * lu + 8.0 * lv * lv);
        const double q = -0.5 * (3.0 * lu + std::copysign(disc, lu == 0.0 ? 1.0 : lu));
        candidates = {std::atan(q / (2.0 * lv)), std::atan(-lv / q)};
    }
    double best = -half_pi, best_g = 0.0;
    for (const double a : candidates)
        if (g(a) < best_g) {
            best_g = g(a);
            best = a;
        }
    return best;
}

TEST(sail2d_polar, steering_law_takes_the_root_where_g_is_least)
{
    // The law picks g's minimum among the two roots by the sign of lambda_u,
    // without evaluating g at both; the oracle evaluates both. Same roots, so
    // the same angle bit for bit.
    const sail2d_polar m(beta, mu);
    const std::array<double, 4> x{1.0, 0.0, 0.0, 1.0};
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> lam(-15.0, 15.0), exponent(-12.0, 12.0);
    for (int i = 0; i < 20000; ++i) {
        // half the draws of a wide dynamic range: |lu| / |lv| from 1e-12 to 1e12
        double lu = lam(rng), lv = lam(rng);
        if (i % 2 == 1) lv = std::copysign(std::pow(10.0, exponent(rng)), lv) * std::abs(lu);
        if (i % 97 == 0) lu = i % 194 == 0 ? 0.0 : -0.0;
        std::array<double, 1> u{};
        m.optimal_control(x, std::array<double, 4>{0.3, 0.2, lu, lv}, u);
        const double expected = law_by_both_roots(lu, lv);
        ASSERT_EQ(u[0], expected) << "lambda_u = " << lu << ", lambda_v = " << lv;
    }
    // Non-finite costates are edge-on, not NaN.
    for (const auto& [lu, lv] : std::vector<std::array<double, 2>>{{std::nan(""), 1.0}, {1.0, std::nan("")}}) {
        std::array<double, 1> u{};
        m.optimal_control(x, std::array<double, 4>{0.0, 0.0, lu, lv}, u);
        EXPECT_EQ(u[0], -half_pi) << "lambda_u = " << lu << ", lambda_v = " << lv;
    }
}

TEST(sail2d_polar, steering_law_handles_zero_lambda_v)
{
    // lambda_v = 0: H's sail part is beta mu lambda_u cos^3(alpha) / r^2, least at
    // alpha = 0 when lambda_u < 0 and at the edge-on bounds (H part = 0) otherwise.
    const sail2d_polar m(beta, mu);
    const std::array<double, 4> x{1.0, 0.0, 0.0, 1.0};
    std::array<double, 1> u{};
    m.optimal_control(x, std::array<double, 4>{0.0, 0.0, -2.0, 0.0}, u);
    EXPECT_EQ(u[0], 0.0);
    m.optimal_control(x, std::array<double, 4>{0.0, 0.0, 2.0, 0.0}, u);
    EXPECT_EQ(std::abs(u[0]), half_pi);
}

TEST(sail2d_polar, zero_beta_is_kepler)
{
    const sail2d_polar m(0.0, mu);
    for (const sample& s : random_samples(5)) {
        const std::array<double, 1> u{s.alpha};
        std::array<double, 4> f{};
        m.dynamics(s.x, u, f);
        const double r = s.x[0], vr = s.x[2], vt = s.x[3];
        // Polar Kepler: r' = u, theta' = v/r, u' = v^2/r - mu/r^2, v' = -u v / r.
        EXPECT_DOUBLE_EQ(f[0], vr);
        EXPECT_DOUBLE_EQ(f[1], vt / r);
        EXPECT_NEAR(f[2], vt * vt / r - mu / (r * r), 4 * eps * (vt * vt / r + mu / (r * r)));
        EXPECT_NEAR(f[3], -vr * vt / r, 4 * eps * std::abs(vr * vt / r));
        std::array<double, 1> grad{};
        m.hamiltonian_gradient_u(s.x, u, s.lambda, grad);
        EXPECT_EQ(grad[0], 0.0) << "H does not depend on alpha without a sail";
    }
}

TEST(sail2d_polar_domain, a_state_at_the_origin_is_an_input_error)
{
    // r = 0: gravity and the sail's beta mu / r^2 are infinite there and theta is
    // undefined; a file that puts a node there is refused, never audited into NaNs.
    const ocpaudit::sail2d_polar m(0.17, 1.0);
    ocpaudit::phase ph;
    ph.time = Eigen::Vector3d(0.0, 0.5, 1.0);
    ph.states = Eigen::MatrixXd::Zero(3, 4);
    ph.states.col(0).setConstant(1.0);
    ph.states.col(3).setConstant(1.0);
    ph.controls = Eigen::MatrixXd::Zero(3, 1);
    EXPECT_NO_THROW(ocpaudit::validate_phase(ph, m, "sol.h5: /phases/0"));
    ph.states(2, 0) = 0.0;
    try {
        ocpaudit::validate_phase(ph, m, "sol.h5: /phases/0");
        FAIL() << "a state at the origin was accepted";
    } catch (const ocpaudit::input_error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("/states[2]: found r = 0, expected r > 0"), std::string::npos) << message;
    }
}

} // namespace
