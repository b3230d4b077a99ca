// A body's Keplerian orbit (core/orbit.hpp) against oracles that do not share
// its algebra:
//  - the two-body invariants: energy v^2/2 - mu/r = -mu/(2a), angular momentum
//    of norm sqrt(mu p) along the orbit normal (sin i sin Omega, -sin i cos Omega,
//    cos i), perihelion a (1 - e) at nu = 0;
//  - the velocity is the time derivative of the position: d/dt of the position
//    at the anomaly true_anomaly_after gives, by central differences;
//  - Kepler's second law: d nu / dt = h / r^2;
//  - one period later the anomaly is nu0 + 2 pi, and Kepler's equation holds;
//  - Table 9's Mars crosses the ecliptic northward at longitude Omega.

#include "ocpaudit/core/orbit.hpp"

#include "ocpaudit/core/body.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace {

using ocpaudit::body;
using ocpaudit::builtin_body_named;

constexpr double pi = 3.14159265358979323846;
constexpr double mu = 1.0;
// Invariants of a closed formula: a few ulps of quantities of order 1.
constexpr double exact = 1e-13;
// Central differences with step h = 1e-5 TU: truncation h^2 |x'''| ~ 1e-10 and
// rounding eps / h ~ 1e-11 for these orbits.
constexpr double difference = 1e-8;

body mars() { return builtin_body_named("mars"); }

TEST(Orbit, TwoBodyInvariantsAlongMarsOrbit)
{
    const body b = mars();
    const double p = b.a * (1.0 - b.e * b.e);
    const Eigen::Vector3d normal(std::sin(b.inclination) * std::sin(b.raan),
                                 -std::sin(b.inclination) * std::cos(b.raan), std::cos(b.inclination));
    for (double nu = -3.0; nu <= 9.5; nu += 0.37) {
        const auto s = ocpaudit::state_at_true_anomaly(b, nu, mu);
        const double r = s.position.norm();
        EXPECT_NEAR(0.5 * s.velocity.squaredNorm() - mu / r, -mu / (2.0 * b.a), exact) << nu;
        const Eigen::Vector3d h = s.position.cross(s.velocity);
        EXPECT_NEAR(h.norm(), std::sqrt(mu * p), exact) << nu;
        EXPECT_NEAR((h.normalized() - normal).norm(), 0.0, exact) << nu;
        EXPECT_NEAR(r, p / (1.0 + b.e * std::cos(nu)), exact) << nu;
    }
    EXPECT_NEAR(ocpaudit::state_at_true_anomaly(b, 0.0, mu).position.norm(), b.a * (1.0 - b.e), exact);
}

TEST(Orbit, VelocityIsTheRateOfThePositionAndKeplersSecondLawHolds)
{
    const body b = mars();
    const double h = 1e-5;
    for (const double nu0 : {0.0, 1.1, 2.9, -2.0}) {
        for (const double t : {0.0, 0.7, 3.0}) {
            const auto at = [&](double dt) { return ocpaudit::true_anomaly_after(b, nu0, dt, mu); };
            const auto s = ocpaudit::state_at_true_anomaly(b, at(t), mu);
            const Eigen::Vector3d rate = (ocpaudit::state_at_true_anomaly(b, at(t + h), mu).position -
                                          ocpaudit::state_at_true_anomaly(b, at(t - h), mu).position) /
                                         (2.0 * h);
            EXPECT_NEAR((rate - s.velocity).norm(), 0.0, difference) << nu0 << " " << t;
            const double nu_rate = (at(t + h) - at(t - h)) / (2.0 * h);
            const double angular_momentum = s.position.cross(s.velocity).norm();
            EXPECT_NEAR(nu_rate, angular_momentum / s.position.squaredNorm(), difference) << nu0 << " " << t;
        }
    }
}

