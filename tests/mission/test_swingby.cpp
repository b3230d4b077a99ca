// Swingby geometry (Stevens 2002, III.D.3, eqs. 16-20) against the thesis's
// Table 5 and against the classical hyperbola: eccentricity e = 1 + r_p V^2 / mu
// and turn angle delta = 2 asin(1 / e), written here in km and km/s, apart from
// the code's scaled form (V in units of sqrt(mu / R), r_p in radii R).

#include "ocpaudit/core/units.hpp"
#include "ocpaudit/mission/swingby.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ocpaudit {
namespace {

constexpr double deg = units::pi / 180.0;

TEST(swingby_geometry, thesis_table_5_mars)
{
    // Table 5: V_inf 2.53 km/s, turn 75 deg at Mars -> r_p 1.27 Mars radii.
    // Tolerance: the table's rounding. r_p is quoted to 0.01, so within 0.005;
    // the formula gives 1.2662 (mu = 42828.37 km^3/s^2, R = 3396.19 km).
    const double rp = periapsis_radius(2.53, 75.0 * deg, mars_constants());
    EXPECT_NEAR(rp, 1.27, 0.005);
    // The turn angle for r_p = 1.27 is 74.9 deg: within the table's 0.5 deg.
    EXPECT_NEAR(turn_angle_for_periapsis(2.53, 1.27, mars_constants()) / deg, 75.0, 0.5);
}

TEST(swingby_geometry, thesis_table_5_earth)
{
    // Table 5: 4.3 km/s, 29 deg at Earth -> r_p 10 Earth radii, quoted to the
    // integer, so within 0.5; the formula gives 10.12.
    const double rp = periapsis_radius(4.3, 29.0 * deg, earth_constants());
    EXPECT_NEAR(rp, 10.0, 0.5);
    EXPECT_NEAR(turn_angle_for_periapsis(4.3, 10.0, earth_constants()) / deg, 29.0, 0.5);
}

TEST(swingby_geometry, periapsis_matches_the_hyperbola_in_kilometres)
{
    for (const auto& body : {earth_constants(), mars_constants()}) {
        for (const double vinf : {0.5, 2.53, 4.3, 9.0}) {
            for (const double rp_km : {1.0 * body.radius_km, 1.3 * body.radius_km, 25.0 * body.radius_km}) {
                const double e = 1.0 + rp_km * vinf * vinf / body.mu_km3_s2;
                const double delta = 2.0 * std::asin(1.0 / e);
                EXPECT_NEAR(periapsis_radius(vinf, delta, body), rp_km / body.radius_km, 1e-11 * rp_km / body.radius_km)
                    << body.name << " V_inf " << vinf;
                EXPECT_NEAR(turn_angle_for_periapsis(vinf, rp_km / body.radius_km, body), delta, 1e-13)
                    << body.name << " V_inf " << vinf;
            }
        }
    }
}

TEST(swingby_geometry, limits_of_the_periapsis_formula)
{
    // delta = 0: no turn, any distance (infinite); delta = pi: sin = 1, r_p = 0.
    EXPECT_TRUE(std::isinf(periapsis_radius(2.53, 0.0, mars_constants())));
    EXPECT_EQ(periapsis_radius(2.53, units::pi, mars_constants()), 0.0);
    EXPECT_EQ(turn_angle_for_periapsis(2.53, std::numeric_limits<double>::infinity(), mars_constants()), 0.0);
    EXPECT_TRUE(std::isnan(periapsis_radius(0.0, 1.0, mars_constants())));
    EXPECT_TRUE(std::isnan(periapsis_radius(2.53, -0.1, mars_constants())));
    EXPECT_TRUE(std::isnan(periapsis_radius(2.53, 4.0, mars_constants())));
    body_constants unknown{"x", 1.0, std::nan(""), std::nan("")};
    EXPECT_TRUE(std::isnan(periapsis_radius(2.53, 1.0, unknown)));
}

TEST(swingby_geometry, turn_angle_of_a_rotated_vector)
{
    const Eigen::Vector2d v(0.03, -0.07);
    for (const double delta : {1e-3, 0.5, 75.0 * deg, 2.0, units::pi - 1e-3}) {
        const Eigen::Vector2d w(std::cos(delta) * v(0) - std::sin(delta) * v(1),
                                std::sin(delta) * v(0) + std::cos(delta) * v(1));
        // NOTE: acos loses digits near 0 and pi (d acos / dc = -1 / sin); 1e-9 holds for delta >= 1e-3.
        EXPECT_NEAR(turn_angle(v, w), delta, 1e-9) << delta;
        // The magnitude does not enter: |V-| |V+| is the denominator.
        EXPECT_NEAR(turn_angle(v, 3.0 * w), delta, 1e-9) << delta;
    }
    // Parallel and antiparallel: the clamp keeps acos defined when rounding puts
    // the cosine past +-1. NOTE: a cosine off by one ulp (1.1e-16) from +-1 moves
    // acos by sqrt(2 * 1.1e-16) = 1.5e-8, hence 3e-8.
    EXPECT_NEAR(turn_angle(v, 7.0 * v), 0.0, 3e-8);
    EXPECT_NEAR(turn_angle(v, -v), units::pi, 3e-8);
    EXPECT_FALSE(std::isnan(turn_angle(v, 7.0 * v)));
    EXPECT_TRUE(std::isnan(turn_angle(v, Eigen::Vector2d::Zero())));
}

TEST(swingby_geometry, excess_velocity_and_launch_excess)
{
    // Mars' circular velocity sqrt(1 / 1.524) in the local polar frame.
    const Eigen::Vector2d vm = body_velocity(mars_constants());
    EXPECT_EQ(vm(0), 0.0);
    EXPECT_EQ(vm(1), std::sqrt(1.0 / 1.524));
    const Eigen::Vector2d vinf = excess_velocity(Eigen::Vector2d(0.25, 0.5), mars_constants());
    EXPECT_EQ(vinf(0), 0.25);
    EXPECT_EQ(vinf(1), 0.5 - std::sqrt(1.0 / 1.524));
    // Earth's velocity at a = 1 is (0, 1): excess of (0.5, 1.25) is |(0.5, 0.25)| = sqrt(0.3125).
    EXPECT_EQ(launch_excess(Eigen::Vector2d(0.5, 1.25), earth_constants()), std::sqrt(0.3125));
    // Mean motion of Earth in canonical units is 1 rad/TU (one orbit in 2 pi TU).
    EXPECT_EQ(body_mean_motion(earth_constants()), 1.0);
}

TEST(swingby_geometry, swingby_from_velocities_in_km_s)
{
    const auto mars = mars_constants();
    const double vu = units::vu_km_s();
    const Eigen::Vector2d vinf_minus = 2.53 / vu * Eigen::Vector2d(0.6, -0.8);
    const double delta = 75.0 * deg;
    const Eigen::Vector2d vinf_plus(std::cos(delta) * vinf_minus(0) - std::sin(delta) * vinf_minus(1),
                                    std::sin(delta) * vinf_minus(0) + std::cos(delta) * vinf_minus(1));
    const auto g = swingby_from_velocities(body_velocity(mars) + vinf_minus, body_velocity(mars) + vinf_plus, mars);
    EXPECT_NEAR(g.vinf_km_s, 2.53, 1e-13);
    EXPECT_NEAR(g.turn_angle_rad, delta, 1e-12);
    EXPECT_NEAR(g.periapsis_body_radii, periapsis_radius(2.53, delta, mars), 1e-11);
}

} // namespace
} // namespace ocpaudit
