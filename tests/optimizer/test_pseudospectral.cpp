// Oracles for the reference pseudospectral optimizer (producers/optimizer):
// - the flyby's indirect extremal (producers/generator, KINSOL shooting at 1e-13) for tf
//   and for the closed costates node by node (both on 40 LGL nodes);
// - the closure conditions: the multiplier estimate violates them, the closed one not;
// - decoupling: with a free stay at Mars and a transit-time cost, each leg of the
//   double rendezvous is the single-leg minimum-time rendezvous (same nodes), and the
//   stay is what Earth's phasing then requires:
//   2 dtheta + n_M s = 2 T + s - 2 pi  =>  s = (2 dtheta - 2 T + 2 pi) / (1 - n_M);
// - time reversal: the no-stay double rendezvous is symmetric (equal legs, states
//   mirrored, controls antisymmetric, thesis Table 4);
// - segmenting a smooth phase changes nothing (flyby, two segments);
// - a fixed mesh placed by equidistribution resolves the rendezvous's control swing:
//   the indirect extremal's tf and lambda(0) (producers/generator) to 1e-9;
// - p refinement on that mesh from 12 nodes per segment ends with every segment's
//   Legendre tail under its tolerance and the indirect tf;
// - the Legendre tail: zero for a polynomial of degree N - 3, exactly 1 for P_{N-1};
// - periodic controls: the one-polynomial 16-node rendezvous with bounded alpha ends
//   with nodes on the edge-on bound (a KKT point of zero thrust, 12 % long); with the
//   cone angle periodic (alpha and alpha + pi one sail) it does not, and lands near
//   the indirect extremal; a model whose bounds are not one period is refused;
// - switch knots: the sail's control authority is beta |lambda_u| / r^2 exactly for a
//   radial primer; a primer lambda_u = a (t - t*) crossing zero puts the least
//   authority (and the steering law's fastest turn) at t*, with zero width; a primer
//   passing the origin at distance d gives a turn of width ~0.77 d / a; a bracket at
//   t* -+ 4 tau around the rendezvous swing reaches the indirect tf to 1e-7;
// - steering-line segments: the flyby's middle fiftieth on a costate line lands within
//   1e-7 TU of the free-control optimum with its neighbours' costates and Hamiltonian;
//   a primer bracket on the rendezvous's swing (no primer null) is solved and, longer
//   than the knot alone, not kept.

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/importers/solution_reader.hpp"
#include "ocpaudit/optimizer/fixed_mesh.hpp"
#include "ocpaudit/optimizer/ps_problems.hpp"
#include "ocpaudit/optimizer/ps_segments.hpp"
#include "ocpaudit/optimizer/pseudospectral.hpp"
#include "ocpaudit/optimizer/switch_knots.hpp"

#include <Eigen/QR>
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace opt = ocpaudit::optimizer;

namespace {

// Indirect flyby extremal (cases/README.md): tf = 2.8493792176 TU.
constexpr double flyby_tf = 2.8493792176;

const opt::ps_result& flyby_40()
{
    static const auto r = [] {
        opt::ps_settings s;
        s.nodes = 40;
        return opt::solve_pseudospectral(opt::earth_mars_flyby(), s);
    }();
    return r;
}

} // namespace

TEST(pseudospectral, flyby_time_matches_the_indirect_extremal)
{
    const auto& r = flyby_40();
    ASSERT_TRUE(r.converged) << r.status;
    EXPECT_EQ(r.status, "Solve_Succeeded");
    // NOTE: 1e-9: the file's tf is printed to 10 digits; the Newton solve converges
    // to tol 1e-10 in ~20 iterations.
    EXPECT_NEAR(r.phases[0].time(39), flyby_tf, 1e-9);
    EXPECT_LT(r.max_violation, 1e-12);
    EXPECT_LT(r.iterations, 100) << "the Newton Hessian converges in tens of iterations, not thousands";
}

