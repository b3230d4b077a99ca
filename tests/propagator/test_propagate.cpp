// Re-propagation of a phase: the adjoint against the flow's finite
// difference (lambda . dx is constant along any trajectory for a fixed
// control u(t), since lambda' = -f_x^T lambda and dx' = f_x dx), and the
// re-propagation of a self-consistent sail phase with each interpolant.

#include "sail_flyby_phase.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/propagator/propagate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace ocpaudit;

std::string kind_name(integrator_kind kind)
{
    std::string name = to_string(kind);
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
}

// NOTE: fourth-order central differences of the flow,
//   dx ~ (-x(2h) + 8 x(h) - 8 x(-h) + x(-2h)) / (12 h), h = 1e-3,
// because the second-order ones are squeezed from both sides: over half an
// eccentric orbit the flow's third derivative in x0 is ~1e4 (the period, and
// with it the along-track position, depends on the energy), so h = 1e-5
// already truncates at 1.5e-7, while the integration error (up to ~1e-10 at
// rel_tol 1e-13 for ARKODE) divided by h grows as h shrinks.
// Truncation h^4 / 30 |x^(5)| and integration 1.5 err / h are both <~ 2e-7
// (measured worst 1.5e-7, ARKODE); tolerance 5e-7 |lambda0|.
constexpr double eps_fd = 1e-3;
constexpr double adjoint_rel_tol = 1e-13;
constexpr double adjoint_abs_tol = 1e-14;
constexpr double adjoint_tol = 5e-7;

struct adjoint_case {
    const char* name;
    double beta;
};

class adjoint : public ::testing::TestWithParam<integrator_kind> {};

TEST_P(adjoint, lambda_dot_dx_is_constant_along_the_flow)
{
    for (const adjoint_case c : {adjoint_case{"kepler", 0.0}, adjoint_case{"sail", 0.17}}) {
        const sail2d_polar m(c.beta, 1.0);
        constexpr int nodes = 16;
        const double e = 0.3, rp = 1.0 - e;
        phase ph;
        ph.name = c.name;
        ph.time = lgl_times(nodes, 0.0, std::numbers::pi); // half the orbit: periapsis to apoapsis
        ph.states = Eigen::MatrixXd::Zero(nodes, 4);
        ph.states.col(0).setConstant(rp); // only row 0 is read; r > 0 keeps every node in the model's domain
        ph.states.row(0) << rp, 0.0, 0.0, std::sqrt((1.0 + e) / rp);
        ph.controls.resize(nodes, 1);
        for (int i = 0; i < nodes; ++i) ph.controls(i, 0) = 0.6 * std::sin(ph.time(i)) - 0.2; // a fixed u(t)
        ph.costates = Eigen::MatrixXd::Zero(nodes, 4);
        const Eigen::RowVector4d lambda0(-1.3, 0.4, 2.1, -0.7);
        ph.costates->row(0) = lambda0;

        integrator_settings s;
        s.kind = GetParam();
        s.rel_tol = adjoint_rel_tol;
        s.abs_tol = adjoint_abs_tol;
        const auto integ = make_integrator(s);
        const auto u = make_control_interpolant(interpolant_kind::lagrange, ph, m);
        const phase_propagation with_adjoint = propagate_with_adjoint(m, ph, *u, *integ);
        ASSERT_TRUE(with_adjoint.success) << with_adjoint.message;
        ASSERT_EQ(with_adjoint.states.cols(), 8);
        double worst = 0.0;
        for (int k = 0; k < 4; ++k) {
            std::array<Eigen::MatrixXd, 4> runs; // x0 + j h e_k for j = 2, 1, -1, -2
            const std::array<double, 4> offsets{2.0, 1.0, -1.0, -2.0};
            for (int j = 0; j < 4; ++j) {
                phase shifted = ph;
                shifted.states(0, k) += offsets[j] * eps_fd;
                const phase_propagation p = propagate_states(m, shifted, *u, *integ);
                ASSERT_TRUE(p.success) << p.message;
                runs[j] = p.states;
            }
            for (int i = 0; i < nodes; ++i) {
                const Eigen::RowVector4d dx =
                    (-runs[0].row(i) + 8.0 * runs[1].row(i) - 8.0 * runs[2].row(i) + runs[3].row(i)) / (12.0 * eps_fd);
                const double invariant = with_adjoint.states.row(i).tail(4).dot(dx);
                worst = std::max(worst, std::abs(invariant - lambda0(k)));
                EXPECT_NEAR(invariant, lambda0(k), adjoint_tol * lambda0.norm())
                    << c.name << ": direction " << k << ", node " << i;
            }
        }
        std::printf("[ figures  ] %-22s %-6s max |lambda.dx - lambda0.e_k| = %.2e\n", to_string(GetParam()), c.name,
                    worst);
    }
}

INSTANTIATE_TEST_SUITE_P(all, adjoint, ::testing::ValuesIn(all_integrator_kinds()),
                         [](const auto& info) { return kind_name(info.param); });

