// The odeint integrators run on inline_state and inline_state_algebra up to
// inline_state_capacity and on std::vector and range_algebra past it. Both must
// give the same bits: the algebra applies odeint's operations element by element
// in index order (a scale_sum two elements at a time, one per SSE2 lane).

#include "inline_state.hpp"

#include "ocpaudit/propagator/integrator.hpp"

#include <boost/numeric/odeint.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <span>
#include <vector>

namespace {

using namespace ocpaudit;
namespace odeint = boost::numeric::odeint;
using detail::inline_state;
using detail::inline_state_algebra;

/// A chain of nonlinear pendulums, each coupled to the next: every component
/// depends on others, so a wrong lane or a wrong element order changes the bits.
struct pendulum_chain {
    template <class State>
    void operator()(const State& x, State& dxdt, double t) const
    {
        const std::size_t n = x.size();
        for (std::size_t i = 0; i < n; ++i) {
            const double next = x[(i + 1) % n];
            dxdt[i] = -std::sin(x[i]) + 0.3 * std::cos(t) * next + 0.01 * static_cast<double>(i);
        }
    }
};

template <class State>
State initial_state(std::size_t n)
{
    State x(n);
    for (std::size_t i = 0; i < n; ++i)
        x[i] = 0.1 + 0.37 * static_cast<double>(i) - 0.05 * static_cast<double>(i * i % 7);
    return x;
}

/// Every observed state of integrate_times with Stepper over State.
template <class State, class Stepper>
std::vector<double> observed(Stepper stepper, std::size_t n)
{
    State x = initial_state<State>(n);
    std::vector<double> times;
    for (int i = 0; i <= 20; ++i) times.push_back(0.25 * i);
    std::vector<double> seen;
    odeint::integrate_times(stepper, pendulum_chain{}, x, times.begin(), times.end(), 0.01,
                            [&seen](const State& y, double) { seen.insert(seen.end(), y.begin(), y.end()); });
    return seen;
}

/// The same number of values, each the same to the bit.
::testing::AssertionResult same_bits(const std::vector<double>& got, const std::vector<double>& want)
{
    if (got.size() != want.size())
        return ::testing::AssertionFailure() << got.size() << " values, expected " << want.size();
    for (std::size_t i = 0; i < got.size(); ++i)
        if (std::memcmp(&got[i], &want[i], sizeof(double)) != 0)
            return ::testing::AssertionFailure() << "value " << i << " is " << got[i] << ", expected " << want[i];
    return ::testing::AssertionSuccess();
}

template <template <class, class, class, class, class> class Method>
void expect_same_bits_for_every_length()
{
    using vector_state = std::vector<double>;
    // NOTE: 1 and 5 leave an element outside the pairs; 20 is a planar state and
    // its transition matrix.
    for (const std::size_t n : {1, 2, 4, 5, 8, 20}) {
        using inline_method = Method<inline_state, double, inline_state, double, inline_state_algebra>;
        using vector_method = Method<vector_state, double, vector_state, double, odeint::range_algebra>;
        const auto got = observed<inline_state>(odeint::make_controlled(1e-12, 1e-11, inline_method()), n);
        const auto want = observed<vector_state>(odeint::make_controlled(1e-12, 1e-11, vector_method()), n);
        EXPECT_TRUE(same_bits(got, want)) << "n = " << n;
    }
}

template <class State, class Value, class Deriv, class Time, class Algebra>
using rkf78_of = odeint::runge_kutta_fehlberg78<State, Value, Deriv, Time, Algebra>;
template <class State, class Value, class Deriv, class Time, class Algebra>
using dopri5_of = odeint::runge_kutta_dopri5<State, Value, Deriv, Time, Algebra>;

TEST(inline_state_algebra, rkf78_controlled_gives_range_algebra_bits)
{
    expect_same_bits_for_every_length<rkf78_of>();
}

TEST(inline_state_algebra, dopri5_controlled_gives_range_algebra_bits)
{
    expect_same_bits_for_every_length<dopri5_of>();
}

TEST(inline_state_algebra, dopri5_dense_output_gives_range_algebra_bits)
{
    using vector_state = std::vector<double>;
    for (const std::size_t n : {1, 4, 5, 20}) {
        using inline_method = dopri5_of<inline_state, double, inline_state, double, inline_state_algebra>;
        using vector_method = dopri5_of<vector_state, double, vector_state, double, odeint::range_algebra>;
        const auto got = observed<inline_state>(odeint::make_dense_output(1e-12, 1e-11, inline_method()), n);
        const auto want = observed<vector_state>(odeint::make_dense_output(1e-12, 1e-11, vector_method()), n);
        EXPECT_TRUE(same_bits(got, want)) << "n = " << n;
    }
}

TEST(inline_state_algebra, bulirsch_stoer_gives_range_algebra_bits)
{
    using vector_state = std::vector<double>;
    for (const std::size_t n : {1, 4, 5, 20}) {
        const auto got = observed<inline_state>(
            odeint::bulirsch_stoer<inline_state, double, inline_state, double, inline_state_algebra>(1e-12, 1e-11),
            n);
        const auto want = observed<vector_state>(
            odeint::bulirsch_stoer<vector_state, double, vector_state, double, odeint::range_algebra>(1e-12, 1e-11),
            n);
        EXPECT_TRUE(same_bits(got, want)) << "n = " << n;
        const auto got_dense = observed<inline_state>(
            odeint::bulirsch_stoer_dense_out<inline_state, double, inline_state, double, inline_state_algebra>(
                1e-12, 1e-11),
            n);
        const auto want_dense = observed<vector_state>(
            odeint::bulirsch_stoer_dense_out<vector_state, double, vector_state, double, odeint::range_algebra>(
                1e-12, 1e-11),
            n);
        EXPECT_TRUE(same_bits(got_dense, want_dense)) << "n = " << n;
    }
}

TEST(inline_state, resize_zeroes_only_the_added_elements_and_copies_keep_the_length)
{
    inline_state x(3);
    EXPECT_EQ(x.size(), 3u);
    for (const double v : x) EXPECT_EQ(v, 0.0);
    x[0] = 1.0;
    x[2] = 3.0;
    x.resize(5);
    EXPECT_EQ(x[0], 1.0);
    EXPECT_EQ(x[2], 3.0);
    EXPECT_EQ(x[4], 0.0);
    x.resize(1);
    x.resize(3);
    EXPECT_EQ(x[0], 1.0);
    EXPECT_EQ(x[2], 0.0) << "an element dropped and added again is zero, as in std::vector";
    const inline_state copy = x;
    EXPECT_EQ(copy.size(), 3u);
    EXPECT_EQ(copy[0], 1.0);
}

// Identical decoupled copies of one equation: every copy takes the single
// equation's steps (same error norm), so its bits do not depend on how many
// copies there are, on either side of inline_state_capacity.
TEST(odeint_integrators, the_state_past_inline_capacity_gives_the_same_bits)
{
    const rhs_function rhs = [](double t, std::span<const double> y, std::span<double> dydt) {
        for (std::size_t i = 0; i < y.size(); ++i) dydt[i] = -std::sin(y[i]) + 0.3 * std::cos(t);
    };
    const std::vector<double> times{0.0, 0.5, 1.0, 2.0};
    for (const integrator_kind kind :
         {integrator_kind::odeint_rkf78, integrator_kind::odeint_dopri5, integrator_kind::odeint_bulirsch_stoer}) {
        for (const bool node_to_node : {true, false}) {
            integrator_settings settings;
            settings.kind = kind;
            settings.node_to_node = node_to_node;
            const auto integrator = make_integrator(settings);
            const auto one = integrator->integrate(rhs, std::vector<double>{0.4}, times);
            ASSERT_TRUE(one.success) << one.message;
            for (const std::size_t copies : {detail::inline_state_capacity, detail::inline_state_capacity + 1}) {
                const auto many = integrator->integrate(rhs, std::vector<double>(copies, 0.4), times);
                ASSERT_TRUE(many.success) << many.message;
                EXPECT_EQ(many.stats.steps, one.stats.steps) << to_string(kind) << ", " << copies << " copies";
                for (Eigen::Index row = 0; row < one.y.rows(); ++row)
                    for (Eigen::Index j = 0; j < many.y.cols(); j += 37)
                        EXPECT_EQ(std::memcmp(&many.y(row, j), &one.y(row, 0), sizeof(double)), 0)
                            << to_string(kind) << ", " << copies << " copies, row " << row << ", component " << j;
            }
        }
    }
}

} // namespace
