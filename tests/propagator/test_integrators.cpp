// Every integrator (Boost.Odeint and SUNDIALS families) runs the same test
// bodies, as Boost.Odeint runs one test over all its steppers: Kepler orbits
// close after one period and keep their energy and angular momentum, output
// times are never stepped over when node_to_node is set, max_step is
// honoured, and failures come back as values.

#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/propagator/integrator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace {

using namespace ocpaudit;

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr double mu = 1.0;
constexpr int kepler_outputs = 40;

std::string kind_name(integrator_kind kind)
{
    std::string name = to_string(kind);
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
}

/// A Keplerian orbit with a = 1 (period 2 pi) started at periapsis.
struct orbit {
    const char* name;
    double e;
    [[nodiscard]] std::array<double, 4> start() const
    {
        const double rp = 1.0 - e;
        return {rp, 0.0, 0.0, std::sqrt(mu * (1.0 + e) / rp)};
    }
};
constexpr std::array<orbit, 2> orbits{{{"circular", 0.0}, {"eccentric", 0.3}}};

double energy(std::span<const double> x) { return 0.5 * (x[2] * x[2] + x[3] * x[3]) - mu / x[0]; }
double angular_momentum(std::span<const double> x) { return x[0] * x[3]; }

rhs_function kepler_rhs()
{
    return [m = sail2d_polar(0.0, mu)](double, std::span<const double> y, std::span<double> dydt) {
        const std::array<double, 1> u{0.0};
        m.dynamics(y, u, dydt);
    };
}

// NOTE: closure after one period at rel_tol = 1e-11, abs_tol = 1e-12. The
// tolerance is local (per step); the global error is the sum of the steps'
// errors, amplified along-track on the eccentric orbit by the shear of
// Keplerian motion. Measured worst closures (eccentric orbit): odeint
// 2.3e-11 (rkf78), CVODE 2.4e-9 (Adams), ARKODE 6.7e-9 stepping node to node
// and 4.0e-8 with dense output, whose degree-5 Hermite interpolant is the
// limit there. The bounds leave a 4-40x margin: a wrong coefficient or a
// misapplied tolerance costs orders of magnitude more.
double closure_tolerance(integrator_kind kind, bool node_to_node)
{
    switch (kind) {
    case integrator_kind::cvode_adams:
    case integrator_kind::cvode_bdf:
    case integrator_kind::arkode_erk8:
        return node_to_node ? 3e-8 : 1.5e-7;
    default:
        return 1e-9;
    }
}

using kepler_param = std::tuple<integrator_kind, bool>;

class kepler : public ::testing::TestWithParam<kepler_param> {};

TEST_P(kepler, closes_after_one_period_and_keeps_its_invariants)
{
    const auto [kind, node_to_node] = GetParam();
    integrator_settings s;
    s.kind = kind;
    s.node_to_node = node_to_node;
    s.rel_tol = 1e-11;
    s.abs_tol = 1e-12;
    const auto integ = make_integrator(s);
    EXPECT_EQ(integ->settings().kind, kind);
    const Eigen::VectorXd t = lgl_times(kepler_outputs, 0.0, two_pi);
    for (const orbit& o : orbits) {
        const std::array<double, 4> x0 = o.start();
        const integration_result r = integ->integrate(kepler_rhs(), x0, std::span(t.data(), t.size()));
        ASSERT_TRUE(r.success) << o.name << ": " << r.message;
        EXPECT_TRUE(r.message.empty());
        const Eigen::RowVector4d xf = r.y.row(kepler_outputs - 1);
        const double closure = std::max({std::abs(xf(0) - x0[0]), std::abs(xf(1) - two_pi),
                                         std::abs(xf(2) - x0[2]), std::abs(xf(3) - x0[3])});
        EXPECT_LE(closure, closure_tolerance(kind, node_to_node)) << o.name;
        const double e0 = energy(x0), h0 = angular_momentum(x0);
        double drift = 0.0;
        for (int i = 0; i < kepler_outputs; ++i) {
            const std::array<double, 4> x{r.y(i, 0), r.y(i, 1), r.y(i, 2), r.y(i, 3)};
            drift = std::max({drift, std::abs(energy(x) - e0), std::abs(angular_momentum(x) - h0)});
        }
        EXPECT_LE(drift, closure_tolerance(kind, node_to_node)) << o.name << ": energy / angular momentum drift";
        EXPECT_GT(r.stats.steps, 0);
        EXPECT_GE(r.stats.rhs_calls, r.stats.steps);
        std::printf("[ figures  ] %-22s %-9s node_to_node=%d closure=%.2e drift=%.2e steps=%ld rhs=%ld\n",
                    to_string(kind), o.name, node_to_node ? 1 : 0, closure, drift, r.stats.steps, r.stats.rhs_calls);
    }
}