// NOTE: measured against the indirect extremal, max |error| / max |lambda|: 16 nodes,
// closed 1.0e-7, multipliers alone 4.4e-3; 40 nodes, closed 2.2e-11, multipliers 5.1e-8.
// The bounds sit a decade above the closed figures and a decade below the raw ones.
TEST(pseudospectral, closed_costates_match_the_indirect_extremal_and_raw_ones_do_not)
{
    struct row {
        int nodes;
        double closed_bound, raw_floor;
    };
    for (const row& c : {row{16, 1e-6, 4e-4}, row{40, 2e-10, 5e-9}}) {
        opt::ps_settings s;
        s.nodes = c.nodes;
        const auto r = c.nodes == 40 ? flyby_40() : opt::solve_pseudospectral(opt::earth_mars_flyby(), s);
        ASSERT_TRUE(r.converged) << r.status;
        const auto ref = ocpaudit::read_solution_in_process(std::string(OCPAUDIT_CASES_DIR) +
                                                            "/earth_mars_flyby/flyby_" + std::to_string(c.nodes) +
                                                            ".h5");
        const auto& lref = *ref.phases[0].costates;
        ASSERT_EQ(r.phases[0].costates.rows(), lref.rows());
        const double scale = lref.cwiseAbs().maxCoeff();
        EXPECT_LT((r.phases[0].costates - lref).cwiseAbs().maxCoeff() / scale, c.closed_bound) << c.nodes;
        EXPECT_GT((r.phases[0].raw_costates - lref).cwiseAbs().maxCoeff() / scale, c.raw_floor) << c.nodes;
        EXPECT_LT(r.closure_residual, 1e-3 * r.closure_residual_multipliers) << c.nodes;
    }
    // H = 1 + lambda . f = 0 along a minimum-time extremal with free tf.
    EXPECT_LT(flyby_40().phases[0].hamiltonian.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(pseudospectral, multiplier_estimate_is_kept_when_asked)
{
    opt::ps_settings s;
    s.nodes = 16;
    s.costates = opt::costate_estimate::multipliers;
    const auto r = opt::solve_pseudospectral(opt::earth_mars_flyby(), s);
    ASSERT_TRUE(r.converged);
    EXPECT_EQ((r.phases[0].costates - r.phases[0].raw_costates).cwiseAbs().maxCoeff(), 0.0);
}

TEST(pseudospectral, stay_legs_are_single_rendezvous_and_the_stay_is_the_phasing_one)
{
    opt::ps_settings s;
    s.nodes = 40;
    const auto single = opt::solve_pseudospectral(opt::earth_mars_rendezvous(), s);
    const auto stay = opt::solve_pseudospectral(opt::earth_mars_earth_stay(), s);
    ASSERT_TRUE(single.converged && stay.converged);
    const double t_single = single.phases[0].time(39);
    const auto& out = stay.phases[0];
    const auto& back = stay.phases[1];
    // NOTE: 1e-7: both are IPOPT optima at tol 1e-10 of the same discrete leg problem.
    EXPECT_NEAR(out.time(39) - out.time(0), t_single, 1e-7);
    EXPECT_NEAR(back.time(39) - back.time(0), t_single, 1e-7);
    const double sweep = single.phases[0].states(39, 1);
    const double n_mars = std::pow(1.524, -1.5);
    const double s_expected = (2.0 * sweep - 2.0 * t_single + 2.0 * M_PI) / (1.0 - n_mars);
    EXPECT_NEAR(back.time(0) - out.time(39), s_expected, 1e-6);
    // Thesis estimate: 117 days (its DIDO run: 123).
    EXPECT_NEAR((back.time(0) - out.time(39)) * 58.1324409, 117.0, 1.0);
}

TEST(pseudospectral, double_rendezvous_is_time_symmetric)
{
    opt::ps_settings s;
    s.nodes = 20;
    const auto r = opt::solve_pseudospectral(opt::earth_mars_earth_rendezvous(), s);
    ASSERT_TRUE(r.converged) << r.status;
    const auto& a = r.phases[0];
    const auto& b = r.phases[1];
    const int n = 20;
    EXPECT_NEAR(a.time(n - 1) - a.time(0), b.time(n - 1) - b.time(0), 1e-7);
    // Mirror: inbound node k is outbound node n-1-k with u reversed and alpha negated.
    for (int k = 0; k < n; ++k) {
        EXPECT_NEAR(b.states(k, 0), a.states(n - 1 - k, 0), 1e-6) << "r at node " << k;
        EXPECT_NEAR(b.states(k, 2), -a.states(n - 1 - k, 2), 1e-6) << "u at node " << k;
        EXPECT_NEAR(b.controls(k, 0), -a.controls(n - 1 - k, 0), 1e-5) << "alpha at node " << k;
    }
    // Thesis Table 4: 2.41 years in all.
    EXPECT_NEAR(r.objective / (2.0 * M_PI), 2.41, 0.01);
}

TEST(pseudospectral, segmenting_a_smooth_phase_changes_nothing)
{
    opt::ps_settings s;
    s.nodes = 20;
    const auto r = opt::solve_pseudospectral(opt::segmented(opt::earth_mars_flyby(), 2), s);
    ASSERT_TRUE(r.converged) << r.status;
    ASSERT_EQ(r.phases.size(), 2u);
    EXPECT_NEAR(r.phases[1].time(19), flyby_tf, 1e-8);
    EXPECT_EQ(r.phases[1].time(0), r.phases[0].time(19)) << "continuous knot";
}

TEST(pseudospectral, equidistributed_knots_find_a_control_step)
{
    opt::ps_phase_result ph;
    ph.time = ocpaudit::lgl_times(21, 0.0, 10.0);
    ph.controls.resize(21, 1);
    for (int k = 0; k < 21; ++k) ph.controls(k, 0) = ph.time(k) < 3.0 ? 0.0 : 1.0;
    const auto knots = opt::equidistributed_knots(ph, 2);
    ASSERT_EQ(knots.size(), 1u);
    // The knot falls inside the node interval that holds the step.
    int k = 0;
    while (ph.time(k + 1) < 3.0) ++k;
    EXPECT_GE(knots[0], ph.time(k));
    EXPECT_LE(knots[0], ph.time(k + 1));
}

// NOTE: measured: tf +1.3e-11 TU, lambda(0) 3.7e-10 of max |lambda| (the indirect
// extremal's own accuracy is ~1e-10); 1e-9 keeps a decade. One polynomial with the
// same 80 nodes in all misses tf by 2.5e-3 (README).
TEST(pseudospectral, fixed_mesh_from_equidistributed_knots_resolves_the_rendezvous_swing)
{
    opt::ps_settings s;
    s.nodes = 20;
    opt::fixed_mesh_settings mesh;
    mesh.coarse_nodes = 40;
    mesh.segments = 4;
    mesh.refinement.max_passes = 0;
    const auto m = opt::solve_on_fixed_mesh(opt::earth_mars_rendezvous(), s, mesh);
    ASSERT_TRUE(m.coarse.converged) << m.coarse.status;
    const auto& r = m.result;
    const auto& fractions = m.fractions;
    ASSERT_TRUE(r.converged) << r.status;
    ASSERT_EQ(r.phases.size(), 4u);
    ASSERT_EQ(m.problem.phases.size(), 4u);
    const auto ref = ocpaudit::read_solution_in_process(std::string(OCPAUDIT_CASES_DIR) +
                                                        "/earth_mars_rendezvous/rendezvous_60.h5");
    const auto& lref = *ref.phases[0].costates;
    const double tf_ref = ref.phases[0].tf();
    const double tf = r.phases[3].time(19);
    EXPECT_NEAR(tf, tf_ref, 1e-9);
    EXPECT_LT((r.phases[0].costates.row(0) - lref.row(0)).cwiseAbs().maxCoeff() / lref.cwiseAbs().maxCoeff(), 1e-9);
    // The one-polynomial start misses tf by 2.5e-3 (README); the knots stayed at their
    // fractions of the duration (a fixed mesh).
    EXPECT_GT(m.coarse.objective - tf_ref, 1e-3);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.phases[k].time(19), fractions[0][k] * tf, 1e-12) << "knot " << k;
}

// NOTE: measured from 4 x 12 nodes: tails 3.2e-3 -> 6.7e-5 -> 8.2e-7 over three solves
// (0.7 s), tf 6.9959290887 -> 6.9959289471; the indirect tf is met to 1e-10.
TEST(pseudospectral, node_refinement_resolves_every_segment_of_the_rendezvous_mesh)
{
    auto base = opt::earth_mars_rendezvous();
    opt::ps_settings coarse_settings;
    coarse_settings.nodes = 40;
    const auto coarse = opt::solve_pseudospectral(base, coarse_settings);
    ASSERT_TRUE(coarse.converged) << coarse.status;
    const std::vector<std::vector<double>> knots{opt::equidistributed_knots(coarse.phases[0], 4)};
    auto problem = opt::meshed(base, opt::knot_fractions(coarse, knots));
    const auto warm = opt::split_result(coarse, knots, 12);
    opt::ps_settings s;
    s.nodes = 12;
    auto first = opt::solve_pseudospectral(problem, s, &warm);
    ASSERT_TRUE(first.converged) << first.status;
    opt::node_refinement refinement;
    refinement.tolerance = 1e-6;
    refinement.max_passes = 4;
    const auto refined = opt::refine_nodes(problem, s, std::move(first), refinement);
    ASSERT_TRUE(refined.resolved) << refined.passes.back().status;
    ASSERT_GE(refined.passes.size(), 2u);
    EXPECT_GT(refined.passes.front().worst_tail, refinement.tolerance) << "12 nodes do not resolve the swing";
    EXPECT_LE(refined.passes.back().worst_tail, refinement.tolerance);
    const auto& last = refined.result.phases.back();
    EXPECT_NEAR(last.time(last.time.size() - 1), 6.9959289471, 1e-9);
    for (std::size_t p = 0; p < problem.phases.size(); ++p)
        EXPECT_EQ(problem.phases[p].nodes, refined.result.phases[p].time.size()) << "phase " << p;
    refinement.growth = 1.0;
    EXPECT_THROW((void)opt::refine_nodes(problem, s, refined.result, refinement), ocpaudit::input_error);
    refinement.growth = 1.5;
    EXPECT_THROW((void)opt::refine_nodes(problem, s, coarse, refinement), ocpaudit::input_error)
        << "a one-phase solution for the four-segment problem";
}

// NOTE: the one acceptance rule of every re-solve on a refined or moved mesh (acceptance.hpp):
// Solve_Succeeded and no worse than the current objective by more than
// objective_tolerance of it. The two measured cases it was set between: the same
// optimum, 5.4e-9 of the total time lower (kept), and another local optimum, 2.8e-6
// higher (not kept); and a better point at IPOPT's acceptable level is not kept either.
TEST(fixed_mesh, a_re_solve_is_adopted_only_when_it_succeeds_no_worse_than_the_guard)
{
    opt::ps_result current, next;
    current.status = next.status = "Solve_Succeeded";
    current.objective = 13.4119569223;
    const double tol = opt::objective_tolerance * current.objective;
    next.objective = 13.4119568498; // -5.4e-9 of it
    EXPECT_TRUE(opt::adoptable(next, current));
    next.objective = current.objective + 2.8e-6 * current.objective;
    EXPECT_FALSE(opt::adoptable(next, current)) << "another local optimum";
    next.objective = current.objective + 0.5 * tol;
    EXPECT_TRUE(opt::adoptable(next, current)) << "within the discretisation error";
    next.objective = current.objective + 2.0 * tol;
    EXPECT_FALSE(opt::adoptable(next, current));
    next.objective = current.objective - 1e-3;
    next.status = "Solved_To_Acceptable_Level";
    EXPECT_FALSE(opt::adoptable(next, current)) << "only Solve_Succeeded";
    current.objective = -current.objective; // the guard is relative to |objective|
    next.status = "Solve_Succeeded";
    next.objective = current.objective + 0.5 * tol;
    EXPECT_TRUE(opt::adoptable(next, current));
    next.objective = current.objective + 2.0 * tol;
    EXPECT_FALSE(opt::adoptable(next, current));
}

TEST(pseudospectral, meshed_rejects_fractions_outside_the_phase_or_unordered)
{
    const auto base = opt::earth_mars_flyby();
    for (const auto& bad : {std::vector<double>{0.5, 0.4}, std::vector<double>{0.0}, std::vector<double>{1.0}})
        EXPECT_THROW((void)opt::meshed(base, {bad}), ocpaudit::input_error);
    EXPECT_THROW((void)opt::meshed(base, {{0.5}, {0.5}}), ocpaudit::input_error) << "one list per phase";
    EXPECT_EQ(opt::meshed(base, {{0.25, 0.5}}).phases.size(), 3u);
}

TEST(pseudospectral, legendre_tail_is_zero_below_degree_n_minus_2_and_one_for_the_last_polynomial)
{
    const int n = 12;
    opt::ps_phase_result ph;
    ph.time = ocpaudit::lgl_times(n, 2.0, 5.0);
    const Eigen::VectorXd tau = ocpaudit::lgl_nodes(n);
    ph.states.resize(n, 2);
    ph.controls.resize(n, 1);
    for (int k = 0; k < n; ++k) {
        ph.states(k, 0) = 0.3 * ocpaudit::legendre(n - 3, tau(k)) + 0.7 * tau(k);
        ph.states(k, 1) = 1.0 + 0.2 * ocpaudit::legendre(2, tau(k));
        ph.controls(k, 0) = ocpaudit::legendre(1, tau(k));
    }
    // NOTE: 1e-13: the discrete transform sums n products of O(1) values.
    EXPECT_LT(opt::legendre_tail(ph), 1e-13);
    for (int k = 0; k < n; ++k) ph.controls(k, 0) = ocpaudit::legendre(n - 1, tau(k));
    EXPECT_NEAR(opt::legendre_tail(ph), 1.0, 1e-12) << "c_{N-1} = 1, max |P_{N-1}| = 1";
    ph.time = ocpaudit::lgl_times(2, 0.0, 1.0);
    EXPECT_THROW((void)opt::legendre_tail(ph), ocpaudit::input_error);
}

TEST(pseudospectral, wrap_control_maps_one_period_onto_the_bounds)
{
    const double h = 0.5 * M_PI;
    EXPECT_EQ(opt::wrap_control(0.3, -h, h), 0.3) << "inside: unchanged, bit for bit";
    EXPECT_EQ(opt::wrap_control(-h, -h, h), -h);
    EXPECT_NEAR(opt::wrap_control(h + 0.1, -h, h), -h + 0.1, 1e-15);
    EXPECT_NEAR(opt::wrap_control(-h - 0.1, -h, h), h - 0.1, 1e-15);
    EXPECT_NEAR(opt::wrap_control(0.3 + 7.0 * M_PI, -h, h), 0.3, 1e-13);
    EXPECT_NEAR(opt::wrap_control(h, -h, h), -h, 1e-15) << "[lo, hi): the upper bound is the lower one";
}

// NOTE: measured: bounded 7.8427974592 TU with nodes 4 and 6 at alpha = -pi/2 + 1.5e-6;
// periodic (bounded start, then periodic) 7.0112454391 TU, +0.0153 TU (+0.22 %) over
// the indirect tf: one 16-node polynomial does not resolve the swing (README), so the
// bound 0.03 keeps a factor 2 and still separates it from the edge-on optimum (+0.85).
TEST(pseudospectral, periodic_cone_angle_leaves_the_edge_on_bound_of_the_16_node_rendezvous)
{
    opt::ps_settings s;
    s.nodes = 16;
    const auto problem = opt::earth_mars_rendezvous();
    const auto bounded = opt::solve_pseudospectral(problem, s);
    s.periodic_controls = true;
    const auto periodic = opt::solve_pseudospectral(problem, s);
    ASSERT_TRUE(bounded.converged) << bounded.status;
    ASSERT_EQ(periodic.status, "Solve_Succeeded");
    const double h = 0.5 * M_PI;
    const auto edge_on_nodes = [&](const Eigen::MatrixXd& u) {
        int n = 0;
        // NOTE: 1e-4: IPOPT's interior point stops short of an active bound (measured
        // 1.5e-6 and 1.8e-6 here); the periodic solution's nodes are >= 0.38 rad away.
        for (Eigen::Index k = 0; k < u.rows(); ++k) n += std::abs(std::abs(u(k, 0)) - h) < 1e-4 ? 1 : 0;
        return n;
    };
    EXPECT_GE(edge_on_nodes(bounded.phases[0].controls), 1) << "the bounded solve's trap";
    const auto ref = ocpaudit::read_solution_in_process(std::string(OCPAUDIT_CASES_DIR) +
                                                        "/earth_mars_rendezvous/rendezvous_60.h5");
    const double tf_ref = ref.phases[0].tf();
    EXPECT_GT(bounded.objective - tf_ref, 0.5);
    EXPECT_NEAR(periodic.objective, tf_ref, 0.03);
    EXPECT_LT(periodic.max_violation, 1e-10);
    const auto file = opt::to_solution(problem, s, periodic);
    const auto& u = file.phases[0].controls;
    EXPECT_EQ(edge_on_nodes(u), 0);
    EXPECT_LE(u.maxCoeff(), h);
    EXPECT_GE(u.minCoeff(), -h);
    EXPECT_NE(file.producer.find("periodic"), std::string::npos) << file.producer;
}

// NOTE: a warm start moved by a whole period (alpha + pi: the same sail) puts a
// fixed-branch phase on the bounds [-pi/2, pi/2] + pi; the solve must end there and
// agree with the unshifted one (both from the same 16-node periodic flyby, to the
// solver's tolerance: 1e-9 TU). (A start with half its nodes a period off is no test:
// those nodes start on the branch's bound, physically elsewhere, and the solve ends on
// another extremal, 5.44 TU.)
namespace {

/// The 16-node flyby solved with periodic controls, and the lower bound of the branch
/// that holds its middle node's control (a fixed branch's, ps_nlp).
struct periodic_flyby {
    opt::ps_settings s;
    opt::ps_problem problem = opt::earth_mars_flyby();
    opt::ps_result periodic;
    double bottom = 0.0;
    periodic_flyby()
    {
        s.nodes = 16;
        s.periodic_controls = true;
        periodic = opt::solve_pseudospectral(problem, s);
        const double lo = -0.5 * M_PI;
        bottom = lo + std::floor((periodic.phases[0].controls(8, 0) - lo) / M_PI) * M_PI;
    }
};

} // namespace

TEST(pseudospectral, a_fixed_branch_phase_stays_on_its_warm_starts_branch)
{
    periodic_flyby f;
    auto& [s, problem, periodic, branch_bottom] = f;
    ASSERT_EQ(periodic.status, "Solve_Succeeded");
    auto shifted = periodic;
    shifted.phases[0].controls.array() += M_PI;
    problem.phases[0].fixed_branch = true;
    const auto fixed = opt::solve_pseudospectral(problem, s, &shifted);
    ASSERT_EQ(fixed.status, "Solve_Succeeded");
    EXPECT_NEAR(fixed.objective, periodic.objective, 1e-9);
    EXPECT_LE(fixed.branch_overshoot, opt::fixed_branch_margin);
    const double bottom = branch_bottom + M_PI;
    EXPECT_GE(fixed.phases[0].controls.minCoeff(), bottom - 1e-7) << "on the shifted branch's bounds";
    EXPECT_LE(fixed.phases[0].controls.maxCoeff(), bottom + M_PI + 1e-7);
    EXPECT_NE(opt::to_solution(problem, s, fixed).producer.find("one branch"), std::string::npos);
}

// NOTE: held end controls (ps_phase::hold_first_control, hold_last_control) are
// fixed NLP variables at the bound of the phase's branch nearest the warm start's: the
// solution must sit on it exactly, the rest of the phase on its branch, and holding can
// only cost (an added constraint; to the solver's tolerance, 1e-9 TU). Holding needs a
// fixed branch and is refused without one.
TEST(pseudospectral, held_end_controls_sit_on_their_branchs_nearest_bound)
{
    periodic_flyby f;
    auto& [s, problem, periodic, bottom] = f;
    ASSERT_EQ(periodic.status, "Solve_Succeeded");
    const auto& u0 = periodic.phases[0].controls;
    const auto nearest = [&](double u) { return std::abs(u - bottom) <= std::abs(u - bottom - M_PI) ? bottom : bottom + M_PI; };
    problem.phases[0].hold_first_control = true;
    problem.phases[0].hold_last_control = true;
    EXPECT_THROW((void)opt::solve_pseudospectral(problem, s, &periodic), ocpaudit::input_error) << "no fixed branch";
    problem.phases[0].fixed_branch = true;
    const auto held = opt::solve_pseudospectral(problem, s, &periodic);
    ASSERT_TRUE(held.converged) << held.status;
    const auto& u = held.phases[0].controls;
    EXPECT_EQ(u(0, 0), nearest(u0(0, 0)));
    EXPECT_EQ(u(15, 0), nearest(u0(15, 0)));
    EXPECT_GE(u.minCoeff(), bottom - opt::fixed_branch_margin);
    EXPECT_LE(u.maxCoeff(), bottom + M_PI + opt::fixed_branch_margin);
    EXPECT_GE(held.objective, periodic.objective - 1e-9);
}

namespace {

/// The sail with its cone angle bounded to [-1, 1] rad: not one period.
class clipped_sail final : public ocpaudit::model {
public:
    const ocpaudit::model_capabilities& capabilities() const override { return m_sail.capabilities(); }
    const std::string& id() const override { return m_sail.id(); }
    int nx() const override { return m_sail.nx(); }
    int nu() const override { return m_sail.nu(); }
    const std::vector<std::string>& state_names() const override { return m_sail.state_names(); }
    const std::vector<std::string>& control_names() const override { return m_sail.control_names(); }
    const std::vector<std::string>& costate_names() const override { return m_sail.costate_names(); }
    void dynamics(std::span<const double> x, std::span<const double> u, std::span<double> f) const override
    {
        m_sail.dynamics(x, u, f);
    }
    double hamiltonian(std::span<const double> x, std::span<const double> u, std::span<const double> l,
                       double running) const override
    {
        return m_sail.hamiltonian(x, u, l, running);
    }
    void costate_dynamics(std::span<const double> x, std::span<const double> u, std::span<const double> l,
                          std::span<double> d) const override
    {
        m_sail.costate_dynamics(x, u, l, d);
    }
    void hamiltonian_gradient_u(std::span<const double> x, std::span<const double> u, std::span<const double> l,
                                std::span<double> g) const override
    {
        m_sail.hamiltonian_gradient_u(x, u, l, g);
    }
    void hamiltonian_hessian_u(std::span<const double> x, std::span<const double> u, std::span<const double> l,
                               std::span<double> h) const override
    {
        m_sail.hamiltonian_hessian_u(x, u, l, h);
    }
    void optimal_control(std::span<const double> x, std::span<const double> l, std::span<double> u) const override
    {
        m_sail.optimal_control(x, l, u);
    }
    void control_bounds(std::span<double> lo, std::span<double> hi) const override
    {
        lo[0] = -1.0;
        hi[0] = 1.0;
    }
    void typical_states(std::span<double> lo, std::span<double> hi) const override { m_sail.typical_states(lo, hi); }

private:
    ocpaudit::sail2d_polar m_sail{0.17, 1.0};
};

} // namespace

TEST(pseudospectral, periodic_controls_are_refused_for_bounds_that_are_not_one_period)
{
    const auto problem = opt::earth_mars_rendezvous();
    EXPECT_NO_THROW(opt::require_periodic_controls(ocpaudit::sail2d_polar(0.17, 1.0), problem));
    try {
        opt::require_periodic_controls(clipped_sail(), problem);
        FAIL() << "no exception";
    } catch (const ocpaudit::input_error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("alpha"), std::string::npos) << m;
        EXPECT_NE(m.find("between the bounds -1 and 1"), std::string::npos) << m;
    }
}

