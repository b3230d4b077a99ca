// The 3-D sail in spherical coordinates (Stevens 2002, ch. IV, eq. 23/28)
// against oracles that do not share its algebra:
//  - Newton in the inertial frame: the Cartesian acceleration, the rate of
//    to_cartesian().velocity along f, is -mu r_vec / |r|^3 plus the sail's
//    (beta mu / r^2) cos^2 alpha n, n rotated out of the local frame
//    (e_r, e_theta east, e_phi north) by the geometry alone;
//  - the planar model (eq. 2): delta = +-pi/2, phi = 0, omega_phi = 0 is
//    sail2d-polar with u = v_r, v = r omega_theta (v' = v_r omega_theta + r omega_theta');
//  - the steering law (eq. 29/31) against a brute-force grid over (alpha, delta);
//  - the singular states r <= 0 and cos phi = 0 are refused as input errors.
// The conformance suite (tests/models) checks the derivatives and the geometry's
// round trip for this model too.

#include "ocpaudit/core/sail3d_spherical.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/core/validate_solution.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace {

using ocpaudit::cartesian_state;
using ocpaudit::sail3d_spherical;
using state = std::array<double, 6>;
using control = std::array<double, 2>;

constexpr double pi = 3.14159265358979323846;
constexpr double beta = 0.17; // thesis value (chapter IV cases)
constexpr double mu = 1.0;    // canonical units

/// States over the model's typical box, controls over the admissible set.
struct sample {
    state x;
    control u;
    state lambda;
};

std::vector<sample> random_samples(unsigned seed, int n)
{
    const sail3d_spherical m(beta, mu);
    state lo{}, hi{};
    m.typical_states(lo, hi);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<sample> out;
    for (int k = 0; k < n; ++k) {
        sample s{};
        for (int j = 0; j < 6; ++j) s.x[j] = lo[j] + (hi[j] - lo[j]) * unit(rng);
        s.u = {0.5 * pi * unit(rng), pi * (2.0 * unit(rng) - 1.0)};
        for (double& l : s.lambda) l = 15.0 * (2.0 * unit(rng) - 1.0);
        out.push_back(s);
    }
    return out;
}

/// d/dt of the Cartesian velocity along x' = f(x, u): the central difference
/// (v(x + h f) - v(x - h f)) / 2h differs from (v(x(t+h)) - v(x(t-h))) / 2h by
/// O(h^2) (the h^2 terms of x(t +- h) are even and cancel).
Eigen::Vector3d cartesian_acceleration(const sail3d_spherical& m, const state& x, const control& u)
{
    constexpr double h = 1e-4;
    state f{}, hi{}, lo{};
    m.dynamics(x, u, f);
    for (int j = 0; j < 6; ++j) {
        hi[j] = x[j] + h * f[j];
        lo[j] = x[j] - h * f[j];
    }
    return (m.to_cartesian(hi).velocity - m.to_cartesian(lo).velocity) / (2.0 * h);
}

// NOTE: truncation h^2/6 |v'''| ~ 2e-9 for these O(1) orbits plus rounding
// eps |v| / h ~ 2e-12; 1e-7 leaves fifty-fold margin and catches a wrong term.
constexpr double acceleration_tolerance = 1e-7;

TEST(sail3d_spherical, sail_off_is_newton_in_the_inertial_frame)
{
    const sail3d_spherical kepler(0.0, mu);
    for (const sample& s : random_samples(1, 200)) {
        const Eigen::Vector3d r = kepler.to_cartesian(s.x).position;
        const Eigen::Vector3d gravity = -mu * r / std::pow(r.norm(), 3);
        EXPECT_LT((cartesian_acceleration(kepler, s.x, s.u) - gravity).norm(), acceleration_tolerance)
            << "r = " << s.x[0] << ", phi = " << s.x[2];
    }
}

TEST(sail3d_spherical, sail_acceleration_is_beta_mu_over_r2_cos2_alpha_along_the_normal)
{
    const sail3d_spherical m(beta, mu);
    for (const sample& s : random_samples(2, 200)) {
        const Eigen::Vector3d r = m.to_cartesian(s.x).position;
        const Eigen::Vector3d gravity = -mu * r / std::pow(r.norm(), 3);
        // The local frame from the position alone: e_r radial, e_theta = z x e_r
        // normalised (east), e_phi = e_r x e_theta (north).
        const Eigen::Vector3d e_r = r.normalized();
        const Eigen::Vector3d e_t = Eigen::Vector3d::UnitZ().cross(e_r).normalized();
        const Eigen::Vector3d e_p = e_r.cross(e_t);
        const double alpha = s.u[0], delta = s.u[1];
        const Eigen::Vector3d n = std::cos(alpha) * e_r + std::sin(alpha) * std::sin(delta) * e_t
                                  + std::sin(alpha) * std::cos(delta) * e_p;
        const Eigen::Vector3d sail = beta * mu / r.squaredNorm() * std::pow(std::cos(alpha), 2) * n;
        EXPECT_LT((cartesian_acceleration(m, s.x, s.u) - gravity - sail).norm(), acceleration_tolerance)
            << "alpha = " << alpha << ", delta = " << delta;
    }
}

