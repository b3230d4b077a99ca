// chained:final_drift on an exact Keplerian swingby (mission_solutions.hpp).
// The chained propagation with the file's jumps carries the first node through
// both arcs and the knot; its final drift d is, to first order, the phases' own
// errors and the knot's jump error j carried to the end by the state-transition
// matrices. The check allows each phase the feasibility threshold and the knot
// the knots' state tolerance, carried through the same gains (chained_drift.hpp),
// so it can only fail when measured errors combine into more than that, and it is
// inconclusive when the linear account does not explain d.

#include "mission_solutions.hpp"

#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/mission/chained_drift.hpp"
#include "ocpaudit/mission/mission_audit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ocpaudit {
namespace {

using test::a_mars;
using test::planar_sail;
using test::rotated;
using test::two_arc_swingby;

const double feasibility = audit_thresholds{}.feasibility;

/// Thesis Table 5's Mars V_inf, 2.53 km/s, in VU, arriving outward and slower than Mars.
const Eigen::Vector2d vinf_minus = 2.53 / units::vu_km_s() * Eigen::Vector2d(0.6, -0.8);

/// The exact swingby recording its own velocity jump, plus @p error on v in delta_v.
solution swingby_with_delta_v_error(double error)
{
    auto sol = two_arc_swingby(vinf_minus, rotated(vinf_minus, 0.6));
    Eigen::VectorXd jump =
        (sol.phases[1].states.row(0) - sol.phases[0].states.row(sol.phases[0].nodes() - 1)).transpose();
    jump(3) += error;
    sol.knots[0].delta_v = jump;
    return sol;
}

check_result drift_of(const solution& sol)
{
    const mission_audit a =
        run_mission_audit(sol, planar_sail(), integrator_settings{}, interpolant_kind::lagrange,
                          default_mission_settings(), feasibility);
    for (const auto& c : a.checks)
        if (c.name == "chained:final_drift") return c;
    throw std::runtime_error("no chained:final_drift");
}

TEST(chained_drift, an_exact_swingby_ends_where_its_file_ends)
{
    // Keplerian arcs re-propagated at rtol 1e-11: d is the integrator's, 1e-11
    // at most, against an allowance of feasibility-sized phase errors carried
    // through gains of order 1 to 10.
    const check_result r = drift_of(swingby_with_delta_v_error(0.0));
    std::printf("[drift] exact: %.3e against %.3e (%s)\n", r.value, r.threshold, r.where.c_str());
    EXPECT_EQ(r.status, check_status::pass) << r.detail;
    EXPECT_LT(r.value, 1e-9);
    EXPECT_GT(r.threshold, feasibility) << "every phase is allowed a feasibility-sized error";
}

TEST(chained_drift, a_recorded_delta_v_that_is_not_the_node_jump_is_blamed_on_its_knot)
{
    // The file: delta_v 1.4e-2 VU off. The chain applies the recorded
    // jump, so the end moves by H_0 j (measured 0.11 DU in r after the 5 TU
    // departure arc) against an allowance of 1.5e-4 (1e-5 per phase, 1e-6 for
    // the knot, through gains of order 1 to 10).
    const check_result r = drift_of(swingby_with_delta_v_error(1.4e-2));
    std::printf("[drift] delta_v 1.4e-2 off: %.3e against %.3e (%s)\n", r.value, r.threshold, r.where.c_str());
    EXPECT_EQ(r.status, check_status::fail) << r.detail;
    EXPECT_GT(r.value, 1e-3);
    EXPECT_NE(r.where.find("blamed on knot 0"), std::string::npos) << r.where;
}

TEST(chained_drift, a_jump_error_within_the_knot_tolerance_is_no_false_alarm)
{
    // 1e-7 VU passes swingby:0:delta_v (tolerance 1e-6); carried to the end it
    // is below the knot's share of the allowance, |H_0| 1e-6, by construction.
    const check_result r = drift_of(swingby_with_delta_v_error(1e-7));
    std::printf("[drift] delta_v 1e-7 off: %.3e against %.3e\n", r.value, r.threshold);
    EXPECT_EQ(r.status, check_status::pass) << r.detail;
    EXPECT_GT(r.value, 1e-8) << "the error does reach the end";
}

miss_attribution synthetic(double actual, double predicted)
{
    // Two phases of the 4-state model with unit gains: d = e_0 + e_1 + j.
    miss_attribution a;
    a.success = true;
    const Eigen::Index nx = 4;
    a.actual = Eigen::VectorXd::Constant(nx, actual);
    a.predicted = Eigen::VectorXd::Constant(nx, predicted);
    a.phase_contributions = {Eigen::VectorXd::Constant(nx, predicted), Eigen::VectorXd::Zero(nx)};
    a.knot_contributions = {Eigen::VectorXd::Zero(nx)};
    a.phase_gain = {Eigen::MatrixXd::Identity(nx, nx), Eigen::MatrixXd::Identity(nx, nx)};
    a.knot_gain = {Eigen::MatrixXd::Identity(nx, nx)};
    return a;
}

TEST(chained_drift, a_drift_the_linear_account_does_not_explain_is_inconclusive)
{
    // Allowance per component: 2 phases x 1e-5 + 1 knot x 1e-6 + the integrators'
    // ~1e-9 = 2.1e-5. A drift of 1e-5 explained to 1% passes; the same drift with
    // a prediction of half of it leaves 5e-6 unexplained, above 0.1 of the drift
    // plus the integrators' part: inconclusive, not pass.
    const solution sol = swingby_with_delta_v_error(0.0);
    const chained_drift_tolerances tol{feasibility, 1e-6};
    const integrator_settings integ;
    miss_attribution explained = synthetic(1e-5, 0.99e-5);
    EXPECT_EQ(check_chained_drift(planar_sail(), sol, &explained, integ, tol, "").status, check_status::pass);
    miss_attribution unexplained = synthetic(1e-5, 0.5e-5);
    const check_result r = check_chained_drift(planar_sail(), sol, &unexplained, integ, tol, "");
    EXPECT_EQ(r.status, check_status::inconclusive) << r.detail;
    EXPECT_NE(r.detail.find("unexplained"), std::string::npos) << r.detail;
    // A drift beyond the allowance, explained: fail, blamed on the largest part.
    miss_attribution large = synthetic(1e-4, 1e-4);
    const check_result f = check_chained_drift(planar_sail(), sol, &large, integ, tol, "");
    EXPECT_EQ(f.status, check_status::fail) << f.detail;
    EXPECT_NE(f.where.find("blamed on phase 0"), std::string::npos) << f.where;
    // Nothing to judge: inconclusive with the reason.
    miss_attribution failed;
    failed.message = "phase 1 state-transition propagation: too much work";
    EXPECT_EQ(check_chained_drift(planar_sail(), sol, &failed, integ, tol, "").status, check_status::inconclusive);
    EXPECT_EQ(check_chained_drift(planar_sail(), sol, nullptr, integ, tol, "the chain stopped").status,
              check_status::inconclusive);
}

} // namespace
} // namespace ocpaudit