namespace {

/// A phase of @p n LGL nodes on [0, 4] at r = 1.2 (circular speed) whose primer is
/// (lambda_u, lambda_v) = (a (t - t_star), d): linear, so the interpolation is exact.
opt::ps_phase_result primer_phase(int n, double a, double t_star, double d)
{
    opt::ps_phase_result ph;
    ph.time = ocpaudit::lgl_times(n, 0.0, 4.0);
    ph.states.resize(n, 4);
    ph.costates.resize(n, 4);
    ph.controls = Eigen::MatrixXd::Zero(n, 1);
    for (int k = 0; k < n; ++k) {
        const double t = ph.time(k);
        ph.states.row(k) << 1.2, t / std::pow(1.2, 1.5), 0.0, 1.0 / std::sqrt(1.2);
        ph.costates.row(k) << -0.2, 0.1, a * (t - t_star), d;
    }
    return ph;
}

} // namespace

TEST(switch_knots, authority_of_a_radial_primer_is_beta_lambda_u_over_r_squared)
{
    const ocpaudit::sail2d_polar sail(0.17, 1.0);
    const std::vector<double> x{1.3, 0.4, 0.01, 0.8};
    for (const double lu : {-0.7, 0.25}) {
        const std::vector<double> lambda{0.3, -0.2, lu, 0.0};
        // The grid holds alpha = 0 and +-pi/2, the extremes of lu cos^3: exact.
        EXPECT_NEAR(opt::control_authority(sail, x, lambda), 0.17 * std::abs(lu) / (1.3 * 1.3), 1e-15) << lu;
    }
    const std::vector<double> lambda{0.3, -0.2, 0.4, -0.3}, doubled{0.3, -0.2, 0.8, -0.6}, none{0.3, -0.2, 0.0, 0.0};
    EXPECT_NEAR(opt::control_authority(sail, x, doubled), 2.0 * opt::control_authority(sail, x, lambda), 1e-14)
        << "homogeneous of degree 1 in the primer";
    EXPECT_EQ(opt::control_authority(sail, x, none), 0.0);
}

