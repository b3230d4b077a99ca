// The conformance suite: every model registered in core/src/model_registry.cpp
// must pass one test body (odeint / heyoka style), so a new model is checked by
// registering it. Oracles that share no algebra with the models:
//  - dH/du, d2H/du2, lambda' = -dH/dx and df/dx against central differences;
//  - the steering law against a brute-force minimisation of H over the
//    admissible set (a grid over the control box);
//  - the geometry: from_cartesian inverts to_cartesian, and the Cartesian
//    velocity is the time derivative of the Cartesian position along f;
//  - with the thrust off (the registration's unpowered parameters), the Kepler
//    invariants: energy v^2/2 - 1/r and angular momentum r x v (canonical
//    units, mu = 1) over one orbit;
//  - the declared capabilities have the model's sizes, and the control metric
//    is a distance (zero on equal controls, symmetric, blind to whole periods).

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/propagator/integrator.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

namespace {

using namespace ocpaudit;

constexpr int samples = 100;
// NOTE: central differences with step h = 1e-5 (about cbrt(eps)) err by
// h^2/6 |g'''| + eps |g| / h, ~1e-10 for the O(1..100) functions of these
// models at the sampled points; 1e-6 relative to max(1, |value|, scale) leaves
// four orders of margin and still catches a wrong term (an O(1) error).
constexpr double fd_step = 1e-5;
constexpr double fd_tolerance = 1e-6;
// NOTE: costates of the size the thesis's solutions show (|lambda| <= 15).
constexpr double costate_bound = 15.0;
// NOTE: grid points per control for the brute-force minimisation of H; with 2001
// points over a box of width pi the grid spacing is 1.6e-3 rad, so the grid's
// minimum is above the true one by at most ~ |d2H/du2| (8e-4)^2 / 2.
constexpr int grid_points_1d = 2001;
constexpr int grid_points_2d = 301;
// NOTE: H(u*) may exceed the grid minimum only by rounding: relative 1e-12 of
// the H scale. The grid can never beat the law by more.
constexpr double law_tolerance = 1e-12;
// NOTE: dynamics_under_law may take the law's trigonometry from its own algebra
// (the planar sail: cos alpha = 1 / sqrt(1 + T^2) instead of cos(atan T)): a few
// ulp of each O(1) term of dx/dt, 1e-14 relative to max(1, |dx/dt|); a wrong or
// missing term is O(1e-2) or more at these states.
constexpr double fused_law_tolerance = 1e-14;
// NOTE: round trip of the geometry: rounding of a few trigonometric evaluations.
constexpr double round_trip_tolerance = 1e-13;
// NOTE: one orbit at rel_tol 1e-12 with odeint-rkf78; the invariants drift by
// ~1e-12 relative (measured on sail2d-polar: 2e-13 energy, 1e-13 momentum).
constexpr double invariant_tolerance = 1e-10;

struct sample_point {
    std::vector<double> x, lambda, u;
};

class conformance : public ::testing::TestWithParam<model_description> {
protected:
    void SetUp() override { m = make_model(GetParam().id, GetParam().example); }

    std::vector<sample_point> points(unsigned seed) const
    {
        const int nx = m->nx(), nu = m->nu();
        std::vector<double> xl(nx), xh(nx), ul(nu), uh(nu);
        m->typical_states(xl, xh);
        m->control_bounds(ul, uh);
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<sample_point> out;
        for (int s = 0; s < samples; ++s) {
            sample_point p{std::vector<double>(nx), std::vector<double>(nx), std::vector<double>(nu)};
            for (int j = 0; j < nx; ++j) p.x[j] = xl[j] + (xh[j] - xl[j]) * unit(rng);
            for (int j = 0; j < nx; ++j) p.lambda[j] = costate_bound * (2.0 * unit(rng) - 1.0);
            for (int k = 0; k < nu; ++k) p.u[k] = ul[k] + (uh[k] - ul[k]) * unit(rng);
            out.push_back(std::move(p));
        }
        return out;
    }

    double h_of(const sample_point& p, const std::vector<double>& u) const { return m->hamiltonian(p.x, u, p.lambda, 1.0); }