// NOTE: state error of a re-propagation of the 40-node flyby phase at the
// default settings (rel_tol 1e-11, global integration error ~1e-9), set by
// the interpolation error of alpha (node spacing h <= 0.115):
// Lagrange and steering are spectrally accurate on this smooth control
// (measured <= 2.8e-9), the not-a-knot spline is O(h^4) (2.7e-9), pchip
// O(h^3) on smooth data (1.6e-8), linear O(h^2) (2.1e-6). Bounds: about 4x.
double repropagation_tolerance(interpolant_kind kind)
{
    switch (kind) {
    case interpolant_kind::linear: return 1e-5;
    case interpolant_kind::pchip: return 1e-7;
    default: return 1e-8;
    }
}

using reprop_param = std::tuple<integrator_kind, interpolant_kind>;
class repropagation : public ::testing::TestWithParam<reprop_param> {};

TEST_P(repropagation, reproduces_a_self_consistent_sail_phase)
{
    const auto [ikind, ukind] = GetParam();
    const sail2d_polar m(0.17, 1.0);
    const phase ph = ocpaudit::testing::make_sail_flyby_phase(m, 40);
    integrator_settings s;
    s.kind = ikind;
    const auto integ = make_integrator(s);
    const auto u = make_control_interpolant(ukind, ph, m);
    const phase_propagation p = propagate_states(m, ph, *u, *integ);
    ASSERT_TRUE(p.success) << p.message;
    const double err = (p.states - ph.states).cwiseAbs().maxCoeff();
    EXPECT_LE(err, repropagation_tolerance(ukind));
    EXPECT_EQ(p.states.row(0), ph.states.row(0)) << "starts from the first node";
    std::printf("[ figures  ] %-22s %-12s max state error %.2e steps %ld rhs %ld\n", to_string(ikind),
                to_string(ukind), err, p.stats.steps, p.stats.rhs_calls);
}

INSTANTIATE_TEST_SUITE_P(all, repropagation,
                         ::testing::Combine(::testing::ValuesIn(all_integrator_kinds()),
                                            ::testing::ValuesIn(all_interpolant_kinds())),
                         [](const auto& info) {
                             std::string name = kind_name(std::get<0>(info.param)) + "_" + to_string(std::get<1>(info.param));
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

TEST(propagate_with_adjoint, reproduces_the_costates_of_a_self_consistent_phase)
{
    // With the steering interpolant the propagated costates follow the
    // reference ones; same accuracy argument as the states (Lagrange-interpolated
    // costates in the law, rel_tol 1e-11).
    const sail2d_polar m(0.17, 1.0);
    const phase ph = ocpaudit::testing::make_sail_flyby_phase(m, 40);
    const auto integ = make_integrator(integrator_settings{});
    const auto u = make_control_interpolant(interpolant_kind::steering, ph, m);
    const phase_propagation p = propagate_with_adjoint(m, ph, *u, *integ);
    ASSERT_TRUE(p.success) << p.message;
    EXPECT_LE((p.states.leftCols(4) - ph.states).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LE((p.states.rightCols(4) - *ph.costates).cwiseAbs().maxCoeff(), 1e-8 * ph.costates->cwiseAbs().maxCoeff());
}

TEST(propagate, rejects_phases_that_do_not_fit_the_model)
{
    const sail2d_polar m(0.17, 1.0);
    phase ph = ocpaudit::testing::make_sail_flyby_phase(m, 8);
    const auto integ = make_integrator(integrator_settings{});
    const auto u = make_control_interpolant(interpolant_kind::linear, ph, m);
    phase no_costates = ph;
    no_costates.costates.reset();
    EXPECT_THROW((void)propagate_with_adjoint(m, no_costates, *u, *integ), input_error);
    phase wrong_states = ph;
    wrong_states.states = Eigen::MatrixXd::Zero(8, 3);
    EXPECT_THROW((void)propagate_states(m, wrong_states, *u, *integ), input_error);
}

TEST(propagate, integration_failure_is_a_value)
{
    // A lightness number of 1e300 makes the sail's acceleration overflow to inf
    // on the first step: the rhs is not finite. (A node state at the singularity
    // r = 0 itself is an input error, sail2d_polar::outside_domain.)
    const sail2d_polar m(0.17, 1.0), overflowing(1e300, 1.0);
    const phase ph = ocpaudit::testing::make_sail_flyby_phase(m, 8);
    const auto integ = make_integrator(integrator_settings{});
    const auto u = make_control_interpolant(interpolant_kind::lagrange, ph, overflowing);
    phase_propagation p;
    ASSERT_NO_THROW(p = propagate_states(overflowing, ph, *u, *integ));
    EXPECT_FALSE(p.success);
    EXPECT_FALSE(p.message.empty());
    EXPECT_TRUE(std::isnan(p.states(7, 0)));
}

} // namespace
