// Extremal propagation of the generator (producers/generator/src/extremal.cpp).
//
// Oracles: the Kepler problem (beta = 0) keeps a circular orbit circular with
// period 2 pi in canonical units; the Hamiltonian of an autonomous problem is
// constant along an extremal; a free fall from rest reaches r = 0 in finite time.

#include "ocpaudit/generator/extremal.hpp"
#include "ocpaudit/generator/transfer_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gen = ocpaudit::generator;
using ocpaudit::sail2d_polar;

namespace {

/// Global error allowed after one orbit at the 1e-13 step tolerance (~600 steps).
constexpr double one_orbit_tolerance = 1e-11;
/// H drift allowed over 3 TU: a few hundred RKF78 steps at 1e-13 each.
constexpr double hamiltonian_drift_tolerance = 1e-12;

/// The converged flyby z (printed by ocpaudit_generate earth-mars-flyby, 13 digits).
constexpr gen::shooting_unknowns flyby_z{-7.827863296141, -1.363366409750, -13.251092717207, 2.849379217582};

} // namespace

TEST(extremal, kepler_circular_orbit_closes_after_two_pi)
{
    const sail2d_polar kepler(0.0, 1.0);
    const gen::extremal_state y0{1.0, 0.0, 0.0, 1.0, -1.0, 0.0, -0.5, -2.0};
    const double period = 2.0 * std::numbers::pi;
    const std::array<double, 2> times{0.0, period};
    const auto p = gen::propagate_extremal(kepler, y0, times);
    ASSERT_TRUE(p.ok) << p.failure;
    const auto& y = p.samples.back();
    EXPECT_NEAR(y[0], 1.0, one_orbit_tolerance) << "circular orbit: r stays 1";
    EXPECT_NEAR(y[1], period, one_orbit_tolerance) << "theta' = v / r = 1";
    EXPECT_NEAR(y[2], 0.0, one_orbit_tolerance);
    EXPECT_NEAR(y[3], 1.0, one_orbit_tolerance) << "circular speed 1/sqrt(r)";
}

TEST(extremal, hamiltonian_is_constant_along_an_extremal)
{
    const sail2d_polar model(0.17, 1.0);
    const auto& problem = gen::find_transfer_problem("earth-mars-rendezvous");
    // Any costates give an extremal; these are not a solution of anything.
    const gen::extremal_state y0 = gen::initial_extremal_state(problem, {-3.0, 2.0, -5.0, 3.0});
    std::vector<double> times;
    for (int i = 0; i <= 30; ++i) times.push_back(0.1 * i);
    const auto p = gen::propagate_extremal(model, y0, times);
    ASSERT_TRUE(p.ok) << p.failure;
    const double h0 = gen::minimum_time_hamiltonian(model, y0);
    for (std::size_t i = 0; i < times.size(); ++i)
        EXPECT_NEAR(gen::minimum_time_hamiltonian(model, p.samples[i]), h0, hamiltonian_drift_tolerance)
            << "autonomous problem: dH/dt = 0, at t = " << times[i];
}

TEST(extremal, final_state_does_not_depend_on_the_requested_times)
{
    // Regression: at the flyby's tf lambda_u = lambda_v = 0 and the RK stages on
    // tf used to take an arbitrary steering angle, moving x(tf) by ~1e-8 with
    // the step sequence.
    const sail2d_polar model(0.17, 1.0);
    const auto& problem = gen::find_transfer_problem("earth-mars-flyby");
    const auto y0 = gen::initial_extremal_state(problem, flyby_z);
    const std::array<double, 2> two{0.0, flyby_z[3]};
    std::vector<double> many;
    for (int i = 0; i <= 17; ++i) many.push_back(flyby_z[3] * i / 17.0);
    const auto a = gen::propagate_extremal(model, y0, two);
    const auto b = gen::propagate_extremal(model, y0, many);
    ASSERT_TRUE(a.ok && b.ok);
    for (std::size_t j = 0; j < 4; ++j)
        EXPECT_NEAR(a.samples.back()[j], b.samples.back()[j], one_orbit_tolerance) << "state component " << j;
    EXPECT_NEAR(gen::minimum_time_hamiltonian(model, b.samples.back()), 0.0, 1e-12) << "H(tf) = 0";
}

TEST(extremal, steering_is_continuous_into_the_flyby_final_time)
{
    const sail2d_polar model(0.17, 1.0);
    const auto& problem = gen::find_transfer_problem("earth-mars-flyby");
    const double tf = flyby_z[3];
    const std::array<double, 3> times{0.0, tf - 1e-3, tf};
    const auto p = gen::propagate_extremal(model, gen::initial_extremal_state(problem, flyby_z), times);
    ASSERT_TRUE(p.ok);
    const double before = gen::steering_angle(model, p.samples[1]);
    const double at = gen::steering_angle(model, p.samples[2]);
    // alpha falls at ~0.16 rad/TU near tf (the flyby's controls), so 1e-3 TU earlier it is ~1.6e-4 larger.
    EXPECT_NEAR(at, 0.0, 1e-9) << "left limit: lambda ~ (lambda_r(tf) (tf - t), O((tf - t)^2)), lambda_r < 0";
    EXPECT_GT(before, at);
    EXPECT_LT(before - at, 1e-3);
}

TEST(extremal, free_fall_into_the_sun_is_a_failure_value)
{
    const sail2d_polar kepler(0.0, 1.0);
    // From rest at r = 1 the body reaches r = 0 at t = pi / (2 sqrt 2) ~ 1.11.
    const gen::extremal_state y0{1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    const std::array<double, 2> times{0.0, 2.0};
    const auto p = gen::propagate_extremal(kepler, y0, times);
    EXPECT_FALSE(p.ok);
    EXPECT_FALSE(p.failure.empty());
    EXPECT_TRUE(p.samples.empty());
}
