// sail2d-rate (Stevens 2002, III.E: the sail angle a state, its rate the control).
// The conformance suite (tests/models) covers the derivatives, the geometry and the
// Kepler invariants; here what is particular to the model:
//  - with alpha held (alpha_dot = 0) the r, theta, u, v derivatives and costate
//    rates are sail2d-polar's with that alpha, and lambda_alpha' = -dH/dalpha of
//    sail2d-polar (H = H_polar(x, alpha) + lambda_alpha alpha_dot);
//  - H is affine in alpha_dot, so its minimum over [-max, max] is the bound
//    opposite the sign of lambda_alpha: the law against a grid at states and
//    costates away from the switching surface lambda_alpha = 0;
//  - on the switching surface (a singular arc) the law returns 0, relative to the
//    costates' scale, so a rescaled costate gives the same control.

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/core/sail2d_rate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

namespace {

using namespace ocpaudit;

constexpr double beta = 0.17, mu = 1.0, rate_max = 0.8;

struct sample {
    std::array<double, 5> x, lambda;
};

// States in the model's typical box, costates of the thesis's size (|lambda| <= 15).
std::vector<sample> samples(const sail2d_rate& m, unsigned seed, int n)
{
    std::array<double, 5> lo{}, hi{};
    m.typical_states(lo, hi);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<sample> out;
    for (int s = 0; s < n; ++s) {
        sample p{};
        for (std::size_t j = 0; j < 5; ++j) p.x[j] = lo[j] + (hi[j] - lo[j]) * unit(rng);
        for (std::size_t j = 0; j < 5; ++j) p.lambda[j] = 15.0 * (2.0 * unit(rng) - 1.0);
        out.push_back(p);
    }
    return out;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

TEST(sail2d_rate, with_alpha_held_its_planar_part_is_sail2d_polar_at_that_alpha)
{
    const sail2d_rate m(beta, mu, rate_max);
    const sail2d_polar polar(beta, mu);
    for (const auto& p : samples(m, 1, 200)) {
        const std::array<double, 4> x4{p.x[0], p.x[1], p.x[2], p.x[3]}, l4{p.lambda[0], p.lambda[1], p.lambda[2], p.lambda[3]};
        const std::array<double, 1> alpha{p.x[4]};
        std::array<double, 4> f4{}, dl4{};
        polar.dynamics(x4, alpha, f4);
        polar.costate_dynamics(x4, alpha, l4, dl4);
        std::array<double, 1> dh_dalpha{};
        polar.hamiltonian_gradient_u(x4, alpha, l4, dh_dalpha);
        for (const double rate : {0.0, rate_max, -0.3}) {
            const std::array<double, 1> u{rate};
            std::array<double, 5> f{}, dl{};
            m.dynamics(p.x, u, f);
            m.costate_dynamics(p.x, u, p.lambda, dl);
            // NOTE: the same arithmetic as sail2d-polar's; 1e-15 relative allows a
            // reordering of it, and any wrong thrust term is O(beta) = 0.17.
            for (std::size_t i = 0; i < 4; ++i) {
                EXPECT_LE(rel(f[i], f4[i]), 1e-15) << m.state_names()[i] << "' with alpha_dot = " << rate;
                EXPECT_LE(rel(dl[i], dl4[i]), 1e-15) << m.costate_names()[i] << "' with alpha_dot = " << rate;
            }
            EXPECT_EQ(f[4], rate) << "alpha' = alpha_dot";
            EXPECT_LE(rel(dl[4], -dh_dalpha[0]), 1e-15) << "lambda_alpha' = -dH/dalpha of sail2d-polar";
            // H = H_polar + lambda_alpha alpha_dot.
            EXPECT_LE(rel(m.hamiltonian(p.x, u, p.lambda, 1.0),
                          polar.hamiltonian(x4, alpha, l4, 1.0) + p.lambda[4] * rate),
                      1e-14);
        }
    }
}

TEST(sail2d_rate, steering_law_minimises_h_over_a_grid_of_rates_away_from_the_switching_surface)
{
    const sail2d_rate m(beta, mu, rate_max);
    constexpr int grid = 401;
    int judged = 0;
    for (auto p : samples(m, 2, 300)) {
        // NOTE: away from the switching surface: |lambda_alpha| >= 1e-3, nine orders
        // above the singular-arc tolerance (1e-12 of |lambda| <= 15).
        if (std::abs(p.lambda[4]) < 1e-3) continue;
        ++judged;
        std::array<double, 1> law{};
        m.optimal_control(p.x, p.lambda, law);
        EXPECT_EQ(law[0], p.lambda[4] > 0.0 ? -rate_max : rate_max) << "bang-bang: alpha_dot = -max sign(lambda_alpha)";
        const double h_law = m.hamiltonian(p.x, law, p.lambda, 1.0);
        double best = std::numeric_limits<double>::infinity(), scale = 0.0;
        for (int g = 0; g < grid; ++g) {
            const std::array<double, 1> u{-rate_max + 2.0 * rate_max * g / (grid - 1)};
            const double h = m.hamiltonian(p.x, u, p.lambda, 1.0);
            best = std::min(best, h);
            scale = std::max(scale, std::abs(h));
        }
        // NOTE: H is affine in alpha_dot and the grid holds both bounds, so the
        // grid cannot beat the law by more than rounding.
        EXPECT_LE(h_law, best + 1e-13 * std::max(1.0, scale));
        // The other bound is worse by 2 max |lambda_alpha| (>= 1.6e-3): the law is not
        // a tie the grid happens to share.
        const std::array<double, 1> other{-law[0]};
        EXPECT_NEAR(m.hamiltonian(p.x, other, p.lambda, 1.0) - h_law, 2.0 * rate_max * std::abs(p.lambda[4]),
                    1e-12 * std::max(1.0, scale));
    }
    EXPECT_GT(judged, 250);
}

TEST(sail2d_rate, on_the_switching_surface_the_law_returns_zero_whatever_the_costate_scale)
{
    const sail2d_rate m(beta, mu, rate_max);
    std::array<double, 5> x{1.0, 0.3, 0.05, 1.0, 0.4};
    std::array<double, 1> u{};
    for (const double scale : {1e-6, 1.0, 1e6}) {
        std::array<double, 5> lambda{-2.0 * scale, 0.5 * scale, -3.0 * scale, 1.5 * scale, 0.0};
        m.optimal_control(x, lambda, u);
        EXPECT_EQ(u[0], 0.0) << "lambda_alpha = 0: a singular arc, scale " << scale;
        // Within the tolerance (relative to max |lambda_i| = 3 scale): still singular.
        lambda[4] = 0.5 * sail2d_rate::singular_arc_tolerance * 3.0 * scale;
        m.optimal_control(x, lambda, u);
        EXPECT_EQ(u[0], 0.0) << "scale " << scale;
        // Above it: a bang, of the sign opposite lambda_alpha's.
        lambda[4] = 2.0 * sail2d_rate::singular_arc_tolerance * 3.0 * scale;
        m.optimal_control(x, lambda, u);
        EXPECT_EQ(u[0], -rate_max) << "scale " << scale;
        lambda[4] = -lambda[4];
        m.optimal_control(x, lambda, u);
        EXPECT_EQ(u[0], rate_max) << "scale " << scale;
    }
    // d2H/du2 = 0 and dH/du = lambda_alpha everywhere.
    std::array<double, 5> lambda{1.0, 2.0, 3.0, 4.0, -0.7};
    std::array<double, 1> g{}, h{1.0};
    u[0] = 0.3;
    m.hamiltonian_gradient_u(x, u, lambda, g);
    m.hamiltonian_hessian_u(x, u, lambda, h);
    EXPECT_EQ(g[0], -0.7);
    EXPECT_EQ(h[0], 0.0);
    EXPECT_TRUE(m.capabilities().control_enters_linearly);
}

TEST(sail2d_rate, control_distance_is_the_difference_of_rates_and_the_bound_must_be_positive)
{
    const sail2d_rate m(beta, mu, rate_max);
    const std::array<double, 5> x{1.0, 0.0, 0.0, 1.0, 0.0};
    const std::array<double, 1> a{0.8}, b{-0.8};
    EXPECT_DOUBLE_EQ(m.control_distance(x, a, b), 1.6) << "a rate is not periodic: no wrap";
    EXPECT_THROW(sail2d_rate(beta, mu, 0.0), input_error);
    EXPECT_THROW(make_model("sail2d-rate", {{"beta", beta}, {"mu", mu}, {"alpha_dot_max", -1.0}}), input_error);
    EXPECT_THROW(make_model("sail2d-rate", {{"beta", beta}, {"mu", mu}}), input_error) << "alpha_dot_max is required";
}

TEST(sail2d_rate, from_cartesian_takes_alpha_from_the_reference)
{
    const sail2d_rate m(beta, mu, rate_max);
    const std::array<double, 5> x{1.3, 2.0, 0.1, 0.9, -0.6};
    const std::array<double, 5> reference{1.0, 2.0, 0.0, 1.0, 1.1};
    std::array<double, 5> back{};
    m.from_cartesian(m.to_cartesian(x), reference, back);
    for (std::size_t j = 0; j < 4; ++j) EXPECT_NEAR(back[j], x[j], 1e-14) << m.state_names()[j];
    EXPECT_EQ(back[4], 1.1) << "the position and velocity do not fix the sail angle";
}

} // namespace
