// Control interpolants against exactness oracles: each reproduces (to
// rounding) the function class it must be exact on, hits node values
// bit-for-bit, and clamps outside the phase.

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/propagator/interpolant.hpp"
#include "ocpaudit/propagator/interpolant_cache.hpp"
#include "piecewise_chebyshev.hpp"
#include "sail_flyby_phase.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace {

using namespace ocpaudit;

constexpr double eps = std::numeric_limits<double>::epsilon();

/// p(t) = sum c_k t^k by Horner.
double horner(const Eigen::VectorXd& c, double t)
{
    double p = 0.0;
    for (Eigen::Index k = c.size() - 1; k >= 0; --k) p = p * t + c(k);
    return p;
}

/// Strictly increasing nodes on [t0, t0 + n - 1] with spacings in [0.5, 1.5]
/// (a bounded mesh ratio keeps the spline system well conditioned).
Eigen::VectorXd random_nodes(int n, std::mt19937_64& rng, double t0 = 0.25)
{
    std::uniform_real_distribution<double> gap(0.5, 1.5);
    Eigen::VectorXd t(n);
    t(0) = t0;
    for (int i = 1; i < n; ++i) t(i) = t(i - 1) + gap(rng);
    return t;
}

class lagrange_degree : public ::testing::TestWithParam<int> {};