// NOTE: A(t) = beta a |t - t*| / r^2 exactly here, so the parabola fit of A^2 is exact
// up to rounding: 1e-9 TU (the samples' A^2 carry ~1e-16 relative errors).
TEST(switch_knots, least_authority_is_where_the_primer_crosses_zero)
{
    const ocpaudit::sail2d_polar sail(0.17, 1.0);
    const double t_star = 1.2345678;
    const auto ph = primer_phase(30, 0.3, t_star, 0.0);
    const auto sw = opt::least_authority(sail, {ph}, 1.25, 0.1);
    EXPECT_NEAR(sw.time, t_star, 1e-9);
    EXPECT_LT(sw.width, 1e-6);
    // Split at 1.24 into two segments: the same switch across the knot.
    opt::ps_phase_result a = primer_phase(30, 0.3, t_star, 0.0), b = a;
    const auto left = opt::interpolate_phase(ph, ocpaudit::lgl_times(30, 0.0, 1.24));
    const auto right = opt::interpolate_phase(ph, ocpaudit::lgl_times(30, 1.24, 4.0));
    a.time = left.time;
    a.states = left.states;
    b.time = right.time;
    b.states = right.states;
    for (int k = 0; k < 30; ++k) {
        a.costates.row(k) << -0.2, 0.1, 0.3 * (a.time(k) - t_star), 0.0;
        b.costates.row(k) << -0.2, 0.1, 0.3 * (b.time(k) - t_star), 0.0;
    }
    EXPECT_NEAR(opt::least_authority(sail, {a, b}, 1.24, 0.1).time, t_star, 1e-9);
    // The steering law turns by pi at t* (alpha from 0 to edge-on): the fastest turn.
    const auto knots = opt::steering_switch_knots(sail, ph, 1, true);
    ASSERT_EQ(knots.size(), 1u);
    EXPECT_NEAR(knots[0], t_star, 4.0 / 4000.0) << "one sample interval";
}