    std::unique_ptr<model> m;
};

TEST_P(conformance, capabilities_have_the_model_sizes)
{
    const auto& caps = m->capabilities();
    EXPECT_EQ(static_cast<int>(caps.control_periods.size()), m->nu());
    EXPECT_EQ(static_cast<int>(caps.state_units.size()), m->nx());
    EXPECT_EQ(static_cast<int>(caps.control_units.size()), m->nu());
    EXPECT_FALSE(caps.control_metric.empty());
    EXPECT_EQ(static_cast<int>(m->state_names().size()), m->nx());
    EXPECT_EQ(static_cast<int>(m->costate_names().size()), m->nx());
    EXPECT_EQ(static_cast<int>(m->control_names().size()), m->nu());
    EXPECT_LE(m->nx(), max_model_states);
    EXPECT_LE(m->nu(), max_model_controls);
    std::vector<double> lo(m->nu()), hi(m->nu());
    m->control_bounds(lo, hi);
    for (int k = 0; k < m->nu(); ++k) {
        EXPECT_LT(lo[k], hi[k]) << m->control_names()[k];
        // A periodic control's bounds span exactly one period.
        if (caps.control_periods[k] > 0.0) {
            EXPECT_NEAR(hi[k] - lo[k], caps.control_periods[k], 1e-15);
        }
    }
}

TEST_P(conformance, hamiltonian_control_gradient_and_hessian_match_central_differences)
{
    const int nu = m->nu();
    std::vector<double> grad(nu), hess(nu * nu), grad_hi(nu), grad_lo(nu);
    for (const auto& p : points(11)) {
        m->hamiltonian_gradient_u(p.x, p.u, p.lambda, grad);
        m->hamiltonian_hessian_u(p.x, p.u, p.lambda, hess);
        for (int k = 0; k < nu; ++k) {
            auto hi = p.u, lo = p.u;
            hi[k] += fd_step;
            lo[k] -= fd_step;
            const double fd = (h_of(p, hi) - h_of(p, lo)) / (2.0 * fd_step);
            EXPECT_NEAR(grad[k], fd, fd_tolerance * std::max(1.0, std::abs(fd))) << "dH/du_" << k;
            m->hamiltonian_gradient_u(p.x, hi, p.lambda, grad_hi);
            m->hamiltonian_gradient_u(p.x, lo, p.lambda, grad_lo);
            for (int i = 0; i < nu; ++i) {
                const double fd2 = (grad_hi[i] - grad_lo[i]) / (2.0 * fd_step);
                EXPECT_NEAR(hess[i * nu + k], fd2, fd_tolerance * std::max(1.0, std::abs(fd2)))
                    << "d2H/du_" << i << "du_" << k;
            }
        }
    }
}

TEST_P(conformance, costate_dynamics_is_minus_dh_dx)
{
    const int nx = m->nx();
    std::vector<double> dl(nx);
    for (const auto& p : points(12)) {
        m->costate_dynamics(p.x, p.u, p.lambda, dl);
        for (int j = 0; j < nx; ++j) {
            auto hi = p, lo = p;
            const double h = fd_step * std::max(1.0, std::abs(p.x[j]));
            hi.x[j] += h;
            lo.x[j] -= h;
            const double fd = -(h_of(hi, p.u) - h_of(lo, p.u)) / (2.0 * h);
            EXPECT_NEAR(dl[j], fd, fd_tolerance * std::max(1.0, std::abs(fd))) << m->costate_names()[j];
        }
    }
}

TEST_P(conformance, dynamics_jacobian_matches_central_differences_where_the_model_has_one)
{
    const int nx = m->nx();
    std::vector<double> jac(nx * nx), f_hi(nx), f_lo(nx);
    int with_jacobian = 0;
    for (const auto& p : points(13)) {
        if (!m->dynamics_jacobian(p.x, p.u, jac)) continue;
        ++with_jacobian;
        for (int j = 0; j < nx; ++j) {
            auto hi = p.x, lo = p.x;
            const double h = fd_step * std::max(1.0, std::abs(p.x[j]));
            hi[j] += h;
            lo[j] -= h;
            m->dynamics(hi, p.u, f_hi);
            m->dynamics(lo, p.u, f_lo);
            for (int i = 0; i < nx; ++i) {
                const double fd = (f_hi[i] - f_lo[i]) / (2.0 * h);
                EXPECT_NEAR(jac[i * nx + j], fd, fd_tolerance * std::max(1.0, std::abs(fd)))
                    << "df_" << m->state_names()[i] << "/d" << m->state_names()[j];
            }
        }
    }
    if (with_jacobian == 0) GTEST_SKIP() << m->id() << " has no analytic df/dx (callers difference dynamics())";
}

TEST_P(conformance, steering_law_is_the_global_minimiser_of_h_over_the_admissible_set)
{
    const int nu = m->nu();
    ASSERT_LE(nu, 2) << "the brute-force oracle grids at most two controls";
    std::vector<double> lo(nu), hi(nu), law(nu), u(nu);
    m->control_bounds(lo, hi);
    for (const auto& p : points(14)) {
        m->optimal_control(p.x, p.lambda, law);
        for (int k = 0; k < nu; ++k) {
            EXPECT_GE(law[k], lo[k]) << "the law leaves the admissible set";
            EXPECT_LE(law[k], hi[k]) << "the law leaves the admissible set";
        }
        const double h_law = h_of(p, law);
        double best = std::numeric_limits<double>::infinity(), scale = 0.0;
        const int n = nu == 1 ? grid_points_1d : grid_points_2d;
        const int total = nu == 1 ? n : n * n;
        for (int g = 0; g < total; ++g) {
            u[0] = lo[0] + (hi[0] - lo[0]) * (g % n) / (n - 1);
            if (nu == 2) u[1] = lo[1] + (hi[1] - lo[1]) * (g / n) / (n - 1);
            const double h = h_of(p, u);
            best = std::min(best, h);
            scale = std::max(scale, std::abs(h));
        }
        EXPECT_LE(h_law, best + law_tolerance * std::max(1.0, scale)) << "a grid control has a lower H than the law";
    }
}

TEST_P(conformance, a_law_declared_blind_to_the_state_gives_one_control_for_every_state)
{
    if (m->capabilities().control_law_reads_state) GTEST_SKIP() << "the law reads the state (declared)";
    const int nx = m->nx(), nu = m->nu();
    const std::vector<double> nan_state(nx, std::numeric_limits<double>::quiet_NaN());
    std::vector<double> at_x(nu), at_other(nu), at_nan(nu);
    const auto pts = points(16), others = points(17);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        m->optimal_control(pts[i].x, pts[i].lambda, at_x);
        m->optimal_control(others[i].x, pts[i].lambda, at_other);
        m->optimal_control(nan_state, pts[i].lambda, at_nan);
        for (int k = 0; k < nu; ++k) {
            EXPECT_EQ(at_other[k], at_x[k]) << "the law moved with the state";
            EXPECT_EQ(at_nan[k], at_x[k]) << "the law read a NaN state";
        }
    }
}

