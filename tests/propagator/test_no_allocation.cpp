// The hot paths must not allocate: control_interpolant::evaluate and the
// barycentric evaluation are called at every rhs evaluation. Global operator
// new is replaced in this test binary to count allocations while armed.

#include "sail_flyby_phase.hpp"

#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <new>

// NOTE: GCC 12 cannot see that the replaced operator new below is malloc
// based and flags the matching free as mismatched.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<bool> armed{false};
std::atomic<long> allocations{0};
} // namespace

void* operator new(std::size_t size)
{
    if (armed.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace ocpaudit;

class no_allocation : public ::testing::TestWithParam<interpolant_kind> {};

TEST_P(no_allocation, evaluate_does_not_allocate)
{
    const sail2d_polar m(0.17, 1.0);
    const phase ph = ocpaudit::testing::make_sail_flyby_phase(m, 40);
    const auto u = make_control_interpolant(GetParam(), ph, m);
    const std::array<double, 4> x{1.2, 0.3, 0.05, 0.9};
    std::array<double, 1> out{};
    double sum = 0.0;
    allocations = 0;
    armed = true;
    std::array<double, 4> dxdt{};
    for (int i = 0; i <= 1000; ++i) {
        u->evaluate(ph.tf() * i / 1000.0, x, out); // includes both ends (nodes) and interior times
        u->dynamics(m, ph.tf() * i / 1000.0, x, dxdt);
        sum += out[0] + dxdt[3];
    }
    u->evaluate(ph.tf() + 1.0, x, out); // clamped
    armed = false;
    EXPECT_EQ(allocations.load(), 0);
    EXPECT_TRUE(std::isfinite(sum));
}

INSTANTIATE_TEST_SUITE_P(kinds, no_allocation, ::testing::ValuesIn(all_interpolant_kinds()),
                         [](const auto& info) {
                             std::string name = to_string(info.param);
                             for (char& ch : name)
                                 if (ch == '-') ch = '_';
                             return name;
                         });

TEST(no_allocation, counter_sees_allocations)
{
    // The oracle can fail: an allocation while armed is counted.
    allocations = 0;
    armed = true;
    auto* p = new std::array<double, 8>();
    armed = false;
    delete p;
    EXPECT_EQ(allocations.load(), 1);
}

} // namespace