// NOTE: the primer (a s + b s^2, 0), s = t - t*, is curved: A^2 ~ a^2 s^2 + 2ab s^3 +
// b^2 s^4, which a parabola through the whole +-0.1 TU window fits with its vertex
// about 6 (b / a) w^2 away for a half-width w (the s^3 term projects onto s as
// 3 w^2 / 5): 6e-2 TU there. Refitted within 16 samples (w = 8e-4 TU), the bias is
// 6 * 10 * 6.4e-7 = 3.8e-6 TU.
TEST(switch_knots, least_authority_of_a_curved_primer_is_fitted_near_its_null)
{
    const ocpaudit::sail2d_polar sail(0.17, 1.0);
    const double a = 0.3, b = 3.0, t_star = 1.2345678;
    auto ph = primer_phase(30, a, t_star, 0.0);
    for (Eigen::Index k = 0; k < ph.time.size(); ++k) {
        const double s = ph.time(k) - t_star;
        ph.costates(k, 2) = a * s + b * s * s;
    }
    const auto sw = opt::least_authority(sail, {ph}, 1.25, 0.1);
    EXPECT_NEAR(sw.time, t_star, 5e-6);
    EXPECT_LT(sw.width, 1e-4);
}

// NOTE: for the primer (a s, d), A = max - min of a s cos^3 + d cos^2 sin over alpha,
// which is 0.7698 d at s = 0 (sin alpha = +-1/sqrt(3)) and a |s| far away: the
// hyperbola fit gives tau between 0.5 and 1 of d / a (measured 0.77).
TEST(switch_knots, a_primer_passing_the_origin_gives_a_turn_of_width_d_over_a)
{
    const ocpaudit::sail2d_polar sail(0.17, 1.0);
    const double a = 0.3, d = 0.006, t_star = 2.5;
    const auto sw = opt::least_authority(sail, {primer_phase(30, a, t_star, d)}, 2.49, 0.2);
    EXPECT_NEAR(sw.time, t_star, 0.1 * d / a);
    EXPECT_GT(sw.width, 0.5 * d / a);
    EXPECT_LT(sw.width, 1.0 * d / a);
}