INSTANTIATE_TEST_SUITE_P(all, kepler,
                         ::testing::Combine(::testing::ValuesIn(all_integrator_kinds()), ::testing::Bool()),
                         [](const auto& info) {
                             return kind_name(std::get<0>(info.param))
                                    + (std::get<1>(info.param) ? "_node_to_node" : "_dense");
                         });

class every_integrator : public ::testing::TestWithParam<integrator_kind> {};

// NOTE: an integrator forms t + dt itself; the last step's end may round one
// ulp past the output time it was cut to reach.
constexpr double output_time_ulps = 4.0;

/// y' = max(0, t - t1): zero up to t1, a kink (continuous) after it.
rhs_function kink_at(double t1, double t_last, long& calls_past_end)
{
    return [t1, t_last, &calls_past_end](double t, std::span<const double>, std::span<double> dydt) {
        if (t > t_last + output_time_ulps * std::numeric_limits<double>::epsilon() * t_last) ++calls_past_end;
        dydt[0] = std::max(0.0, t - t1);
    };
}

TEST_P(every_integrator, node_to_node_never_steps_over_an_output)
{
    // An integrator that stops at t1 sees only zero derivatives before it
    // reports y(t1), which is then y0 bit for bit; one that steps past t1 and
    // interpolates mixes in the derivatives after the kink.
    constexpr double t1 = 0.7, t2 = 1.9;
    long calls_past_end = 0;
    integrator_settings s;
    s.kind = GetParam();
    s.node_to_node = true;
    const auto integ = make_integrator(s);
    const std::array<double, 1> y0{3.0};
    const std::array<double, 3> times{0.0, t1, t2};
    const integration_result r = integ->integrate(kink_at(t1, t2, calls_past_end), y0, times);
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_EQ(r.y(0, 0), 3.0);
    EXPECT_EQ(r.y(1, 0), 3.0) << "y(t1) saw the rhs after t1";
    // NOTE: y is a quadratic after t1, integrated exactly by every method of
    // order >= 2 up to the tolerance 1e-11 relative to |y| ~ 4.
    EXPECT_NEAR(r.y(2, 0), 3.0 + 0.5 * (t2 - t1) * (t2 - t1), 1e-9);
    EXPECT_EQ(calls_past_end, 0) << "the rhs was evaluated past the last output time";
}

TEST(dense_output, cvode_without_stop_times_does_step_over_outputs)
{
    // The oracle above can fail: CVODE in plain CV_NORMAL mode takes steps
    // past t1 and interpolates y(t1) back from them.
    constexpr double t1 = 0.7, t2 = 1.9;
    long calls_past_end = 0;
    integrator_settings s;
    s.kind = integrator_kind::cvode_adams;
    s.node_to_node = false;
    const std::array<double, 1> y0{3.0};
    const std::array<double, 3> times{0.0, t1, t2};
    const integration_result r = make_integrator(s)->integrate(kink_at(t1, t2, calls_past_end), y0, times);
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_NE(r.y(1, 0), 3.0);
    EXPECT_GT(calls_past_end, 0);
}

TEST_P(every_integrator, honours_max_step)
{
    integrator_settings s;
    s.kind = GetParam();
    s.max_step = two_pi / 200.0;
    const auto integ = make_integrator(s);
    const std::array<double, 2> times{0.0, two_pi};
    const integration_result r = integ->integrate(kepler_rhs(), orbits[0].start(), times);
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_GE(r.stats.steps, 200) << "steps of at most span / 200 over the span";
    // Without the limit these tolerances take far fewer steps, so the limit is what bound them.
    s.max_step = 0.0;
    const integration_result free = make_integrator(s)->integrate(kepler_rhs(), orbits[0].start(), times);
    ASSERT_TRUE(free.success) << free.message;
    EXPECT_LT(free.stats.steps, 200);
}

