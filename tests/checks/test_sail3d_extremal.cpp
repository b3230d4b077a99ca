// An exact 3-D extremal of the minimum-time sail problem (Stevens 2002, ch. IV,
// eq. 23/28 with the steering law of eq. 29/31 as the global minimiser of H),
// sampled at LGL nodes and audited: every check passes; then single defects,
// each caught by the check aimed at it.
//
// The extremal: from Earth's circular orbit (r = 1, omega_theta = 1, canonical
// units) lifted slightly out of the ecliptic (phi = 0.02, omega_phi = 0.01),
// states and costates integrated together, x' = f(x, u*), lambda' = -dH/dx,
// u* = argmin_u H (Pontryagin), over 4 TU with odeint-rkf78 at 1e-13. Minimum
// time: H = 1 + lambda . f must vanish; lambda0 is scaled by k = -1 / (lambda0 . f)
// at t0, which keeps the steering law (it depends on the costates' direction
// only) and so the same extremal, now with H = 0; H is constant along it.

#include "ocpaudit/checks/audit.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/core/sail3d_spherical.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/propagator/integrator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

namespace ocpaudit {
namespace {

constexpr double beta = 0.17;
constexpr double tf = 4.0;
constexpr double deg = units::pi / 180.0;

const check_result& find(const audit_report& r, const std::string& name)
{
    for (const auto& c : r.checks)
        if (c.name == name) return c;
    throw std::runtime_error("no check " + name);
}

audit_report audit(const solution& sol)
{
    const auto m = make_model(sol.model, sol.parameters);
    return run_audit(sol, *m, default_audit_settings());
}

using extremal_state = std::array<double, 12>; // x then lambda

std::array<double, 6> row6(const Eigen::MatrixXd& m, Eigen::Index i)
{
    std::array<double, 6> out{};
    for (int j = 0; j < 6; ++j) out[j] = m(i, j);
    return out;
}

/// The extremal sampled at @p n LGL nodes over [0, tf].
solution sail3d_extremal(int n)
{
    const sail3d_spherical m(beta, 1.0);
    const std::array<double, 6> x0{1.0, 0.0, 0.02, 0.0, 1.0, 0.01};
    // NOTE: a costate direction that raises the orbit (lambda_v_r, lambda_omega_theta
    // < 0) and tilts it north (lambda_omega_phi < 0), with nonzero position
    // costates so that every component evolves.
    std::array<double, 6> l0{-0.2, 0.1, -0.3, -0.5, -1.0, -0.6};
    {
        std::array<double, 2> u{};
        std::array<double, 6> f{};
        m.optimal_control(x0, l0, u);
        m.dynamics(x0, u, f);
        double lf = 0.0;
        for (int j = 0; j < 6; ++j) lf += l0[j] * f[j];
        if (!(lf < 0.0)) throw std::logic_error("lambda0 . f >= 0: no positive scale gives H = 0");
        for (double& l : l0) l *= -1.0 / lf;
    }
    extremal_state y0{};
    for (int j = 0; j < 6; ++j) y0[j] = x0[j], y0[6 + j] = l0[j];

    integrator_settings s;
    s.kind = integrator_kind::odeint_rkf78;
    s.rel_tol = 1e-13;
    s.abs_tol = 1e-13;
    const auto integ = make_integrator(s);
    const rhs_function rhs = [&](double, std::span<const double> y, std::span<double> dy) {
        std::array<double, 2> u{};
        m.optimal_control(y.first(6), y.subspan(6, 6), u);
        m.dynamics(y.first(6), u, dy.first(6));
        m.costate_dynamics(y.first(6), u, y.subspan(6, 6), dy.subspan(6, 6));
    };
    const Eigen::VectorXd t = lgl_times(n, 0.0, tf);
    const integration_result r = integ->integrate(rhs, y0, std::span<const double>(t.data(), t.size()));
    if (!r.success) throw std::runtime_error("the extremal's integration failed: " + r.message);

    solution sol;
    sol.source = "sail3d_extremal_" + std::to_string(n);
    sol.model = sail3d_spherical::model_id;
    sol.cost = cost_kind::minimum_time;
    sol.parameters = {{"beta", beta}, {"mu", 1.0}};
    phase ph;
    ph.time = t;
    ph.states = r.y.leftCols(6);
    ph.costates = Eigen::MatrixXd(r.y.rightCols(6));
    ph.controls.resize(n, 2);
    ph.hamiltonian = Eigen::VectorXd(n);
    for (int i = 0; i < n; ++i) {
        const auto x = row6(ph.states, i), l = row6(*ph.costates, i);
        std::array<double, 2> u{};
        m.optimal_control(x, l, u);
        ph.controls(i, 0) = u[0];
        ph.controls(i, 1) = u[1];
        (*ph.hamiltonian)(i) = m.hamiltonian(x, u, l, 1.0);
    }
    sol.phases.push_back(std::move(ph));
    return sol;
}

void print_checks(const audit_report& r, const std::string& what)
{
    for (const auto& c : r.checks)
        std::printf("  [%s] %-24s %-12s value %.3g (threshold %.3g) %s\n", what.c_str(), c.name.c_str(),
                    to_string(c.status), c.value, c.threshold, c.where.c_str());
}

class sail3d_extremal_audit : public ::testing::TestWithParam<int> {};

TEST_P(sail3d_extremal_audit, every_check_passes_on_an_exact_extremal)
{
    const solution sol = sail3d_extremal(GetParam());
    const audit_report r = audit(sol);
    print_checks(r, "exact " + std::to_string(GetParam()));
    for (const auto& c : r.checks) {
        if (c.name == "costate_reconstruction") {
            EXPECT_EQ(c.status, check_status::skipped) << "not asked, and the file has costates";
            continue;
        }
        EXPECT_EQ(c.status, check_status::pass) << c.name << " " << c.value << " " << c.detail;
    }
    EXPECT_EQ(r.verdict, check_status::pass);
    EXPECT_LT(find(r, "steering_law").value, 1e-8) << "the controls are the law's own";
    EXPECT_LT(find(r, "hamiltonian_zero").value, 1e-10) << "H = 0 by the scaling, constant along the extremal";
}

INSTANTIATE_TEST_SUITE_P(nodes, sail3d_extremal_audit, ::testing::Values(20, 40));

class sail3d_defect : public ::testing::TestWithParam<int> {};

TEST_P(sail3d_defect, a_cone_angle_off_by_5_degrees_at_one_node_fails_the_steering_law)
{
    solution sol = sail3d_extremal(GetParam());
    sol.phases[0].controls(7, 0) += 5.0 * deg;
    const audit_report r = audit(sol);
    print_checks(r, "cone +5 deg");
    const auto& s = find(r, "steering_law");
    EXPECT_EQ(s.status, check_status::fail);
    EXPECT_NEAR(s.value, 5.0, 1e-6) << "the normals are 5 deg apart: the cone moved in its own plane";
    EXPECT_NE(s.where.find("node 7"), std::string::npos) << s.where;
}

TEST_P(sail3d_defect, a_clock_angle_off_by_5_degrees_at_one_node_fails_the_steering_law)
{
    solution sol = sail3d_extremal(GetParam());
    auto& ph = sol.phases[0];
    ph.controls(7, 1) += 5.0 * deg;
    const double a = ph.controls(7, 0);
    const audit_report r = audit(sol);
    print_checks(r, "clock +5 deg");
    const auto& s = find(r, "steering_law");
    EXPECT_EQ(s.status, check_status::fail);
    // The normals at cone a, clocks 5 deg apart: cos angle = cos^2 a + sin^2 a cos 5 deg.
    const double expected = std::acos(std::cos(a) * std::cos(a) + std::sin(a) * std::sin(a) * std::cos(5.0 * deg)) / deg;
    // NOTE: at node 7 the cone angle is small (16 deg at 20 nodes, 12 deg at 40), so
    // the normal moves by about 5 sin(alpha) deg: measured 1.41 and 1.01 deg, over
    // the check's 0.5 deg; at alpha = 0 a clock error is no error at all.
    EXPECT_NEAR(s.value, expected, 1e-4) << "alpha = " << a / deg << " deg";
    EXPECT_NE(s.where.find("node 7"), std::string::npos) << s.where;
}

TEST_P(sail3d_defect, a_latitude_off_by_1e3_at_one_node_fails_feasibility)
{
    solution sol = sail3d_extremal(GetParam());
    sol.phases[0].states(5, 2) += 1e-3;
    const audit_report r = audit(sol);
    print_checks(r, "phi +1e-3");
    const auto& f = find(r, "feasibility");
    EXPECT_EQ(f.status, check_status::fail);
    // NOTE: the best reconstruction's miss at the node; the interpolants through
    // the moved node absorb a little of it (measured 9.74e-4 at 20 nodes, pchip;
    // 1.000e-3 at 40, linear).
    EXPECT_NEAR(f.value, 1e-3, 5e-5);
    EXPECT_NE(f.where.find("node 5, state phi"), std::string::npos) << f.where;
}

TEST_P(sail3d_defect, a_wrong_lightness_number_fails_feasibility)
{
    solution sol = sail3d_extremal(GetParam());
    sol.parameters["beta"] = 0.18;
    const audit_report r = audit(sol);
    print_checks(r, "beta 0.18");
    EXPECT_EQ(find(r, "feasibility").status, check_status::fail);
}

TEST_P(sail3d_defect, negated_costates_fail_hamiltonian_zero_second_order_and_the_steering_law)
{
    solution sol = sail3d_extremal(GetParam());
    *sol.phases[0].costates *= -1.0;
    const audit_report r = audit(sol);
    print_checks(r, "-lambda");
    EXPECT_EQ(find(r, "hamiltonian_zero").status, check_status::fail);
    EXPECT_NEAR(find(r, "hamiltonian_zero").value, 2.0, 1e-6) << "H = 1 - lambda.f = 2 with lambda.f = -1";
    EXPECT_EQ(find(r, "second_order").status, check_status::fail) << "-lambda: the controls maximise H";
    EXPECT_EQ(find(r, "steering_law").status, check_status::fail);
}

TEST_P(sail3d_defect, controls_from_the_maximiser_of_h_fail_second_order_and_the_steering_law)
{
    solution sol = sail3d_extremal(GetParam());
    auto& ph = sol.phases[0];
    const sail3d_spherical m(beta, 1.0);
    for (Eigen::Index i = 0; i < ph.nodes(); ++i) {
        // argmax H(lambda) = argmin H(-lambda): the same law with the costates negated.
        const auto x = row6(ph.states, i);
        auto l = row6(*ph.costates, i);
        for (double& c : l) c = -c;
        std::array<double, 2> u{};
        m.optimal_control(x, l, u);
        ph.controls(i, 0) = u[0];
        ph.controls(i, 1) = u[1];
    }
    const audit_report r = audit(sol);
    print_checks(r, "argmax H");
    EXPECT_EQ(find(r, "second_order").status, check_status::fail);
    EXPECT_EQ(find(r, "steering_law").status, check_status::fail);
}

TEST_P(sail3d_defect, time_scaled_by_1_01_fails_feasibility)
{
    solution sol = sail3d_extremal(GetParam());
    sol.phases[0].time *= 1.01;
    const audit_report r = audit(sol);
    print_checks(r, "time x1.01");
    EXPECT_EQ(find(r, "feasibility").status, check_status::fail);
}

INSTANTIATE_TEST_SUITE_P(nodes, sail3d_defect, ::testing::Values(20, 40));

} // namespace
} // namespace ocpaudit