// NOTE: the primer (lambda_u, lambda_v) = (c, a (t - t_w)) points at the Sun at t_w
// when c > 0 (H is least edge-on there: alpha passes +-pi/2) and away from it when
// c < 0 (alpha passes 0, no wrap). lambda_v is linear, so the interpolation is exact
// and the bisection ends at rounding: 1e-12 TU.
TEST(switch_knots, wrap_crossing_is_where_the_primer_points_at_the_sun)
{
    const ocpaudit::sail2d_polar sail(0.17, 1.0);
    const double t_w = 2.71828;
    auto phase = [&](double c, double from, double to) {
        auto ph = primer_phase(30, 0.0, 0.0, 0.0);
        ph.time = ocpaudit::lgl_times(30, from, to);
        for (int k = 0; k < 30; ++k) {
            ph.states(k, 1) = ph.time(k) / std::pow(1.2, 1.5);
            ph.costates.row(k) << -0.2, 0.1, c, 0.3 * (ph.time(k) - t_w);
        }
        return ph;
    };
    const auto edge_on = opt::wrap_crossings(sail, {phase(0.05, 0.0, 4.0)}, 0.0, 4.0);
    ASSERT_EQ(edge_on.size(), 1u);
    EXPECT_NEAR(edge_on[0], t_w, 1e-12);
    EXPECT_TRUE(opt::wrap_crossings(sail, {phase(-0.05, 0.0, 4.0)}, 0.0, 4.0).empty()) << "alpha passes 0";
    EXPECT_TRUE(opt::wrap_crossings(sail, {phase(0.05, 0.0, 4.0)}, 2.8, 4.0).empty()) << "outside the window";
    // A knot at the crossing (the tracking of a wrap knot): found there, across the segments.
    const auto at_knot = opt::wrap_crossings(sail, {phase(0.05, 0.0, t_w), phase(0.05, t_w, 4.0)}, 2.6, 2.8);
    ASSERT_EQ(at_knot.size(), 1u);
    EXPECT_NEAR(at_knot[0], t_w, 1e-12);
}

// NOTE: a radial primer lambda_u = a (t - t*): A = beta |lambda_u| / r^2 exactly on the
// grid, largest at t = 4 (a sample), so the fraction is |t - t*| / (4 - t*) to rounding.
TEST(switch_knots, authority_fractions_are_relative_to_the_phases_largest)
{
    const ocpaudit::sail2d_polar sail(0.17, 1.0);
    const double t_star = 1.2345678;
    const auto ph = primer_phase(30, 0.3, t_star, 0.0);
    const std::vector<double> times{0.0, 0.5, t_star, 2.0, 4.0};
    const auto fractions = opt::authority_fractions(sail, {ph}, times);
    ASSERT_EQ(fractions.size(), times.size());
    for (std::size_t i = 0; i < times.size(); ++i)
        EXPECT_NEAR(fractions[i], std::abs(times[i] - t_star) / (4.0 - t_star), 1e-12) << times[i];
}

namespace {

/// The rendezvous on one switch knot: 20 nodes per segment from a 40-node coarse
/// solve, periodic cone angle.
std::pair<opt::ps_settings, opt::fixed_mesh_settings> rendezvous_on_a_switch_knot()
{
    opt::ps_settings s;
    s.nodes = 20;
    s.periodic_controls = true;
    opt::fixed_mesh_settings mesh;
    mesh.coarse_nodes = 40;
    mesh.switch_knots = 1;
    return {s, mesh};
}

} // namespace

// NOTE: measured (20 nodes per segment from 40, periodic): the switch knot alone ends at
// 6.9959834211 TU (+5.4e-5: the swing of width tau = 0.068 TU is not a primer null, it
// stays on the segments' ends); bracketed at t* -+ 4 tau, 6.9959289808 TU (+3.4e-8),
// tails <= 2.9e-5, 0.4 s in all. 1e-7 keeps a factor 3 and is 500 times tighter than
// the unbracketed result.
TEST(switch_knots, a_bracket_around_the_rendezvous_swing_reaches_the_indirect_time)
{
    auto [s, mesh] = rendezvous_on_a_switch_knot();
    mesh.bracket_factor = 4.0;
    mesh.refinement.max_passes = 0;
    const auto m = opt::solve_on_fixed_mesh(opt::earth_mars_rendezvous(), s, mesh);
    ASSERT_TRUE(m.bracket_pass.has_value());
    ASSERT_EQ(m.bracket_pass->status, "Solve_Succeeded") << "kept as the result";
    ASSERT_EQ(m.result.phases.size(), 4u) << "t* - 4 tau, t*, t* + 4 tau";
    ASSERT_EQ(m.switches.size(), 1u);
    ASSERT_EQ(m.switches[0].size(), 1u);
    const auto& sw = m.switches[0][0];
    EXPECT_GT(sw.width, 1e-3 * 7.0) << "wide enough to be bracketed";
    // The bracket is symmetric about the switch, and the knots stay at their fractions
    // of the duration (a fixed mesh).
    ASSERT_EQ(m.fractions.size(), 1u);
    ASSERT_EQ(m.fractions[0].size(), 3u);
    const auto& f = m.fractions[0];
    EXPECT_NEAR(f[1] - f[0], f[2] - f[1], 1e-12);
    const double tf = m.result.phases[3].time(19);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.result.phases[k].time(19), f[k] * tf, 1e-12) << "knot " << k;
    const auto ref = ocpaudit::read_solution_in_process(std::string(OCPAUDIT_CASES_DIR) +
                                                        "/earth_mars_rendezvous/rendezvous_60.h5");
    EXPECT_NEAR(tf, ref.phases[0].tf(), 1e-7);
}