TEST(sail3d_spherical, in_the_ecliptic_with_delta_pi_over_2_it_is_sail2d_polar)
{
    const sail3d_spherical m3(beta, mu);
    const ocpaudit::sail2d_polar m2(beta, mu);
    for (const sample& s : random_samples(3, 200)) {
        state x = s.x;
        x[2] = 0.0; // phi
        x[5] = 0.0; // omega_phi
        // NOTE: the planar cone angle alpha2 in [-pi/2, pi/2] is alpha = |alpha2|
        // with the clock +pi/2 (east, the normal leads) or -pi/2 (west).
        const double alpha2 = pi * (s.u[0] / (0.5 * pi) - 0.5);
        const control u{std::abs(alpha2), alpha2 >= 0.0 ? 0.5 * pi : -0.5 * pi};
        state f3{};
        m3.dynamics(x, u, f3);
        const std::array<double, 4> x2{x[0], x[1], x[3], x[0] * x[4]};
        const std::array<double, 1> u2{alpha2};
        std::array<double, 4> f2{};
        m2.dynamics(x2, u2, f2);
        constexpr double tol = 1e-14;
        EXPECT_NEAR(f3[0], f2[0], tol) << "r'";
        EXPECT_NEAR(f3[1], f2[1], tol) << "theta' = v / r";
        EXPECT_NEAR(f3[3], f2[2], tol * 10) << "u' = v_r'";
        EXPECT_NEAR(x[3] * x[4] + x[0] * f3[4], f2[3], tol * 10) << "v' = (r omega_theta)'";
        EXPECT_EQ(f3[2], 0.0) << "phi' = omega_phi = 0";
        EXPECT_NEAR(f3[5], 0.0, 1e-16) << "omega_phi' = 0: the sail's normal is in the plane";
    }
}

double h_of(const sail3d_spherical& m, const state& x, const control& u, const state& lambda)
{
    return m.hamiltonian(x, u, lambda, 1.0);
}

TEST(sail3d_spherical, steering_law_is_the_global_minimiser_of_h_over_a_400_by_800_grid)
{
    const sail3d_spherical m(beta, mu);
    constexpr int na = 400, nd = 800;
    for (const sample& s : random_samples(4, 40)) {
        control law{};
        m.optimal_control(s.x, s.lambda, law);
        ASSERT_GE(law[0], 0.0);
        ASSERT_LE(law[0], 0.5 * pi);
        ASSERT_GE(law[1], -pi);
        ASSERT_LT(law[1], pi) << "the clock's admissible set is [-pi, pi)";
        const double h_law = h_of(m, s.x, law, s.lambda);
        double best = std::numeric_limits<double>::infinity();
        control best_u{};
        for (int i = 0; i < na; ++i)
            for (int j = 0; j < nd; ++j) {
                const control u{0.5 * pi * i / (na - 1), -pi + 2.0 * pi * j / nd};
                const double h = h_of(m, s.x, u, s.lambda);
                if (h < best) best = h, best_u = u;
            }
        // NOTE: H(law) may exceed the grid's best by rounding only (|H| <= ~50).
        EXPECT_LE(h_law, best + 1e-13 * std::max(1.0, std::abs(best)))
            << "grid (" << best_u[0] << ", " << best_u[1] << ") beats the law (" << law[0] << ", " << law[1] << ")";
        // And the grid comes within its resolution of the law: spacing 4e-3 rad in
        // alpha, 7.9e-3 in delta, so H above its minimum by ~ |d2H/du2| (4e-3)^2 / 2.
        EXPECT_LT(best - h_law, 1e-3) << "the law is not at a grid minimum's place";
        // dH/du = 0 at an interior minimum (here alpha in (0, pi/2): the law's alpha is
        // interior whenever the transverse costate q is nonzero).
        std::array<double, 2> grad{};
        m.hamiltonian_gradient_u(s.x, law, s.lambda, grad);
        if (law[0] > 0.0 && law[0] < 0.5 * pi) {
            EXPECT_NEAR(grad[0], 0.0, 1e-12);
            EXPECT_NEAR(grad[1], 0.0, 1e-12);
        }
    }
}