TEST(Orbit, OnePeriodLaterTheAnomalyHasGainedTwoPi)
{
    const body b = mars();
    const double period = 2.0 * pi / ocpaudit::body_mean_motion(b, mu);
    for (const double nu0 : {-3.1, -0.4, 0.0, 2.0, 3.1, 7.0})
        EXPECT_NEAR(ocpaudit::true_anomaly_after(b, nu0, period, mu), nu0 + 2.0 * pi, exact) << nu0;
    // Half a period from perihelion is aphelion.
    EXPECT_NEAR(ocpaudit::true_anomaly_after(b, 0.0, 0.5 * period, mu), pi, exact);
    // Backwards in time the anomaly decreases continuously.
    EXPECT_NEAR(ocpaudit::true_anomaly_after(b, 0.3, -period, mu), 0.3 - 2.0 * pi, exact);
}

TEST(Orbit, KeplersEquationHoldsAtItsRoot)
{
    for (const double e : {0.0, 0.0167, 0.0935, 0.5, 0.9}) {
        for (double m = -7.0; m < 14.0; m += 0.9) {
            const double ecc = ocpaudit::eccentric_anomaly_from_mean(e, m);
            EXPECT_NEAR(ecc - e * std::sin(ecc), m, exact) << e << " " << m;
            const double nu = ocpaudit::true_anomaly_from_eccentric(e, ecc);
            EXPECT_NEAR(ocpaudit::eccentric_anomaly_from_true(e, nu), ecc, exact) << e << " " << m;
            EXPECT_LT(std::abs(nu - ecc), pi) << e << " " << m;
        }
    }
    EXPECT_TRUE(std::isnan(ocpaudit::eccentric_anomaly_from_mean(1.0, 0.3)));
    EXPECT_TRUE(std::isnan(ocpaudit::eccentric_anomaly_from_mean(0.1, std::nan(""))));
}

TEST(Orbit, MarsCrossesTheEclipticNorthwardAtItsAscendingNode)
{
    const body b = mars();
    // The argument of latitude omega + nu is zero at the ascending node.
    const auto s = ocpaudit::state_at_true_anomaly(b, -b.arg_periapsis, mu);
    EXPECT_NEAR(s.position.z(), 0.0, exact);
    EXPECT_GT(s.velocity.z(), 0.0);
    EXPECT_NEAR(std::atan2(s.position.y(), s.position.x()), b.raan, exact);
    // Its highest latitude is the inclination, a quarter of the way on.
    const auto top = ocpaudit::state_at_true_anomaly(b, pi / 2.0 - b.arg_periapsis, mu);
    EXPECT_NEAR(std::asin(top.position.z() / top.position.norm()), b.inclination, exact);
}

TEST(Orbit, TheAnomalyAtAPositionOnTheOrbitIsItsOwn)
{
    const body b = mars();
    for (double nu = -3.0; nu < 3.1; nu += 0.5) {
        const auto s = ocpaudit::state_at_true_anomaly(b, nu, mu);
        EXPECT_NEAR(ocpaudit::true_anomaly_at_position(b, s.position), nu, exact) << nu;
        // Off the plane along the normal, and scaled, it is the same anomaly.
        const Eigen::Vector3d off = 1.3 * s.position + 0.2 * s.position.cross(s.velocity).normalized();
        EXPECT_NEAR(ocpaudit::true_anomaly_at_position(b, off), nu, exact) << nu;
    }
    const Eigen::Vector3d normal = ocpaudit::perifocal_to_ecliptic(b).col(2);
    EXPECT_TRUE(std::isnan(ocpaudit::true_anomaly_at_position(b, normal)));
}

TEST(Orbit, ACircularCoplanarOrbitMovesAtCircularSpeedAlongZCrossR)
{
    body b = builtin_body_named("earth");
    b.e = 0.0;
    b.arg_periapsis = 0.0;
    for (double nu = 0.0; nu < 6.3; nu += 0.7) {
        const auto s = ocpaudit::state_at_true_anomaly(b, nu, mu);
        const Eigen::Vector3d expected = Eigen::Vector3d::UnitZ().cross(s.position).normalized();
        EXPECT_NEAR((s.velocity - expected).norm(), 0.0, exact) << nu;
    }
}

} // namespace