// The knots a p refinement leaves are at the refined solution's switch: each refinement
// that grows a segment is followed by knot moves at the new node counts.
TEST(switch_knots, after_a_p_refinement_the_switch_knot_is_at_the_refined_solutions_switch)
{
    auto [s, mesh] = rendezvous_on_a_switch_knot();
    mesh.refinement = {1e-8, 2, 45, 1.5};
    const auto m = opt::solve_on_fixed_mesh(opt::earth_mars_rendezvous(), s, mesh);
    ASSERT_TRUE(m.result.converged);
    ASSERT_EQ(m.result.phases.size(), 2u);
    const auto n0 = m.result.phases[0].time.size(), n1 = m.result.phases[1].time.size();
    ASSERT_TRUE(n0 > 20 || n1 > 20) << "the refinement grew a segment";
    const double tf = m.result.phases[1].time(n1 - 1), knot = m.result.phases[0].time(n0 - 1);
    const auto sw = opt::least_authority(ocpaudit::sail2d_polar(0.17, 1.0), m.result.phases, knot, 0.02 * tf);
    EXPECT_LE(std::abs(sw.time - knot), mesh.switch_move_tolerance * tf) << "knot " << knot << ", switch " << sw.time;
    EXPECT_NEAR(m.switches[0][0].time, knot, 1e-12);
}

TEST(pseudospectral, unknown_problem_names_the_known_ones)
{
    try {
        (void)opt::problem_by_name("earth-venus");
        FAIL() << "no exception";
    } catch (const ocpaudit::input_error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("earth-venus"), std::string::npos) << m;
        EXPECT_NE(m.find("earth-mars-earth-stay"), std::string::npos) << m;
    }
}

namespace {

/// The events of @p pr at boundary vector @p z (values only), against its constraint bounds.
void expect_events_met(const opt::ps_problem& pr, const std::vector<double>& z, int nx, double tolerance)
{
    std::vector<opt::ad_scalar> ad;
    for (const double v : z) ad.emplace_back(v, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(z.size())));
    const auto e = pr.events(opt::ad_boundary(ad, static_cast<int>(pr.phases.size()), nx));
    ASSERT_EQ(e.size(), pr.constraints.size());
    for (std::size_t i = 0; i < e.size(); ++i) {
        const double v = e[i].value();
        EXPECT_GE(v, pr.constraints[i].lower - tolerance) << pr.constraints[i].name;
        EXPECT_LE(v, pr.constraints[i].upper + tolerance) << pr.constraints[i].name;
    }
}

} // namespace

TEST(ps_problems, elliptic_double_rendezvous_is_met_by_mars_and_earth_states)
{
    // Mars's orbit in polar components at true anomaly th (perihelion on the x axis,
    // mu = 1, p = a (1 - e^2)): r = p / (1 + e cos th), u = e sin th / sqrt(p), v = (1 + e
    // cos th) / sqrt(p); Earth circular, (1, theta, 0, 1). A path that leaves Earth at
    // theta0, meets Mars anywhere on its orbit and ends where Earth is (theta(T) = theta0 +
    // T - 2 pi) meets every event, whatever the times and angles.
    const auto pr = opt::problem_by_name("earth-mars-earth-rendezvous-elliptic");
    EXPECT_EQ(pr.model, ocpaudit::sail2d_polar::model_id);
    constexpr double a = 1.524, e = 0.0935, two_pi = 6.283185307179586;
    const double p = a * (1.0 - e * e);
    for (const double th : {-2.0, 0.0, 3.141592653589793}) {
        const double theta0 = -0.95, t1 = 7.2, t = 14.47;
        const double rm = p / (1.0 + e * std::cos(th)), um = e * std::sin(th) / std::sqrt(p),
                     vm = (1.0 + e * std::cos(th)) / std::sqrt(p);
        const std::vector<double> z{1.0,  theta0, 0.0, 1.0, rm,  th, um, vm, 0.0, t1,
                                    rm,   th,     um,  vm,  1.0, theta0 + t - two_pi, 0.0, 1.0, t1, t};
        expect_events_met(pr, z, 4, 1e-12);
    }
}

TEST(ps_problems, rate_limited_rendezvous_is_posed_on_sail2d_rate)
{
    // Five states (alpha appended), one control bounded by alpha_dot_max, the circular
    // rendezvous's seven events on r, theta, u, v alone (alpha free at both ends).
    const auto pr = opt::problem_by_name("earth-mars-rendezvous-rate");
    EXPECT_EQ(pr.model, "sail2d-rate");
    EXPECT_EQ(pr.parameters.at("alpha_dot_max"), opt::rendezvous_rate_bound);
    ASSERT_EQ(pr.phases.size(), 1U);
    EXPECT_EQ(pr.phases[0].guess_x0.size(), 5);
    EXPECT_EQ(pr.phases[0].guess_control.size(), 1);
    const double vm = 1.0 / std::sqrt(1.524);
    for (const double alpha : {-1.0, 0.3}) {
        const std::vector<double> z{1.0, 0.0, 0.0, 1.0, alpha, 1.524, 4.3, 0.0, vm, -alpha, 0.0, 7.0};
        expect_events_met(pr, z, 5, 1e-12);
    }
}