TEST_P(conformance, dynamics_under_the_law_is_the_dynamics_at_the_laws_control)
{
    const int nx = m->nx(), nu = m->nu();
    std::vector<double> law(nu), expected(nx), fused(nx);
    auto pts = points(15);
    // NOTE: and costates where the law is at a bound or degenerate: zero, and
    // each component alone.
    for (int j = 0; j < nx; ++j) {
        sample_point p = pts[static_cast<std::size_t>(j)];
        std::fill(p.lambda.begin(), p.lambda.end(), 0.0);
        pts.push_back(p);
        p.lambda[static_cast<std::size_t>(j)] = 1.0;
        pts.push_back(p);
        p.lambda[static_cast<std::size_t>(j)] = -1.0;
        pts.push_back(p);
    }
    for (const auto& p : pts) {
        m->optimal_control(p.x, p.lambda, law);
        m->dynamics(p.x, law, expected);
        m->dynamics_under_law(p.x, p.lambda, fused);
        double scale = 1.0;
        for (double v : expected) scale = std::max(scale, std::abs(v));
        for (int j = 0; j < nx; ++j)
            EXPECT_NEAR(fused[j], expected[j], fused_law_tolerance * scale)
                << m->state_names()[j] << "' at the law's control " << law[0];
    }
}

TEST_P(conformance, control_distance_is_a_distance_blind_to_whole_periods)
{
    const int nu = m->nu();
    const auto& periods = m->capabilities().control_periods;
    const auto pts = points(15);
    for (std::size_t s = 0; s + 1 < pts.size(); ++s) {
        const auto& a = pts[s].u;
        const auto& b = pts[s + 1].u;
        EXPECT_EQ(m->control_distance(pts[s].x, a, a), 0.0);
        EXPECT_GE(m->control_distance(pts[s].x, a, b), 0.0);
        EXPECT_NEAR(m->control_distance(pts[s].x, a, b), m->control_distance(pts[s].x, b, a), 1e-15);
        auto shifted = a;
        for (int k = 0; k < nu; ++k) shifted[k] += periods[k];
        EXPECT_NEAR(m->control_distance(pts[s].x, shifted, a), 0.0, 1e-14) << "a whole period is no difference";
    }
}

