// Checks against solutions whose properties are known exactly: an indirect
// extremal (every check passes), a Keplerian arc (the sail off, no costates),
// and corrupted copies that must be caught by the check aimed at them.

#include "ocpaudit/testing/extremal.hpp"

#include "ocpaudit/checks/audit.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/core/node_sets.hpp"
#include "ocpaudit/core/units.hpp"

#include <gtest/gtest.h>


namespace ocpaudit {
namespace {

using testing::flyby_extremal;

const check_result& find(const audit_report& r, const std::string& name)
{
    for (const auto& c : r.checks)
        if (c.name == name) return c;
    throw std::runtime_error("no check " + name);
}

audit_report audit(const solution& sol, audit_settings settings = default_audit_settings())
{
    const auto m = make_model(sol.model, sol.parameters);
    return run_audit(sol, *m, settings);
}

class extremal_audit : public ::testing::TestWithParam<int> {};

TEST_P(extremal_audit, every_check_passes_on_an_exact_extremal)
{
    const solution sol = flyby_extremal(GetParam());
    const audit_report r = audit(sol);
    for (const auto& c : r.checks) {
        if (c.name == "costate_reconstruction") {
            EXPECT_EQ(c.status, check_status::skipped) << "not asked (--reconstruct-costates), and the file has costates";
            continue;
        }
        EXPECT_EQ(c.status, check_status::pass) << c.name << " " << c.value << " " << c.detail;
    }
    EXPECT_EQ(r.verdict, check_status::pass);
    EXPECT_EQ(r.interpolant, interpolant_kind::steering) << "costates present: the steering law reconstructs the controls";
    // NOTE: the extremal is sampled from an integration at rtol 1e-13, and the
    // steering interpolant recomputes its controls from Lagrange costates, so
    // the re-propagation lands within the integrators' own error (rtol 1e-11).
    EXPECT_LT(find(r, "feasibility").value, 1e-8);
    EXPECT_LT(find(r, "steering_law").value, 1e-8) << "controls are the law's own, to rounding";
    EXPECT_LT(find(r, "hamiltonian_zero").value, 1e-11) << "the generator's Newton residual is 1.5e-14";
    EXPECT_GT(find(r, "second_order").value, -1e-12)
        << "the steering law picks the minimum of H; 0 to rounding at tf, where H does not depend on alpha";
}

INSTANTIATE_TEST_SUITE_P(nodes, extremal_audit, ::testing::Values(16, 40));

TEST(kepler_audit, sail_off_orbit_is_feasible_and_costate_checks_skip)
{
    // One circular period of radius 1.524 (Mars' orbit): the nodes are exact.
    const double a = 1.524, period = 2.0 * units::pi * std::pow(a, 1.5);
    const audit_report r = audit(testing::kepler_circular(20, a, period));
    EXPECT_EQ(find(r, "feasibility").status, check_status::pass);
    EXPECT_LT(find(r, "feasibility").value, 1e-8);
    EXPECT_EQ(find(r, "hamiltonian_zero").status, check_status::skipped) << "a Mayer cost: tf is not free";
    for (const char* name : {"hamiltonian_spread", "hamiltonian_file", "second_order", "steering_law", "adjoint"}) {
        EXPECT_EQ(find(r, name).status, check_status::skipped) << name;
        EXPECT_NE(find(r, name).detail.find("no costates"), std::string::npos) << name;
    }
    EXPECT_EQ(r.interpolant, interpolant_kind::lagrange);
    EXPECT_EQ(r.verdict, check_status::pass);
}

TEST(corrupted, state_node_off_by_1e3_fails_feasibility_at_that_node)
{
    solution sol = flyby_extremal(16);
    sol.phases[0].states(5, 0) += 1e-3;
    const audit_report r = audit(sol);
    const auto& f = find(r, "feasibility");
    EXPECT_EQ(f.status, check_status::fail);
    EXPECT_NEAR(f.value, 1e-3, 1e-6);
    EXPECT_NE(f.where.find("node 5, state r"), std::string::npos) << f.where;
    EXPECT_EQ(find(r, "steering_law").status, check_status::pass) << "this model's law depends on the costates only";
    EXPECT_EQ(find(r, "adjoint").status, check_status::pass);
    EXPECT_EQ(r.verdict, check_status::fail);
}

TEST(corrupted, control_node_off_by_5_degrees_fails_the_steering_law)
{
    solution sol = flyby_extremal(16);
    sol.phases[0].controls(4, 0) += 5.0 * units::pi / 180.0;
    const audit_report r = audit(sol);
    const auto& s = find(r, "steering_law");
    EXPECT_EQ(s.status, check_status::fail);
    EXPECT_NEAR(s.value, 5.0, 1e-6);
    EXPECT_NE(s.where.find("node 4"), std::string::npos) << s.where;
    EXPECT_EQ(find(r, "hamiltonian_spread").status, check_status::fail) << "H is off its constant at that node";
    // The steering interpolant ignores the file's controls and still flies the
    // states, but it disagrees with the node controls, so it witnesses nothing;
    // every reconstruction through the corrupted node moves the trajectory.
    const auto& f = find(r, "feasibility");
    EXPECT_EQ(f.status, check_status::fail) << f.detail;
    EXPECT_NE(f.detail.find("(not a witness: steering_law fails"), std::string::npos) << f.detail;
    EXPECT_GT(f.value, 1e-3) << "the best reconstruction through the node misses by 6e-3 (measured)";
    for (const auto& p : r.propagations) {
        if (p.interpolant == interpolant_kind::steering && p.integrator.kind == integrator_kind::odeint_rkf78) {
            EXPECT_LT(p.max_error.maxCoeff(), 1e-8) << "the steering rebuild flies the states";
        }
    }

    audit_settings steering = default_audit_settings();
    steering.interpolant = interpolant_kind::steering;
    EXPECT_EQ(find(audit(sol, steering), "feasibility").status, check_status::pass)
        << "chosen by the user, the steering interpolant alone judges";
}

TEST(corrupted, flipped_costates_fail_hamiltonian_and_second_order)
{
    solution sol = flyby_extremal(16);
    *sol.phases[0].costates *= -1.0;
    const audit_report r = audit(sol);
    EXPECT_EQ(find(r, "hamiltonian_zero").status, check_status::fail);
    EXPECT_NEAR(find(r, "hamiltonian_zero").value, 2.0, 1e-6) << "H = 1 - lambda.f = 2 with lambda.f = -1";
    EXPECT_EQ(find(r, "second_order").status, check_status::fail) << "-lambda maximises H";
    // NOTE: each node is judged at its best control within 1e-3 rad (a degenerate
    // minimum's allowance), so the negated d2H/du2 reads -1 + O(1e-3) (measured -0.99887).
    EXPECT_NEAR(find(r, "second_order").value, -1.0, 2e-3) << "d2H/du2 is negated at every node";
    EXPECT_EQ(find(r, "steering_law").status, check_status::fail);
    EXPECT_EQ(find(r, "hamiltonian_spread").status, check_status::pass) << "H is still constant (= 2)";
}

// NOTE: the check's value is the worst phase's; with two phases corrupted (5 and 2
// deg at a control node: H off its constant there), the detail must name both, the
// worse first, and not the clean third phase.
TEST(corrupted, every_phase_over_the_spread_threshold_is_named)
{
    solution sol = flyby_extremal(16);
    sol.phases.push_back(sol.phases[0]);
    sol.phases.push_back(sol.phases[0]);
    sol.phases[2].controls(4, 0) += 5.0 * units::pi / 180.0;
    sol.phases[0].controls(6, 0) += 2.0 * units::pi / 180.0;
    const auto m = make_model(sol.model, sol.parameters);
    const auto c = check_hamiltonian_spread(sol, *m, 1e-6);
    EXPECT_EQ(c.status, check_status::fail);
    EXPECT_NE(c.where.find("phase 2"), std::string::npos) << c.where;
    const auto two = c.detail.find("2 ("), zero = c.detail.find("0 (");
    ASSERT_NE(two, std::string::npos) << c.detail;
    ASSERT_NE(zero, std::string::npos) << c.detail;
    EXPECT_LT(two, zero) << "worst first: " << c.detail;
    EXPECT_EQ(c.detail.find("1 ("), std::string::npos) << "phase 1 is clean: " << c.detail;
    sol.phases.resize(1);
    EXPECT_EQ(check_hamiltonian_spread(sol, *m, 1e-6).detail, "") << "one phase: the value and where say it all";
}

namespace {
/// flyby_extremal(16) with node 7's primer set almost at the Sun line,
/// (lambda_u, lambda_v) = (0.5, -1e-4), and that node's state and costate.
struct sun_line_node {
    solution sol = flyby_extremal(16);
    static constexpr int node = 7;
    decltype(make_model(sol.model, sol.parameters)) m = make_model(sol.model, sol.parameters);
    std::vector<double> x, lambda;
    sun_line_node()
    {
        auto& ph = sol.phases[0];
        (*ph.costates)(node, 2) = 0.5;
        (*ph.costates)(node, 3) = -1e-4;
        for (int j = 0; j < 4; ++j) {
            x.push_back(ph.states(node, j));
            lambda.push_back((*ph.costates)(node, j));
        }
    }
};
} // namespace

// NOTE: a primer pointing almost at the Sun, (lambda_u, lambda_v) = (0.5, -1e-4): the
// minimum of H is 1.3e-4 rad inside edge-on and nearly degenerate (H - H* ~ |alpha -
// alpha*|^3); there d2H/du2 = beta/r^2 (6 lambda_u eps + 2 lambda_v) at alpha = pi/2 - eps.
// A control 1e-5 rad inside edge-on (1.2e-4 rad off the minimum) reads -1.7e-4 beta/r^2,
// yet it is a minimum to within its accuracy; the same node at the maximum of H is not.
TEST(second_order, a_control_next_to_a_degenerate_minimum_passes_and_a_maximum_fails)
{
    sun_line_node n;
    auto& ph = n.sol.phases[0];
    const int i = sun_line_node::node;
    ph.controls(i, 0) = units::pi / 2.0 - 1e-5;
    std::vector<double> u{ph.controls(i, 0)}, hess(1);
    n.m->hamiltonian_hessian_u(n.x, u, n.lambda, hess);
    ASSERT_LT(hess[0], 0.0) << "d2H/du2 at the node's own control is negative";
    const auto near = check_second_order(n.sol, *n.m, default_audit_settings().thresholds.second_order);
    EXPECT_EQ(near.status, check_status::pass) << near.value << " " << near.where;
    // The maximum of H for this primer: facing the Sun, alpha = 0 (d2H/du2 = -3 lambda_u beta/r^2).
    ph.controls(i, 0) = 0.0;
    const auto at_max = check_second_order(n.sol, *n.m, default_audit_settings().thresholds.second_order);
    EXPECT_EQ(at_max.status, check_status::fail) << at_max.value;
    EXPECT_NE(at_max.where.find("node 7"), std::string::npos) << at_max.where;
}

// The scale of second_order is max |d2H/du2| at the nodes' own controls; the evaluations at
// u -+ 1e-3 rad only judge. One node at alpha = 0.3, near the maximum of H of its primer
// (0.5, -1e-4), which is at alpha = 0: the value is the best of the three evaluations
// over the node's own |d2H/du2|, exactly.
TEST(second_order, the_scale_is_taken_at_the_nodes_own_controls)
{
    sun_line_node n;
    auto& ph = n.sol.phases[0];
    const int i = sun_line_node::node;
    phase one;
    one.time = ph.time.segment(i, 1);
    one.states = ph.states.middleRows(i, 1);
    one.controls = Eigen::MatrixXd::Constant(1, 1, 0.3);
    one.costates = Eigen::MatrixXd(ph.costates->middleRows(i, 1));
    n.sol.phases = {one};
    n.sol.knots.clear();
    std::vector<double> lambda(4), hess(1);
    for (int j = 0; j < 4; ++j) lambda[static_cast<std::size_t>(j)] = (*one.costates)(0, j);
    const auto d2 = [&](double alpha) {
        std::vector<double> u{alpha};
        n.m->hamiltonian_hessian_u(n.x, u, lambda, hess);
        return hess[0];
    };
    const double own = d2(0.3), best = std::max({own, d2(0.3 - 1e-3), d2(0.3 + 1e-3)});
    ASSERT_LT(best, 0.0);
    ASSERT_GT(std::max(std::abs(d2(0.3 - 1e-3)), std::abs(d2(0.3 + 1e-3))), std::abs(own)) << "a neighbour's |d2H/du2| is larger: the test discriminates";
    const auto r = check_second_order(n.sol, *n.m, default_audit_settings().thresholds.second_order);
    EXPECT_EQ(r.status, check_status::fail);
    EXPECT_DOUBLE_EQ(r.value, best / std::abs(own));
}

// NOTE: the sail's cone angle spans one period: edge-on at -pi/2 and +pi/2 is one sail.
// With the primer (0.5, -1e-4) the law is alpha* = pi/2 - 1.33e-4; a file control of
// -pi/2 + 1e-4 is 2.33e-4 rad (0.0134 deg) from it on the circle, not pi - 2.33e-4.
TEST(steering_law, angles_of_a_periodic_control_are_compared_on_the_circle)
{
    sun_line_node n;
    auto& ph = n.sol.phases[0];
    const int i = sun_line_node::node;
    std::vector<double> law(1);
    n.m->optimal_control(n.x, n.lambda, law);
    ASSERT_GT(law[0], units::pi / 2.0 - 2e-4) << "the law is just inside +pi/2";
    ph.controls(i, 0) = -units::pi / 2.0 + 1e-4;
    const auto edge_on = check_steering_law(n.sol, *n.m, 0.5);
    EXPECT_EQ(edge_on.status, check_status::pass) << edge_on.value << " " << edge_on.where;
    EXPECT_NEAR(edge_on.value, units::rad_to_deg(1e-4 + (units::pi / 2.0 - law[0])), 1e-9);
    ph.controls(i, 0) = 0.0; // facing the Sun: a quarter period away either way
    const auto facing = check_steering_law(n.sol, *n.m, 0.5);
    EXPECT_EQ(facing.status, check_status::fail);
    EXPECT_NEAR(facing.value, units::rad_to_deg(law[0]), 1e-9);
}

TEST(corrupted, control_beyond_its_bound_fails_control_bounds_at_that_node)
{
    solution sol = flyby_extremal(16);
    sol.phases[0].controls(7, 0) = units::pi / 2.0 + 0.01;
    audit_settings settings = default_audit_settings();
    settings.interpolant = interpolant_kind::linear;
    const audit_report r = audit(sol, settings);
    const auto& c = find(r, "control_bounds");
    EXPECT_EQ(c.status, check_status::fail);
    EXPECT_NEAR(c.value, 0.01, 1e-12);
    EXPECT_NE(c.where.find("node 7"), std::string::npos) << c.where;
}

TEST(corrupted, lagrange_overshoot_between_nodes_fails_control_bounds)
{
    // A control pressed against +pi/2 at the nodes of one half and -pi/2 at the
    // other: the global polynomial through them rings past the bounds in between.
    solution sol = testing::kepler_circular(16, 1.0, 1.0);
    for (Eigen::Index i = 0; i < 16; ++i) sol.phases[0].controls(i, 0) = (i < 8 ? 1.0 : -1.0) * units::pi / 2.0;
    const auto m = make_model(sol.model, sol.parameters);
    interpolant_cache controls(*m);
    const check_result lag = check_control_bounds(sol, *m, interpolant_kind::lagrange, 16, 1e-6, controls);
    EXPECT_EQ(lag.status, check_status::fail);
    EXPECT_NE(lag.where.find("between nodes"), std::string::npos) << lag.where;
    EXPECT_EQ(check_control_bounds(sol, *m, interpolant_kind::pchip, 16, 1e-6, controls).status, check_status::pass)
        << "pchip is monotone between nodes: it cannot overshoot";
}

TEST(corrupted, wrong_lightness_number_and_stretched_time_fail_feasibility)
{
    solution beta = flyby_extremal(16);
    beta.parameters["beta"] = 0.18;
    EXPECT_EQ(find(audit(beta), "feasibility").status, check_status::fail);

    solution stretched = flyby_extremal(16);
    stretched.phases[0].time *= 1.01;
    EXPECT_EQ(find(audit(stretched), "feasibility").status, check_status::fail);
}

TEST(feasibility, disagreeing_integrators_make_it_inconclusive_not_pass)
{
    const solution sol = flyby_extremal(16);
    audit_settings settings = default_audit_settings();
    settings.integrators = {{.kind = integrator_kind::odeint_rkf78},
                            {.kind = integrator_kind::odeint_dopri5, .rel_tol = 1e-6, .abs_tol = 1e-6}};
    const audit_report r = audit(sol, settings);
    const auto& f = find(r, "feasibility");
    EXPECT_EQ(f.status, check_status::inconclusive) << f.detail;
    EXPECT_LT(f.value, settings.thresholds.feasibility) << "the reference alone would pass";
    EXPECT_EQ(r.verdict, check_status::inconclusive);
}

// ---- feasibility witnesses (issue 17, item 3) ---------------------------------
// Feasibility asks whether the node states follow from a control consistent with
// the file. The node-value interpolants pass through the node controls by
// construction; the steering one rebuilds the control from the costates and is a
// control of the file only where the steering law agrees with the node controls.

const propagation_record& reference_record(const audit_report& r, interpolant_kind kind)
{
    for (const auto& p : r.propagations)
        if (p.phase == 0 && p.interpolant == kind && p.integrator.kind == integrator_kind::odeint_rkf78) return p;
    throw std::runtime_error("no record");
}

TEST(feasibility, costates_that_rebuild_another_control_do_not_fail_what_the_node_controls_fly)
{
    // A direct method's poor covector: lambda_u x 1.5 turns the steering law's
    // sail (tan alpha depends on lambda_u / lambda_v) by degrees, so the steering
    // rebuild flies another trajectory; the node controls, the law's own, are
    // untouched and fly the states under Lagrange interpolation. The costates
    // are the defect, and the H, adjoint and steering checks say so.
    solution sol = flyby_extremal(40);
    sol.phases[0].costates->col(2) *= 1.5;
    const audit_report r = audit(sol);
    const auto& f = find(r, "feasibility");
    EXPECT_EQ(f.status, check_status::pass) << f.detail;
    EXPECT_LT(f.value, 1e-9) << "Lagrange through the extremal's own controls (measured 4.4e-15 unperturbed)";
    EXPECT_NE(f.where.find("/lagrange"), std::string::npos) << "the witness that judged is named: " << f.where;
    EXPECT_NE(f.detail.find("(not a witness: steering_law fails"), std::string::npos) << f.detail;
    EXPECT_GT(reference_record(r, interpolant_kind::steering).max_error.maxCoeff(), 1e-4)
        << "judged by the steering rebuild, as before, it would fail";
    EXPECT_EQ(find(r, "steering_law").status, check_status::fail);
    EXPECT_EQ(find(r, "adjoint").status, check_status::fail);
    EXPECT_EQ(find(r, "hamiltonian_zero").status, check_status::fail);
    EXPECT_EQ(r.verdict, check_status::fail);
    // The judging witness ran with every integrator (the spread is judged), and its
    // records are in the report.
    int lagrange_records = 0;
    for (const auto& p : r.propagations) lagrange_records += p.interpolant == interpolant_kind::lagrange;
    EXPECT_EQ(lagrange_records, static_cast<int>(default_audit_settings().integrators.size()));
}

TEST(feasibility, the_steering_witness_counts_where_the_steering_law_agrees)
{
    // The exact flyby at 40 nodes: the steering law passes, so the verdict's
    // interpolant (steering) judges first and passes; no further record runs.
    const audit_report r = audit(flyby_extremal(40));
    const auto& f = find(r, "feasibility");
    EXPECT_EQ(f.status, check_status::pass) << f.detail;
    EXPECT_NE(f.where.find("/steering"), std::string::npos) << f.where;
    int lagrange_records = 0;
    for (const auto& p : r.propagations) lagrange_records += p.interpolant == interpolant_kind::lagrange;
    EXPECT_EQ(lagrange_records, 1) << "only the compared run with the reference integrator";
}

// ---- hp meshes (issue 18, items 1 and 2) ----------------------------------------
// The exact Earth-Mars rendezvous extremal sampled as hp producers lay a phase
// out (producers/generator --mesh): 10 intervals of 8 LGL or LGR nodes, 71 nodes
// that are no single set, and 15 intervals of 10 LGL nodes. One polynomial
// through them is Runge's phenomenon (0.49 rad under the steering interpolant
// before issue 18); a polynomial per interval is the representation the producer
// used, and the audit must pass as on the single-polynomial files.

solution rendezvous_hp(const std::string& stem)
{
    return read_solution_in_process(std::string(OCPAUDIT_SOURCE_DIR) + "/cases/earth_mars_rendezvous/" + stem + ".h5");
}

TEST(hp_mesh, the_exact_extremal_on_hp_meshes_passes_per_interval)
{
    // NOTE: the steering reconstruction's error is the costates' interpolation
    // error per interval: 7.5e-8 (LGL) and 1.5e-7 (LGR) at 10 x 8 (as the 60-node
    // single polynomial, 1.7e-7), 8.4e-10 at 15 x 10 (measured).
    for (const auto& [stem, bound] : std::vector<std::pair<std::string, double>>{
             {"rendezvous_hp_10x8_lgl", 2e-7}, {"rendezvous_hp_10x8_lgr", 3e-7}, {"rendezvous_hp_15x10_lgl", 1e-8}}) {
        solution sol = rendezvous_hp(stem);
        const phase_representation rep = represent(sol.phases[0]);
        EXPECT_NE(rep.from, phase_representation::source::single_set) << stem;
        EXPECT_NE(rep.from, phase_representation::source::none) << stem;
        EXPECT_EQ(rep.mesh.intervals(), stem.find("15x10") != std::string::npos ? 15u : 10u) << stem;
        const audit_report r = audit(sol);
        for (const auto& c : r.checks) EXPECT_NE(c.status, check_status::fail) << stem << " " << c.name << " " << c.detail;
        EXPECT_EQ(r.verdict, check_status::pass) << stem;
        EXPECT_LT(find(r, "feasibility").value, bound) << stem;
        // Without the file's mesh the nodes themselves reveal it: the same figures.
        sol.phases[0].mesh.reset();
        EXPECT_EQ(represent(sol.phases[0]).from, phase_representation::source::detected_mesh) << stem;
        EXPECT_EQ(find(audit(sol), "feasibility").value, find(r, "feasibility").value) << stem;
    }
}

TEST(hp_mesh, a_corrupted_state_node_on_an_hp_mesh_fails_feasibility_there)
{
    solution sol = rendezvous_hp("rendezvous_hp_10x8_lgl");
    sol.phases[0].states(30, 0) += 1e-3;
    const audit_report report = audit(sol);
    const auto& f = find(report, "feasibility");
    EXPECT_EQ(f.status, check_status::fail);
    // NOTE: no witness flies it, so the one that misses least reports: its own
    // path is 9e-5 off the extremal at node 30 (measured 9.1e-4 in all), 90x the threshold.
    EXPECT_GT(f.value, 5e-4);
    EXPECT_LT(f.value, 1.1e-3);
    EXPECT_NE(f.where.find("node 30, state r"), std::string::npos) << f.where;
}

TEST(hamiltonian_file, producer_values_are_compared_in_either_convention)
{
    solution sol = flyby_extremal(16);
    const auto m = make_model(sol.model, sol.parameters);
    EXPECT_EQ(check_hamiltonian_file(sol, *m, 1e-6).status, check_status::pass);
    *sol.phases[0].hamiltonian = sol.phases[0].hamiltonian->array() - 1.0; // lambda . f alone: -1
    const check_result lf = check_hamiltonian_file(sol, *m, 1e-6);
    EXPECT_EQ(lf.status, check_status::pass);
    EXPECT_NE(lf.detail.find("H - F"), std::string::npos);
    (*sol.phases[0].hamiltonian)(9) += 1e-3;
    EXPECT_EQ(check_hamiltonian_file(sol, *m, 1e-6).status, check_status::fail);
}

TEST(hamiltonian_zero, applies_to_minimum_time_only)
{
    solution sol = flyby_extremal(16);
    sol.cost = cost_kind::mayer;
    const auto m = make_model(sol.model, sol.parameters);
    EXPECT_EQ(check_hamiltonian_zero(sol, *m, 1e-6).status, check_status::skipped);
}

// NOTE: sail2d-rate's control (the sail's turning rate) enters H linearly: d2H/du2 = 0
// at every control, so the second-order check has nothing to judge and must say why
// rather than pass on a zero Hessian.
TEST(second_order, is_skipped_with_the_reason_when_the_control_enters_h_linearly)
{
    const auto m = make_model("sail2d-rate", {{"beta", 0.17}, {"mu", 1.0}, {"alpha_dot_max", 1.0}});
    ASSERT_TRUE(m->capabilities().control_enters_linearly);
    solution sol;
    sol.model = m->id();
    const auto r = check_second_order(sol, *m, default_audit_settings().thresholds.second_order);
    EXPECT_EQ(r.status, check_status::skipped);
    EXPECT_NE(r.detail.find("enters H linearly"), std::string::npos) << r.detail;
    EXPECT_NE(r.detail.find("Legendre-Clebsch does not apply"), std::string::npos) << r.detail;
}

// NOTE: sail2d-rate's law is bang-bang on the switching function lambda_alpha:
// alpha_dot = -alpha_dot_max sign(lambda_alpha). Five nodes at r = 1; the
// costates (1, 0, 0, 1, lambda_alpha) give max |lambda| = 1, so lambda_alpha is
// the relative switching value itself.
TEST(steering_law, a_linear_control_is_judged_where_the_switching_function_decides_it)
{
    const auto m = make_model("sail2d-rate", {{"beta", 0.17}, {"mu", 1.0}, {"alpha_dot_max", 1.0}});
    solution sol;
    sol.model = m->id();
    sol.parameters = {{"beta", 0.17}, {"mu", 1.0}, {"alpha_dot_max", 1.0}};
    phase ph;
    ph.time = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
    ph.states = Eigen::MatrixXd::Zero(5, 5);
    ph.states.col(0).setOnes();
    ph.states.col(3).setOnes();
    ph.controls = Eigen::MatrixXd::Constant(5, 1, 1.0);
    ph.costates = Eigen::MatrixXd::Zero(5, 5);
    ph.costates->col(0).setOnes();
    ph.costates->col(3).setOnes();
    ph.costates->col(4).setConstant(-0.01); // a bang: alpha_dot = +1, as flown
    sol.phases = {ph};
    auto r = check_steering_law(sol, *m, 1.0);
    EXPECT_EQ(r.status, check_status::pass) << r.detail;
    EXPECT_EQ(r.value, 0.0);
    EXPECT_NE(r.detail.find("the value is in deg/TU"), std::string::npos) << "a rate, not an angle: " << r.detail;

    sol.phases[0].controls(2, 0) = -1.0; // the other bang at a decided node
    r = check_steering_law(sol, *m, 1.0);
    EXPECT_EQ(r.status, check_status::fail);
    EXPECT_DOUBLE_EQ(r.value, units::rad_to_deg(2.0));
    EXPECT_EQ(r.where, "phase 0, node 2");

    // A singular-arc node: |lambda_alpha| = 5e-5 < 1e-4 with the wrong sign; the
    // law cannot judge it, the other nodes pass, so the check cannot pass.
    sol.phases[0].controls(2, 0) = 1.0;
    (*sol.phases[0].costates)(2, 4) = 5e-5;
    r = check_steering_law(sol, *m, 1.0);
    EXPECT_EQ(r.status, check_status::inconclusive) << r.detail;
    EXPECT_NE(r.detail.find("1 interior node(s) with |dH/du| < 0.0001 max |lambda|"), std::string::npos) << r.detail;

    // Every interior node undecided: nothing judged, inconclusive, never a pass.
    sol.phases[0].costates->col(4).setConstant(1e-6);
    r = check_steering_law(sol, *m, 1.0);
    EXPECT_EQ(r.status, check_status::inconclusive);
    EXPECT_TRUE(std::isnan(r.value));

    // A decided node off the law still fails beside undecided ones.
    (*sol.phases[0].costates)(1, 4) = 0.5; // law: alpha_dot = -1; flown +1
    r = check_steering_law(sol, *m, 1.0);
    EXPECT_EQ(r.status, check_status::fail);
    EXPECT_EQ(r.where, "phase 0, node 1");
}

} // namespace
} // namespace ocpaudit