TEST_P(every_integrator, blow_up_is_a_failure_value)
{
    // y' = y^2, y(0) = 1: y = 1 / (1 - t) blows up at t = 1.
    const rhs_function blow_up = [](double, std::span<const double> y, std::span<double> dydt) {
        dydt[0] = y[0] * y[0];
    };
    integrator_settings s;
    s.kind = GetParam();
    const std::array<double, 1> y0{1.0};
    const std::array<double, 3> times{0.0, 0.5, 2.0};
    integration_result r;
    ASSERT_NO_THROW(r = make_integrator(s)->integrate(blow_up, y0, times));
    EXPECT_FALSE(r.success);
    EXPECT_FALSE(r.message.empty());
    EXPECT_NEAR(r.y(1, 0), 2.0, 1e-8) << "the output before the blow-up stays valid";
    EXPECT_TRUE(std::isnan(r.y(2, 0)));
    std::printf("[ message  ] %s: %s\n", to_string(GetParam()), r.message.c_str());
}

TEST_P(every_integrator, non_finite_rhs_is_a_failure_value)
{
    const rhs_function poisoned = [](double t, std::span<const double> y, std::span<double> dydt) {
        dydt[0] = t < 0.5 ? -y[0] : std::numeric_limits<double>::quiet_NaN();
    };
    integrator_settings s;
    s.kind = GetParam();
    const std::array<double, 1> y0{1.0};
    const std::array<double, 3> times{0.0, 0.25, 1.0};
    integration_result r;
    ASSERT_NO_THROW(r = make_integrator(s)->integrate(poisoned, y0, times));
    EXPECT_FALSE(r.success);
    EXPECT_FALSE(r.message.empty());
    EXPECT_NEAR(r.y(1, 0), std::exp(-0.25), 1e-9);
    EXPECT_TRUE(std::isnan(r.y(2, 0)));
}

TEST_P(every_integrator, throwing_rhs_is_a_failure_value)
{
    const rhs_function throwing = [](double t, std::span<const double> y, std::span<double> dydt) {
        if (t > 0.5) throw std::runtime_error("model left its domain");
        dydt[0] = -y[0];
    };
    integrator_settings s;
    s.kind = GetParam();
    const std::array<double, 1> y0{1.0};
    const std::array<double, 2> times{0.0, 1.0};
    integration_result r;
    ASSERT_NO_THROW(r = make_integrator(s)->integrate(throwing, y0, times));
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.message.find("model left its domain"), std::string::npos) << r.message;
    EXPECT_TRUE(std::isnan(r.y(1, 0)));
}

TEST_P(every_integrator, single_output_time_returns_the_initial_state)
{
    integrator_settings s;
    s.kind = GetParam();
    const std::array<double, 2> y0{1.0, 2.0};
    const std::array<double, 1> times{0.0};
    const integration_result r = make_integrator(s)->integrate(kepler_rhs(), y0, times);
    EXPECT_TRUE(r.success);
    EXPECT_EQ(r.y(0, 1), 2.0);
}

TEST_P(every_integrator, unordered_times_are_a_failure_value)
{
    integrator_settings s;
    s.kind = GetParam();
    const std::array<double, 1> y0{1.0};
    const std::array<double, 3> times{0.0, 1.0, 1.0};
    const integration_result r = make_integrator(s)->integrate(kepler_rhs(), y0, times);
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.message.find("ascending"), std::string::npos) << r.message;
}

TEST_P(every_integrator, name_round_trips)
{
    EXPECT_EQ(integrator_kind_from_string(to_string(GetParam())), GetParam());
}

INSTANTIATE_TEST_SUITE_P(all, every_integrator, ::testing::ValuesIn(all_integrator_kinds()),
                         [](const auto& info) { return kind_name(info.param); });

TEST(make_integrator, rejects_bad_settings)
{
    integrator_settings s;
    s.rel_tol = 0.0;
    EXPECT_THROW((void)make_integrator(s), std::invalid_argument);
    s = {};
    s.abs_tol = -1e-9;
    EXPECT_THROW((void)make_integrator(s), std::invalid_argument);
    s = {};
    s.max_step = -1.0;
    EXPECT_THROW((void)make_integrator(s), std::invalid_argument);
    EXPECT_FALSE(integrator_kind_from_string("rk4").has_value());
}

} // namespace
