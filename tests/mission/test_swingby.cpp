// Swingby geometry (Stevens 2002, III.D.3, eqs. 16-20) against the thesis's
// Table 5 and against the classical hyperbola: eccentricity e = 1 + r_p V^2 / mu
// and turn angle delta = 2 asin(1 / e), written here in km and km/s, apart from
// the code's scaled form (V in units of sqrt(mu / R), r_p in radii R).

#include "ocpaudit/core/body.hpp"
#include "ocpaudit/core/orbit.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/mission/swingby.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace ocpaudit {
namespace {

constexpr double deg = units::pi / 180.0;

/// The chapter III bodies: the table's a, mu and R on circular coplanar orbits
/// (what default_mission_settings() holds).
body circular(body b)
{
    b.e = b.inclination = b.raan = b.arg_periapsis = 0.0;
    return b;
}
const body& mars()
{
    static const body b = circular(builtin_body_named("mars"));
    return b;
}
const body& earth()
{
    static const body b = circular(builtin_body_named("earth"));
    return b;
}

/// The spacecraft at distance @p r on the x axis with velocity @p v: there the
/// local polar frame (r_hat, theta_hat) is (x, y), so (u, v) = (v_x, v_y).
cartesian_state on_x_axis(double r, const Eigen::Vector3d& v) { return {Eigen::Vector3d(r, 0.0, 0.0), v}; }

TEST(swingby_geometry, thesis_table_5_mars)
{
    // Table 5: V_inf 2.53 km/s, turn 75 deg at Mars -> r_p 1.27 Mars radii.
    // Tolerance: the table's rounding. r_p is quoted to 0.01, so within 0.005;
    // the formula gives 1.2662 (mu = 42828.37 km^3/s^2, R = 3396.19 km).
    const double rp = periapsis_radius(2.53, 75.0 * deg, mars());
    EXPECT_NEAR(rp, 1.27, 0.005);
    // The turn angle for r_p = 1.27 is 74.9 deg: within the table's 0.5 deg.
    EXPECT_NEAR(turn_angle_for_periapsis(2.53, 1.27, mars()) / deg, 75.0, 0.5);
}

TEST(swingby_geometry, thesis_table_5_earth)
{
    // Table 5: 4.3 km/s, 29 deg at Earth -> r_p 10 Earth radii, quoted to the
    // integer, so within 0.5; the formula gives 10.12.
    const double rp = periapsis_radius(4.3, 29.0 * deg, earth());
    EXPECT_NEAR(rp, 10.0, 0.5);
    EXPECT_NEAR(turn_angle_for_periapsis(4.3, 10.0, earth()) / deg, 29.0, 0.5);
}

TEST(swingby_geometry, periapsis_matches_the_hyperbola_in_kilometres)
{
    for (const auto& body : {earth(), mars()}) {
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
    EXPECT_TRUE(std::isinf(periapsis_radius(2.53, 0.0, mars())));
    EXPECT_EQ(periapsis_radius(2.53, units::pi, mars()), 0.0);
    EXPECT_EQ(turn_angle_for_periapsis(2.53, std::numeric_limits<double>::infinity(), mars()), 0.0);
    EXPECT_TRUE(std::isnan(periapsis_radius(0.0, 1.0, mars())));
    EXPECT_TRUE(std::isnan(periapsis_radius(2.53, -0.1, mars())));
    EXPECT_TRUE(std::isnan(periapsis_radius(2.53, 4.0, mars())));
    body unknown;
    unknown.name = "x";
    unknown.a = 1.0;
    unknown.mu_km3_s2 = unknown.radius_km = std::nan("");
    EXPECT_TRUE(std::isnan(periapsis_radius(2.53, 1.0, unknown)));
}

TEST(swingby_geometry, turn_angle_of_a_rotated_vector)
{
    const Eigen::Vector3d v(0.03, -0.07, 0.02);
    const Eigen::Vector3d axis = Eigen::Vector3d(0.2, 0.5, -1.0).cross(v).normalized(); // normal to v
    for (const double delta : {1e-6, 1e-3, 0.5, 75.0 * deg, 2.0, units::pi - 1e-3, units::pi - 1e-6}) {
        const Eigen::Vector3d w = Eigen::AngleAxisd(delta, axis) * v;
        // NOTE: atan2(|v x w|, v . w) keeps every digit near 0 and pi, where acos
        // of the cosine would lose half of them (d acos / dc = -1 / sin).
        EXPECT_NEAR(turn_angle(v, w), delta, 1e-14) << delta;
        // The magnitude does not enter.
        EXPECT_NEAR(turn_angle(v, 3.0 * w), delta, 1e-14) << delta;
    }
    // Parallel: |v x 7v| is rounding of the products (~1e-17 relative).
    EXPECT_NEAR(turn_angle(v, 7.0 * v), 0.0, 1e-15);
    EXPECT_NEAR(turn_angle(v, -v), units::pi, 1e-15);
    EXPECT_TRUE(std::isnan(turn_angle(v, Eigen::Vector3d::Zero())));
}

TEST(swingby_geometry, excess_velocity_and_launch_excess)
{
    // Mars' circular velocity sqrt(1 / a) along z x r: on the x axis, along y.
    const Eigen::Vector3d vm = body_velocity_at(mars(), Eigen::Vector3d(mars().a, 0.0, 0.0));
    EXPECT_EQ(vm(0), 0.0);
    EXPECT_EQ(vm(1), std::sqrt(1.0 / mars().a));
    EXPECT_EQ(vm(2), 0.0);
    // At theta = 90 deg the body moves along -x.
    const Eigen::Vector3d vm90 = body_velocity_at(mars(), Eigen::Vector3d(0.0, mars().a, 0.0));
    EXPECT_NEAR(vm90(0), -std::sqrt(1.0 / mars().a), 1e-16);
    EXPECT_NEAR(vm90(1), 0.0, 1e-16);
    const Eigen::Vector3d vinf = excess_velocity(on_x_axis(mars().a, {0.25, 0.5, 0.0}), mars());
    EXPECT_EQ(vinf(0), 0.25);
    EXPECT_EQ(vinf(1), 0.5 - std::sqrt(1.0 / mars().a));
    // Earth's velocity at a = 1 is (0, 1): excess of (0.5, 1.25) is |(0.5, 0.25)| = sqrt(0.3125).
    EXPECT_EQ(launch_excess(on_x_axis(1.0, {0.5, 1.25, 0.0}), earth()), std::sqrt(0.3125));
    // Mean motion of Earth in canonical units is 1 rad/TU (one orbit in 2 pi TU).
    EXPECT_EQ(body_mean_motion(earth()), 1.0);
    // On the z axis the body's direction is undefined.
    EXPECT_TRUE(std::isnan(body_velocity_at(mars(), Eigen::Vector3d(0.0, 0.0, 1.0))(0)));
}

TEST(swingby_geometry, an_elliptic_inclined_body_moves_with_its_orbit_velocity_where_the_spacecraft_meets_it)
{
    // Table 9's Mars: at a point of its orbit the body's velocity is the orbit's
    // there; off the orbit (radially out, or along the normal) it is the velocity
    // at the same anomaly, since the spacecraft meeting the body says where it is.
    const body& table = builtin_body_named("mars");
    for (const double nu : {-2.5, -0.3, 0.0, 1.2, 3.0}) {
        const auto s = state_at_true_anomaly(table, nu);
        EXPECT_NEAR((body_velocity_at(table, s.position) - s.velocity).norm(), 0.0, 1e-15) << nu;
        const Eigen::Vector3d off = 1.01 * s.position + 1e-3 * perifocal_to_ecliptic(table).col(2);
        EXPECT_NEAR((body_velocity_at(table, off) - s.velocity).norm(), 0.0, 1e-15) << nu;
    }
    // Not the circular velocity: Mars's speed varies by 2e (19%) over its orbit.
    const auto perihelion = state_at_true_anomaly(table, 0.0);
    EXPECT_GT(body_velocity_at(table, perihelion.position).norm(), 1.09 * std::sqrt(1.0 / table.a));
    EXPECT_GT(std::abs(body_velocity_at(table, state_at_true_anomaly(table, 1.0).position).z()), 1e-3)
        << "an inclined orbit's velocity leaves the ecliptic";
}

TEST(swingby_geometry, swingby_from_states_in_km_s)
{
    const double vu = units::vu_km_s();
    const Eigen::Vector3d position(mars().a, 0.0, 0.0);
    const Eigen::Vector3d v_body = body_velocity_at(mars(), position);
    const Eigen::Vector3d vinf_minus = 2.53 / vu * Eigen::Vector3d(0.6, -0.8, 0.0);
    const double delta = 75.0 * deg;
    // An out-of-plane turn: the geometry is 3-D.
    const Eigen::Vector3d axis = vinf_minus.cross(Eigen::Vector3d(0.1, 0.3, 0.9)).normalized();
    const Eigen::Vector3d vinf_plus = Eigen::AngleAxisd(delta, axis) * vinf_minus;
    const auto g = swingby_from_states({position, v_body + vinf_minus}, {position, v_body + vinf_plus}, mars());
    EXPECT_NEAR(g.vinf_km_s, 2.53, 1e-13);
    EXPECT_NEAR(g.turn_angle_rad, delta, 1e-12);
    EXPECT_NEAR(g.periapsis_body_radii, periapsis_radius(2.53, delta, mars()), 1e-11);
}

} // namespace
} // namespace ocpaudit
