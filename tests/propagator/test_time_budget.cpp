// The audit's time budget (propagator/time_budget.hpp): an integration under a
// spent budget stops with its message, one under no budget or a live one is
// untouched, and scopes nest.

#include "ocpaudit/propagator/integrator.hpp"
#include "ocpaudit/propagator/time_budget.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <thread>
#include <vector>

namespace {

using namespace ocpaudit;

// y' = -y over [0, 1]: any integrator finishes it in a few steps.
integration_result decay(integrator_kind kind)
{
    integrator_settings s;
    s.kind = kind;
    const rhs_function rhs = [](double, std::span<const double> y, std::span<double> dy) { dy[0] = -y[0]; };
    const std::array<double, 1> y0{1.0};
    const std::vector<double> times{0.0, 0.5, 1.0};
    return make_integrator(s)->integrate(rhs, y0, times);
}

TEST(time_budget, a_spent_budget_stops_every_integrator_with_its_message)
{
    for (const integrator_kind kind : all_integrator_kinds()) {
        time_budget_scope budget(1e-9);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        const integration_result r = decay(kind);
        EXPECT_FALSE(r.success) << to_string(kind);
        EXPECT_NE(r.message.find("stopped: the audit's time budget of 1e-09 s ran out"), std::string::npos)
            << to_string(kind) << ": " << r.message;
        EXPECT_TRUE(budget.ran_out()) << to_string(kind);
    }
}

TEST(time_budget, no_budget_or_a_live_one_stops_nothing)
{
    for (const integrator_kind kind : all_integrator_kinds()) {
        EXPECT_TRUE(decay(kind).success) << to_string(kind) << ", no scope";
        const time_budget_scope none(0.0);
        EXPECT_TRUE(decay(kind).success) << to_string(kind) << ", budget 0 (none)";
        const time_budget_scope live(600.0);
        EXPECT_TRUE(decay(kind).success) << to_string(kind) << ", 600 s";
        EXPECT_FALSE(live.ran_out());
    }
}

TEST(time_budget, the_innermost_scope_decides_and_the_outer_one_returns)
{
    const time_budget_scope outer(600.0);
    {
        const time_budget_scope inner(1e-9);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        EXPECT_FALSE(decay(integrator_kind::odeint_rkf78).success);
        EXPECT_TRUE(inner.ran_out());
    }
    EXPECT_TRUE(decay(integrator_kind::odeint_rkf78).success);
    EXPECT_FALSE(outer.ran_out());
}

} // namespace
