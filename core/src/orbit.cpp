#include "ocpaudit/core/orbit.hpp"

#include "ocpaudit/core/units.hpp"

#include <Eigen/Geometry>
#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace ocpaudit {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double two_pi = 2.0 * units::pi;

/// The whole number of revolutions k with x - 2 pi k in [-pi, pi).
double revolutions(double x) { return std::floor((x + units::pi) / two_pi); }

} // namespace

Eigen::Matrix3d perifocal_to_ecliptic(const body& b)
{
    using Eigen::AngleAxisd;
    using Eigen::Vector3d;
    return (AngleAxisd(b.raan, Vector3d::UnitZ()) * AngleAxisd(b.inclination, Vector3d::UnitX()) *
            AngleAxisd(b.arg_periapsis, Vector3d::UnitZ()))
        .toRotationMatrix();
}

cartesian_state state_at_true_anomaly(const body& b, double nu, double mu_sun)
{
    cartesian_state s;
    const double p = b.a * (1.0 - b.e * b.e);
    if (!std::isfinite(nu) || !(p > 0.0) || !(mu_sun > 0.0)) {
        s.position.setConstant(nan);
        s.velocity.setConstant(nan);
        return s;
    }
    const double c = std::cos(nu);
    const double sn = std::sin(nu);
    const double r = p / (1.0 + b.e * c);
    const double speed = std::sqrt(mu_sun / p);
    const Eigen::Matrix3d rotation = perifocal_to_ecliptic(b);
    s.position = rotation * Eigen::Vector3d(r * c, r * sn, 0.0);
    s.velocity = rotation * Eigen::Vector3d(-speed * sn, speed * (b.e + c), 0.0);
    return s;
}

double eccentric_anomaly_from_mean(double e, double mean_anomaly)
{
    if (!std::isfinite(mean_anomaly) || !(e >= 0.0 && e < 1.0)) return nan;
    if (e == 0.0) return mean_anomaly;
    // NOTE: reduced to one revolution so the bracket is tight and sin E exact;
    // the revolutions are added back, keeping the result continuous in M.
    const double k = revolutions(mean_anomaly);
    const double m = mean_anomaly - two_pi * k;
    const auto kepler = [&](double ecc) {
        return std::pair<double, double>(ecc - e * std::sin(ecc) - m, 1.0 - e * std::cos(ecc));
    };
    std::uintmax_t iterations = 64;
    const double root = boost::math::tools::newton_raphson_iterate(kepler, m + e * std::sin(m), m - e, m + e,
                                                                   std::numeric_limits<double>::digits - 2,
                                                                   iterations);
    return root + two_pi * k;
}

double true_anomaly_from_eccentric(double e, double eccentric_anomaly)
{
    if (!std::isfinite(eccentric_anomaly) || !(e >= 0.0 && e < 1.0)) return nan;
    const double k = revolutions(eccentric_anomaly);
    const double half = 0.5 * (eccentric_anomaly - two_pi * k);
    return 2.0 * std::atan2(std::sqrt(1.0 + e) * std::sin(half), std::sqrt(1.0 - e) * std::cos(half)) + two_pi * k;
}

double eccentric_anomaly_from_true(double e, double nu)
{
    if (!std::isfinite(nu) || !(e >= 0.0 && e < 1.0)) return nan;
    const double k = revolutions(nu);
    const double half = 0.5 * (nu - two_pi * k);
    return 2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(half), std::sqrt(1.0 + e) * std::cos(half)) + two_pi * k;
}

double true_anomaly_after(const body& b, double nu0, double dt, double mu_sun)
{
    if (!std::isfinite(nu0) || !std::isfinite(dt) || !(b.a > 0.0) || !(mu_sun > 0.0)) return nan;
    const double e0 = eccentric_anomaly_from_true(b.e, nu0);
    const double mean = e0 - b.e * std::sin(e0) + body_mean_motion(b, mu_sun) * dt;
    return true_anomaly_from_eccentric(b.e, eccentric_anomaly_from_mean(b.e, mean));
}

double true_anomaly_at_position(const body& b, const Eigen::Vector3d& position)
{
    const Eigen::Vector3d perifocal = perifocal_to_ecliptic(b).transpose() * position;
    // NOTE: an in-plane part below 1e-12 of |position| is rounding of a position
    // on the normal (the rotation's own error is a few ulps), whose anomaly is
    // undefined.
    constexpr double on_normal = 1e-12;
    if (!perifocal.allFinite() || !(std::hypot(perifocal.x(), perifocal.y()) > on_normal * perifocal.norm()))
        return nan;
    return std::atan2(perifocal.y(), perifocal.x());
}

} // namespace ocpaudit