TEST_P(lagrange_degree, exact_on_polynomials_below_node_count)
{
    const int n = GetParam();
    constexpr int components = 3;
    // LGL nodes on [0, 1]; the polynomials are in t itself, so the node data are
    // exact samples and no mapping error enters.
    const Eigen::VectorXd t = ocpaudit::lgl_times(n, 0.0, 1.0);
    std::mt19937_64 rng(42u + static_cast<unsigned>(n));
    std::uniform_real_distribution<double> coef(-1.0, 1.0), where(0.0, 1.0);
    Eigen::MatrixXd c(n, components), values(n, components);
    for (int k = 0; k < components; ++k)
        for (int j = 0; j < n; ++j) c(j, k) = coef(rng);
    for (int k = 0; k < components; ++k)
        for (int i = 0; i < n; ++i) values(i, k) = horner(c.col(k), t(i));
    const barycentric_lagrange lagrange(t, values);

    // NOTE: Higham (IMA J. Numer. Anal. 24, 2004): the second barycentric form
    // errs by at most ((3n + 4) Lambda_n) eps max|f| on nodes with Lebesgue
    // constant Lambda_n; for LGL, Lambda_n <= (2/pi) log(n) + 1. The node
    // values and the reference carry Horner's 2n ulps of sum |c_k| >= max|p|,
    // amplified by Lambda_n on the node side.
    const double lebesgue = 2.0 / std::numbers::pi * std::log(static_cast<double>(n)) + 1.0;
    Eigen::VectorXd probe(200);
    for (Eigen::Index i = 0; i < probe.size(); ++i) probe(i) = where(rng);
    const Eigen::MatrixXd many = lagrange.evaluate_many(probe);
    for (int k = 0; k < components; ++k) {
        const double bound = c.col(k).cwiseAbs().sum();
        const double tol = ((3.0 * n + 4.0) * lebesgue + 2.0 * n * (lebesgue + 1.0)) * eps * bound;
        for (Eigen::Index i = 0; i < probe.size(); ++i) {
            std::array<double, components> out{};
            lagrange.evaluate(probe(i), out);
            const double exact = horner(c.col(k), probe(i));
            EXPECT_NEAR(out[k], exact, tol) << "component " << k << " at t = " << probe(i);
            EXPECT_NEAR(many(i, k), out[k], 2.0 * tol) << "evaluate_many vs evaluate at t = " << probe(i);
        }
    }
    // Exact at the nodes, both ways.
    const Eigen::MatrixXd at_nodes = lagrange.evaluate_many(t);
    for (int i = 0; i < n; ++i) {
        std::array<double, components> out{};
        lagrange.evaluate(t(i), out);
        for (int k = 0; k < components; ++k) {
            EXPECT_EQ(out[k], values(i, k)) << "node " << i;
            EXPECT_EQ(at_nodes(i, k), values(i, k)) << "node " << i;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(nodes, lagrange_degree, ::testing::Values(2, 3, 5, 10, 20, 40, 60));

TEST(barycentric_lagrange, rejects_malformed_nodes)
{
    EXPECT_THROW(barycentric_lagrange(Eigen::Vector3d(0.0, 1.0, 1.0), Eigen::MatrixXd::Zero(3, 1)),
                 std::invalid_argument);
    EXPECT_THROW(barycentric_lagrange(Eigen::Vector3d(0.0, 1.0, 2.0), Eigen::MatrixXd::Zero(2, 1)),
                 std::invalid_argument);
}

/// A sail phase on LGL nodes with random controls and costates: the
/// interpolants only need its shape.
phase random_phase(int n, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> angle(-1.2, 1.2), lam(-10.0, 10.0), r(0.9, 1.6);
    phase ph;
    ph.name = "test";
    ph.time = lgl_times(n, 0.3, 2.9);
    ph.states.resize(n, 4);
    ph.controls.resize(n, 1);
    ph.costates = Eigen::MatrixXd(n, 4);
    for (int i = 0; i < n; ++i) {
        ph.states.row(i) << r(rng), 0.1 * i, 0.05, 1.0 / std::sqrt(ph.states(i, 0));
        ph.controls(i, 0) = angle(rng);
        for (int j = 0; j < 4; ++j) (*ph.costates)(i, j) = lam(rng);
    }
    return ph;
}

class every_interpolant : public ::testing::TestWithParam<interpolant_kind> {};

TEST_P(every_interpolant, hits_node_values_exactly)
{
    const sail2d_polar m(0.17, 1.0);
    const phase ph = random_phase(15, 7);
    const auto u = make_control_interpolant(GetParam(), ph, m);
    ASSERT_EQ(u->kind(), GetParam());
    for (Eigen::Index i = 0; i < ph.nodes(); ++i) {
        const std::array<double, 4> x{ph.states(i, 0), ph.states(i, 1), ph.states(i, 2), ph.states(i, 3)};
        std::array<double, 1> out{};
        u->evaluate(ph.time(i), x, out);
        double expected = ph.controls(i, 0);
        if (GetParam() == interpolant_kind::steering) {
            // The steering interpolant's node value is the law at the node's costates.
            const std::array<double, 4> lambda{(*ph.costates)(i, 0), (*ph.costates)(i, 1), (*ph.costates)(i, 2),
                                               (*ph.costates)(i, 3)};
            std::array<double, 1> law{};
            m.optimal_control(x, lambda, law);
            expected = law[0];
        }
        EXPECT_EQ(out[0], expected) << "node " << i;
    }
}

TEST_P(every_interpolant, clamps_to_end_values_outside_the_phase)
{
    const sail2d_polar m(0.17, 1.0);
    const phase ph = random_phase(9, 8);
    const auto u = make_control_interpolant(GetParam(), ph, m);
    const std::array<double, 4> x{1.0, 0.0, 0.0, 1.0};
    std::array<double, 1> before{}, first{}, after{}, last{};
    u->evaluate(ph.t0() - 0.5, x, before);
    u->evaluate(ph.t0(), x, first);
    u->evaluate(ph.tf() + 0.5, x, after);
    u->evaluate(ph.tf(), x, last);
    EXPECT_EQ(before[0], first[0]);
    EXPECT_EQ(after[0], last[0]);
}

// dynamics() is the right-hand side every propagation of the states calls.
// Oracle: m.dynamics at evaluate()'s control, bit for bit, except the steering
// law's, which the planar sail computes from the law's tangent: within a few
// ulp of each O(1) term (the fused_law_tolerance of the model conformance test).
TEST_P(every_interpolant, dynamics_is_the_models_at_the_interpolated_control)
{
    constexpr double fused_law_tolerance = 1e-14;
    const sail2d_polar m(0.17, 1.0);
    const phase ph = random_phase(15, 9);
    const auto u = make_control_interpolant(GetParam(), ph, m);
    std::mt19937_64 rng(3u);
    std::uniform_real_distribution<double> when(ph.t0() - 0.1, ph.tf() + 0.1), wobble(-0.05, 0.05);
    for (int i = 0; i < 500; ++i) {
        const double t = i < ph.nodes() ? ph.time(i) : when(rng);
        const std::array<double, 4> x{1.0 + wobble(rng), wobble(rng), wobble(rng), 1.0 + wobble(rng)};
        std::array<double, 1> control{};
        std::array<double, 4> expected{}, got{};
        u->evaluate(t, x, control);
        m.dynamics(x, control, expected);
        u->dynamics(m, t, x, got);
        for (int j = 0; j < 4; ++j) {
            if (GetParam() == interpolant_kind::steering) {
                EXPECT_NEAR(got[j], expected[j], fused_law_tolerance * std::max(1.0, std::abs(expected[j])))
                    << "component " << j << " at t = " << t;
            } else {
                EXPECT_EQ(got[j], expected[j]) << "component " << j << " at t = " << t;
            }
        }
    }
}

TEST_P(every_interpolant, name_round_trips)
{
    EXPECT_EQ(interpolant_kind_from_string(to_string(GetParam())), GetParam());
}

INSTANTIATE_TEST_SUITE_P(kinds, every_interpolant, ::testing::ValuesIn(all_interpolant_kinds()),
                         [](const auto& info) {
                             std::string name = to_string(info.param);
                             for (char& ch : name)
                                 if (ch == '-') ch = '_';
                             return name;
                         });

/// Max error of an interpolant kind on data f at nodes, probed between them.
template <class F>
double max_error(interpolant_kind kind, const Eigen::VectorXd& t, F f, std::mt19937_64& rng)
{
    const sail2d_polar m(0.17, 1.0);
    phase ph;
    ph.time = t;
    ph.states = Eigen::MatrixXd::Zero(t.size(), 4);
    ph.states.col(0).setOnes(); // r = 1: a state in the model's domain (r > 0); the controls are what is probed
    ph.controls.resize(t.size(), 1);
    for (Eigen::Index i = 0; i < t.size(); ++i) ph.controls(i, 0) = f(t(i));
    const auto u = make_control_interpolant(kind, ph, m);
    std::uniform_real_distribution<double> where(t(0), t(t.size() - 1));
    double worst = 0.0;
    const std::array<double, 4> x{1.0, 0.0, 0.0, 0.0};
    for (int i = 0; i < 500; ++i) {
        const double s = where(rng);
        std::array<double, 1> out{};
        u->evaluate(s, x, out);
        worst = std::max(worst, std::abs(out[0] - f(s)));
    }
    return worst;
}

TEST(piecewise_interpolants, linear_and_pchip_exact_on_linear_data)
{
    std::mt19937_64 rng(11);
    for (const int n : {4, 9, 40}) {
        const Eigen::VectorXd t = random_nodes(n, rng);
        const auto line = [](double s) { return 0.7 - 1.3 * s; };
        // NOTE: a few roundings of values of size |0.7| + 1.3 max t.
        const double tol = 8.0 * eps * (0.7 + 1.3 * t(n - 1));
        EXPECT_LE(max_error(interpolant_kind::linear, t, line, rng), tol) << n << " nodes";
        EXPECT_LE(max_error(interpolant_kind::pchip, t, line, rng), tol) << n << " nodes";
        EXPECT_LE(max_error(interpolant_kind::cubic_spline, t, line, rng), 4.0 * n * tol) << n << " nodes";
    }
}

TEST(piecewise_interpolants, not_a_knot_spline_exact_on_cubics)
{
    std::mt19937_64 rng(12);
    for (const int n : {4, 5, 10, 40}) {
        const Eigen::VectorXd t = random_nodes(n, rng);
        const double a = t(n - 1);
        const auto cubic = [a](double s) {
            const double z = s / a; // keeps values O(1) on the whole interval
            return 0.3 - 1.1 * z + 2.0 * z * z - 1.7 * z * z * z;
        };
        // NOTE: the slope system has mesh ratio <= 3 and is diagonally dominant
        // in its interior rows, so its solve loses O(n) ulps; Hermite evaluation
        // adds a few. Values and slopes are O(5).
        const double tol = 16.0 * n * eps * 5.0;
        EXPECT_LE(max_error(interpolant_kind::cubic_spline, t, cubic, rng), tol) << n << " nodes";
    }
    // The spline is not exact on quartics: the oracle can fail.
    const Eigen::VectorXd t = random_nodes(10, rng);
    const double a = t(9);
    EXPECT_GT(max_error(interpolant_kind::cubic_spline, t, [a](double s) { return std::pow(s / a, 4); }, rng), 1e-6);
}

TEST(piecewise_interpolants, spline_on_three_and_two_nodes)
{
    std::mt19937_64 rng(13);
    const Eigen::VectorXd t3 = random_nodes(3, rng), t2 = random_nodes(2, rng);
    const auto parabola = [](double s) { return 1.0 + 0.5 * s - 0.25 * s * s; };
    const auto line = [](double s) { return 1.0 - 0.5 * s; };
    EXPECT_LE(max_error(interpolant_kind::cubic_spline, t3, parabola, rng), 64.0 * eps);
    EXPECT_LE(max_error(interpolant_kind::cubic_spline, t2, line, rng), 16.0 * eps);
}

// The law at the costates' series (piecewise_chebyshev of their Lagrange
// polynomial, which test_piecewise_chebyshev.cpp holds to that polynomial) and
// the given state, bit for bit.
TEST(steering_interpolant, is_the_law_at_the_costate_series_and_the_given_state)
{
    const sail2d_polar m(0.17, 1.0);
    const phase ph = random_phase(12, 9);
    const auto u = make_control_interpolant(interpolant_kind::steering, ph, m);
    const detail::piecewise_chebyshev lambda(ph.time, *ph.costates, phase_polynomial(ph, *ph.costates));
    std::mt19937_64 rng(10);
    std::uniform_real_distribution<double> where(ph.t0(), ph.tf());
    for (int i = 0; i < 100; ++i) {
        const double t = where(rng);
        const std::array<double, 4> x{1.1, 0.2, 0.01, 0.95};
        std::array<double, 4> l{};
        lambda.evaluate(t, l);
        std::array<double, 1> expected{}, out{};
        m.optimal_control(x, l, expected);
        u->evaluate(t, x, out);
        EXPECT_EQ(out[0], expected[0]) << "t = " << t;
    }
}

TEST(make_control_interpolant, rejects_phases_that_do_not_fit)
{
    const sail2d_polar m(0.17, 1.0);
    phase no_costates = random_phase(8, 1);
    no_costates.costates.reset();
    EXPECT_THROW((void)make_control_interpolant(interpolant_kind::steering, no_costates, m), input_error);
    EXPECT_THROW((void)make_control_interpolant(interpolant_kind::pchip, random_phase(3, 2), m), input_error);
    phase wrong_controls = random_phase(8, 3);
    wrong_controls.controls = Eigen::MatrixXd::Zero(8, 2);
    EXPECT_THROW((void)make_control_interpolant(interpolant_kind::linear, wrong_controls, m), input_error);
    phase unordered = random_phase(8, 4);
    unordered.time(3) = unordered.time(2);
    EXPECT_THROW((void)make_control_interpolant(interpolant_kind::lagrange, unordered, m), input_error);
    try {
        (void)make_control_interpolant(interpolant_kind::steering, no_costates, m);
    } catch (const input_error& e) {
        EXPECT_NE(std::string(e.what()).find("costates"), std::string::npos) << e.what();
    }
}

// The Lagrange and steering interpolants memoise by time (a Runge-Kutta step's
// stages repeat times). Oracle: a fresh interpolant asked once per time. Every
// answer, repeated or not, within the memo's reach or beyond it, at a repeated
// time with a different state, must be the fresh one bit for bit.
TEST(interpolant_memo, repeated_times_give_the_fresh_answer_bit_for_bit)
{
    const sail2d_polar m(0.1, 1.0);
    const phase ph = ocpaudit::testing::make_sail_flyby_phase(m, 40);
    std::mt19937_64 rng(7u);
    std::uniform_real_distribution<double> where(ph.t0(), ph.tf()), wobble(-0.05, 0.05);
    std::vector<double> times;
    for (int i = 0; i < 40; ++i) times.push_back(where(rng));
    // Revisit each time 1, 5, 15, 16, 17 and 30 evaluations later: inside and past a 16-entry memo.
    std::vector<double> asked;
    for (std::size_t i = 0; i < times.size(); ++i) {
        asked.push_back(times[i]);
        for (std::size_t back : {1u, 5u, 15u, 16u, 17u, 30u})
            if (i >= back) asked.push_back(times[i - back]);
    }
    asked.push_back(ph.t0());
    asked.push_back(ph.t0());
    asked.push_back(ph.tf() + 1.0); // clamped: the end's value, twice
    asked.push_back(ph.tf() + 1.0);
    for (auto kind : {interpolant_kind::lagrange, interpolant_kind::steering}) {
        const auto memoised = make_control_interpolant(kind, ph, m);
        for (std::size_t i = 0; i < asked.size(); ++i) {
            std::array<double, 4> x{1.0 + wobble(rng), wobble(rng), wobble(rng), 1.0 + wobble(rng)};
            std::array<double, 1> u{}, fresh_u{};
            memoised->evaluate(asked[i], x, u);
            make_control_interpolant(kind, ph, m)->evaluate(asked[i], x, fresh_u);
            ASSERT_EQ(std::bit_cast<std::uint64_t>(u[0]), std::bit_cast<std::uint64_t>(fresh_u[0]))
                << to_string(kind) << " at evaluation " << i << ", t = " << asked[i];
        }
    }
}

// An audit makes each phase's reconstruction once (interpolant_cache). Oracle:
// the same object for the same phase and kind, another for another phase or
// kind, answers equal to a fresh interpolant's, and a failed make keeps nothing.
TEST(interpolant_cache, makes_each_phase_and_kind_once)
{
    const sail2d_polar m(0.1, 1.0);
    const phase a = ocpaudit::testing::make_sail_flyby_phase(m, 16);
    const phase b = a; // equal data, another phase object
    phase no_costates = a;
    no_costates.costates.reset();
    interpolant_cache cache(m);
    const control_interpolant& steer = cache.get(a, interpolant_kind::steering);
    EXPECT_EQ(&steer, &cache.get(a, interpolant_kind::steering));
    EXPECT_NE(&steer, &cache.get(a, interpolant_kind::lagrange));
    EXPECT_NE(&steer, &cache.get(b, interpolant_kind::steering));
    EXPECT_EQ(cache.get(a, interpolant_kind::pchip).kind(), interpolant_kind::pchip);
    EXPECT_THROW((void)cache.get(no_costates, interpolant_kind::steering), input_error);
    EXPECT_THROW((void)cache.get(no_costates, interpolant_kind::steering), input_error) << "nothing was kept";
    EXPECT_EQ(cache.get(no_costates, interpolant_kind::linear).kind(), interpolant_kind::linear);
    EXPECT_EQ(&steer, &cache.get(a, interpolant_kind::steering)) << "earlier entries survive later ones";
    const std::array<double, 4> x{1.1, 0.02, 0.01, 0.95};
    std::array<double, 1> u{}, fresh{};
    const double t = 0.37 * (a.t0() + a.tf());
    steer.evaluate(t, x, u);
    make_control_interpolant(interpolant_kind::steering, a, m)->evaluate(t, x, fresh);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(u[0]), std::bit_cast<std::uint64_t>(fresh[0]));
}

} // namespace