// A segment whose controls are the steering law of a costate line (ps_phase::steering):
// on the flyby's mesh [0, 0.49, 0.51, 1] the middle segment's primer is close to a
// line over its 0.057 TU. With the slopes held at the costate equation's (dlambda/dt at
// the segment's middle node) and the values free, the NLP lands next to the
// free-control optimum, and the segment's costates (fitted to the line and to the
// neighbours) keep the Hamiltonian of its neighbours and agree with its controls.
TEST(pseudospectral, a_steering_line_segment_lands_next_to_the_free_control_optimum)
{
    opt::ps_settings s;
    s.nodes = 16;
    auto problem = opt::meshed(opt::earth_mars_flyby(), {{0.49, 0.51}});
    const auto free = opt::solve_pseudospectral(problem, s);
    ASSERT_TRUE(free.converged) << free.status;
    const auto& mid = free.phases[1];
    const int n = static_cast<int>(mid.time.size()), k0 = n / 2;
    const ocpaudit::sail2d_polar m(0.17, 1.0);
    std::array<double, 4> x{}, lam{}, dl{};
    std::array<double, 1> u{mid.controls(k0, 0)};
    for (int j = 0; j < 4; ++j) {
        x[static_cast<std::size_t>(j)] = mid.states(k0, j);
        lam[static_cast<std::size_t>(j)] = mid.costates(k0, j);
    }
    m.costate_dynamics(x, u, lam, dl);
    opt::steering_line line;
    line.components = {2, 3};
    line.costate = mid.costates.row(k0).transpose();
    line.t_ref = mid.time(k0);
    line.value = mid.costates.row(k0).rightCols(2).transpose();
    line.slope = Eigen::Vector2d(dl[2], dl[3]);
    line.held = {2, 3};
    problem.phases[1].steering = line;
    s.mu_init = 1e-9; // a warm start next to the optimum, as the primer brackets take it
    const auto r = opt::solve_pseudospectral(problem, s, &free);
    ASSERT_EQ(r.status, "Solve_Succeeded");
    EXPECT_LT(r.iterations, 30);
    EXPECT_LT(r.max_violation, 1e-10);
    // NOTE: restricting a fiftieth of the phase to a line's law can only lengthen the
    // minimum time, by a second-order amount in the primer's curvature there
    // (measured: see the printout); 1e-7 TU is 8 minutes.
    std::printf("[steering line] free %.10f TU, on the line %.10f TU (+%.2e), %d iterations\n", free.objective,
                r.objective, r.objective - free.objective, r.iterations);
    EXPECT_GE(r.objective, free.objective - 1e-9);
    EXPECT_LT(r.objective - free.objective, 1e-7);
    const auto& seg = r.phases[1];
    ASSERT_EQ(seg.line_value.size(), 2);
    EXPECT_EQ(seg.line_slope, line.slope) << "held";
    double worst_h = 0.0, worst_angle = 0.0;
    const double h_ref = r.phases[0].hamiltonian(0);
    for (int k = 0; k < n; ++k) {
        worst_h = std::max(worst_h, std::abs(seg.hamiltonian(k) - h_ref)); // relative to F = 1
        for (int j = 0; j < 4; ++j) {
            x[static_cast<std::size_t>(j)] = seg.states(k, j);
            lam[static_cast<std::size_t>(j)] = seg.costates(k, j);
        }
        m.optimal_control(x, lam, u);
        worst_angle = std::max(worst_angle, std::abs(std::remainder(u[0] - seg.controls(k, 0), 3.141592653589793)));
    }
    // The costates around the segment are the free solution's: the line carries their
    // scale (minimum time: H = 0 sets it) from one neighbour to the other.
    double worst_costate = 0.0;
    for (const int ph : {0, 2})
        worst_costate = std::max(worst_costate, (r.phases[static_cast<std::size_t>(ph)].costates - free.phases[static_cast<std::size_t>(ph)].costates).cwiseAbs().maxCoeff() /
                                                    free.phases[static_cast<std::size_t>(ph)].costates.cwiseAbs().maxCoeff());
    std::printf("[steering line] segment H off the first phase's by %.2e (F = 1), law of its costates off its controls by %.2e rad, "
                "neighbours' costates off the free solution's by %.2e relative\n", worst_h, worst_angle, worst_costate);
    EXPECT_LT(worst_costate, 1e-3);
    // NOTE: the neighbours' Hamiltonian to 1e-6 (the audit's spread threshold) and the
    // law to 1e-3 rad (0.06 deg; the audit allows 0.5 deg): the line's curvature error
    // over the segment's half width h, p'' h^2 / (2 |p|), is ~1e-3 rad at 0.029 TU
    // (1.3e-2 rad measured over [0.45, 0.55], h = 0.14 TU).
    EXPECT_LT(worst_h, 1e-6);
    EXPECT_LT(worst_angle, 1e-3);
}

// The primer-bracket stage on the rendezvous's switch knot (admitted with a
// bracket_min_width of a whole phase): the bracket replaces the knot around the line's
// closest approach, is solved, and the objective guard decides. The swing there is not
// a primer null (tau = 0.068 TU), so a line over t_c -+ 4 tau is a poor model and the
// bracketed time is longer than the knot alone: not kept, the result is the knot's.
TEST(switch_knots, a_primer_bracket_on_a_swing_that_is_no_null_is_solved_and_not_kept)
{
    auto [s, mesh] = rendezvous_on_a_switch_knot();
    mesh.refinement.max_passes = 0;
    const auto plain = opt::solve_on_fixed_mesh(opt::earth_mars_rendezvous(), s, mesh);
    ASSERT_TRUE(plain.result.converged);
    mesh.primer_bracket_factor = 4.0;
    mesh.bracket_min_width = 1.0;
    const auto m = opt::solve_on_fixed_mesh(opt::earth_mars_rendezvous(), s, mesh);
    ASSERT_TRUE(m.primer_pass.has_value());
    ASSERT_EQ(m.primer_brackets.size(), 1u);
    const auto& b = m.primer_brackets[0];
    std::printf("[primer bracket] [%.7f, %.7f] TU around the knot %.7f; guess null at %.7f within %.3e (tau %.3e); "
                "%s after %d iterations, %.10f TU against %.10f\n",
                b.from, b.to, b.knot, b.guess_center, b.guess_miss, b.guess_tau, m.primer_pass->status.c_str(),
                m.primer_pass->iterations, m.primer_pass->objective, plain.result.objective);
    EXPECT_LT(b.from, b.knot);
    EXPECT_GT(b.to, b.knot);
    EXPECT_NEAR(b.to - b.from, 2.0 * 4.0 * b.guess_tau, 1e-12) << "t_c -+ 4 tau (no neighbour closer)";
    EXPECT_GT(b.guess_tau, 1e-3 * 7.0) << "a swing, not a null";
    ASSERT_TRUE(m.primer_pass->status == "Solve_Succeeded" || !m.primer_pass->kept);
    EXPECT_GT(m.primer_pass->objective, plain.result.objective) << "a line is a poor model of this swing";
    EXPECT_FALSE(m.primer_pass->kept);
    ASSERT_EQ(m.result.phases.size(), 2u) << "the knot's mesh stands";
    EXPECT_EQ(m.result.objective, plain.result.objective);
}