TEST(sail3d_spherical, steering_law_at_zero_transverse_costate_is_sunward_or_edge_on_with_clock_0)
{
    const sail3d_spherical m(beta, mu);
    const state x{1.0, 0.3, 0.1, 0.0, 1.0, 0.0};
    control u{};
    // q = 0, p_r = lambda_v_r < 0: H's control part p_r cos^3 alpha is least at alpha = 0.
    m.optimal_control(x, state{0.2, 0.0, -0.1, -1.0, 0.0, 0.0}, u);
    EXPECT_EQ(u[0], 0.0);
    EXPECT_EQ(u[1], 0.0) << "the documented clock at q = 0";
    // p_r > 0: least (zero) edge-on.
    m.optimal_control(x, state{0.2, 0.0, -0.1, 1.0, 0.0, 0.0}, u);
    EXPECT_EQ(u[0], 0.5 * pi);
    EXPECT_EQ(u[1], 0.0);
    // q > 0 with p_r = 0: T = sqrt(2)/2 (2 q T^2 - q = 0), clock against (p_t, p_n).
    m.optimal_control(x, state{0.0, 0.0, 0.0, 0.0, 0.0, -2.0}, u);
    EXPECT_NEAR(u[0], std::atan(std::sqrt(0.5)), 1e-15);
    EXPECT_NEAR(u[1], 0.0, 1e-15) << "p_n < 0: the normal points north (delta = 0)";
    m.optimal_control(x, state{0.0, 0.0, 0.0, 0.0, 0.0, 2.0}, u);
    EXPECT_EQ(u[1], -pi) << "atan2's +pi is reported as the admissible -pi";
}

TEST(sail3d_spherical, control_distance_is_the_angle_between_the_sail_normals)
{
    const sail3d_spherical m(beta, mu);
    const state x{1.0, 0.0, 0.0, 0.0, 1.0, 0.0};
    EXPECT_EQ(m.control_distance(x, control{0.0, 0.0}, control{0.0, 2.5}), 0.0) << "the clock at alpha = 0 is no sail";
    EXPECT_NEAR(m.control_distance(x, control{0.0, 1.0}, control{0.3, -2.0}), 0.3, 1e-15);
    // Two normals at cone alpha and clocks differing by d: cos angle = cos^2 a + sin^2 a cos d.
    const double a = 0.7, d = 0.4;
    EXPECT_NEAR(m.control_distance(x, control{a, -0.1}, control{a, -0.1 + d}),
                std::acos(std::cos(a) * std::cos(a) + std::sin(a) * std::sin(a) * std::cos(d)), 1e-14);
    EXPECT_NEAR(m.control_distance(x, control{0.5 * pi, 0.2}, control{0.5 * pi, 0.2 - pi}), 0.0, 1e-15)
        << "edge-on at delta and delta - pi: one sail plane";
}

TEST(sail3d_spherical, states_at_the_origin_or_the_poles_are_input_errors)
{
    const auto m = std::make_unique<sail3d_spherical>(beta, mu);
    EXPECT_FALSE(m->outside_domain(state{1.0, 0.0, 1.5, 0.0, 1.0, 0.0}));
    for (const state& bad : {state{0.0, 0.0, 0.1, 0.0, 1.0, 0.0}, state{-1.0, 0.0, 0.1, 0.0, 1.0, 0.0},
                             state{1.0, 0.0, 0.5 * pi, 0.0, 1.0, 0.0}, state{1.0, 0.0, -2.0, 0.0, 1.0, 0.0}})
        EXPECT_TRUE(m->outside_domain(bad)) << "r = " << bad[0] << ", phi = " << bad[2];

    ocpaudit::phase ph;
    ph.time = Eigen::VectorXd::LinSpaced(3, 0.0, 1.0);
    ph.states.resize(3, 6);
    ph.states << 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, //
        1.0, 1.0, 0.5 * pi, 0.0, 1.0, 0.0,    //
        1.0, 2.0, 0.0, 0.0, 1.0, 0.0;
    ph.controls = Eigen::MatrixXd::Zero(3, 2);
    try {
        ocpaudit::validate_phase(ph, *m, "sol.h5: /phases/0");
        FAIL() << "a state at the pole was accepted";
    } catch (const ocpaudit::input_error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("sol.h5: /phases/0/states[1]: found phi = 1.57"), std::string::npos) << message;
        EXPECT_NE(message.find("expected |phi| < pi/2"), std::string::npos) << message;
    }
    ph.states(1, 2) = 0.0;
    ph.states(2, 0) = -0.5;
    try {
        ocpaudit::validate_phase(ph, *m, "sol.h5: /phases/0");
        FAIL() << "a state at r < 0 was accepted";
    } catch (const ocpaudit::input_error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("/states[2]: found r = -0.5, expected r > 0"), std::string::npos) << message;
    }
}

} // namespace