TEST_P(conformance, geometry_round_trips_and_its_velocity_is_the_rate_of_its_position)
{
    if (!m->capabilities().geometry) GTEST_SKIP() << m->id() << " declares no geometry";
    const int nx = m->nx();
    std::vector<double> back(nx), f(nx), hi(nx), lo(nx);
    for (const auto& p : points(16)) {
        const cartesian_state c = m->to_cartesian(p.x);
        m->from_cartesian(c, p.x, back);
        for (int j = 0; j < nx; ++j)
            EXPECT_NEAR(back[j], p.x[j], round_trip_tolerance * std::max(1.0, std::abs(p.x[j])))
                << m->state_names()[j];
        // d position / dt along f = velocity (kinematics of the coordinates).
        m->dynamics(p.x, p.u, f);
        for (int j = 0; j < nx; ++j) {
            hi[j] = p.x[j] + fd_step * f[j];
            lo[j] = p.x[j] - fd_step * f[j];
        }
        const Eigen::Vector3d rate = (m->to_cartesian(hi).position - m->to_cartesian(lo).position) / (2.0 * fd_step);
        EXPECT_LT((rate - c.velocity).norm(), fd_tolerance * std::max(1.0, c.velocity.norm()));
    }
}

TEST_P(conformance, kepler_invariants_hold_with_the_thrust_off)
{
    const auto& d = GetParam();
    if (d.unpowered.empty()) GTEST_SKIP() << d.id << " registers no thrust-off parameters";
    if (!m->capabilities().geometry) GTEST_SKIP() << d.id << " declares no geometry";
    const auto kepler = make_model(d.id, d.unpowered);
    const int nx = kepler->nx(), nu = kepler->nu();
    std::vector<double> ul(nu), uh(nu), u(nu);
    kepler->control_bounds(ul, uh);
    for (int k = 0; k < nu; ++k) u[k] = 0.5 * (ul[k] + uh[k]);
    integrator_settings s;
    s.kind = integrator_kind::odeint_rkf78;
    s.rel_tol = 1e-12;
    s.abs_tol = 1e-14;
    const auto integ = make_integrator(s);
    const rhs_function rhs = [&](double, std::span<const double> x, std::span<double> dx) { kepler->dynamics(x, u, dx); };
    for (const auto& p : points(17)) {
        const cartesian_state c0 = kepler->to_cartesian(p.x);
        // NOTE: canonical units, mu = 1: a bound orbit's period is 2 pi a^1.5.
        const double energy0 = 0.5 * c0.velocity.squaredNorm() - 1.0 / c0.position.norm();
        if (!(energy0 < 0.0)) continue;
        const double period = 2.0 * units::pi * std::pow(-0.5 / energy0, 1.5);
        const std::vector<double> times{0.0, 0.5 * period, period};
        const integration_result r = integ->integrate(rhs, p.x, times);
        ASSERT_TRUE(r.success) << r.message;
        const Eigen::Vector3d h0 = c0.position.cross(c0.velocity);
        for (Eigen::Index row = 1; row < r.y.rows(); ++row) {
            std::vector<double> x(nx);
            for (int j = 0; j < nx; ++j) x[j] = r.y(row, j);
            const cartesian_state c = kepler->to_cartesian(x);
            const double energy = 0.5 * c.velocity.squaredNorm() - 1.0 / c.position.norm();
            EXPECT_NEAR(energy, energy0, invariant_tolerance * std::abs(energy0));
            EXPECT_LT((c.position.cross(c.velocity) - h0).norm(), invariant_tolerance * h0.norm());
        }
        // After one period the orbit closes. NOTE: relative to the semi-major
        // axis, the size of the orbit the error is made along (measured: 1e-10 to
        // 2.5e-9 of a, the largest on an a = 69 DU orbit sampled near escape).
        std::vector<double> xf(nx);
        for (int j = 0; j < nx; ++j) xf[j] = r.y(2, j);
        const double closure = (kepler->to_cartesian(xf).position - c0.position).norm();
        EXPECT_LT(closure, 1e-8 * (-0.5 / energy0)) << "E = " << energy0;
    }
}

INSTANTIATE_TEST_SUITE_P(every_registered_model, conformance, ::testing::ValuesIn(registered_models()),
                         [](const ::testing::TestParamInfo<model_description>& info) {
                             std::string name = info.param.id;
                             std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
                             return name;
                         });

} // namespace
