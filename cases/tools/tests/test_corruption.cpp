// The corruption table (cases/tools/src/corruption.cpp): each entry changes
// exactly what its description says, by exactly the stated amount, and nothing else.

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/case_tools/corruption.hpp"
#include "ocpaudit/case_tools/solution_compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

namespace tools = ocpaudit::case_tools;

namespace {

constexpr double degree = std::numbers::pi / 180.0;
/// Round-off of one addition to values of order 1-10.
constexpr double roundoff = 1e-14;

/// A 16-node single-phase solution with distinct values everywhere.
ocpaudit::solution sixteen_nodes()
{
    ocpaudit::solution sol;
    sol.source = "synthetic.h5";
    sol.model = "sail2d-polar";
    sol.parameters = {{"beta", 0.17}, {"mu", 1.0}};
    ocpaudit::phase ph;
    const int n = 16;
    ph.time = ocpaudit::lgl_times(n, 0.0, 2.85);
    ph.states.resize(n, 4);
    ph.controls.resize(n, 1);
    Eigen::MatrixXd lambda(n, 4);
    for (int i = 0; i < n; ++i) {
        ph.states.row(i) << 1.0 + 0.03 * i, 0.1 * i, 0.01 * i, 1.0 - 0.02 * i;
        ph.controls(i, 0) = 0.5 - 0.03 * i;
        lambda.row(i) << -7.8 + 0.2 * i, 0.0, -1.4 - 0.1 * i, -13.0 + 0.8 * i;
    }
    ph.costates = lambda;
    ph.hamiltonian = Eigen::VectorXd::Zero(n);
    sol.phases.push_back(ph);
    return sol;
}

/// sixteen_nodes() with a second control column, as the 3-D sail's clock angle.
ocpaudit::solution sixteen_nodes_two_controls()
{
    auto sol = sixteen_nodes();
    auto& ph = sol.phases[0];
    ph.controls.conservativeResize(Eigen::NoChange, 2);
    for (Eigen::Index i = 0; i < ph.nodes(); ++i) ph.controls(i, 1) = -1.0 + 0.05 * static_cast<double>(i);
    return sol;
}

/// The datasets in which @p a and @p b differ (beyond round-off).
std::set<std::string> changed(const ocpaudit::solution& a, const ocpaudit::solution& b)
{
    std::set<std::string> out;
    for (const auto& d : tools::compare_solutions(a, b).datasets)
        if (!d.same_shape || d.max_abs > roundoff) out.insert(d.dataset);
    return out;
}

ocpaudit::solution corrupted(const std::string& name)
{
    auto sol = sixteen_nodes();
    tools::find_corruption(name).apply(sol);
    return sol;
}

} // namespace

TEST(corruption, the_table_has_the_eight_named_entries_once)
{
    std::set<std::string> names;
    for (const auto& c : tools::corruptions()) {
        EXPECT_TRUE(names.insert(std::string(c.name)).second) << c.name;
        EXPECT_FALSE(c.description.empty());
        EXPECT_NE(c.apply, nullptr);
    }
    EXPECT_EQ(names, (std::set<std::string>{"control-5deg", "control2-5deg", "state-1e-3", "wrong-beta", "time-stretch-1pct",
                                            "costate-flip", "steering-drift", "steering2-drift"}));
}

TEST(corruption, quarter_node_is_the_interior_node_nearest_a_quarter_of_the_time)
{
    const auto sol = sixteen_nodes();
    const auto& ph = sol.phases[0];
    const Eigen::Index q = tools::quarter_node(ph);
    ASSERT_GT(q, 0);
    ASSERT_LT(q, ph.nodes() - 1);
    const double target = 0.25 * ph.tf();
    for (Eigen::Index i = 1; i + 1 < ph.nodes(); ++i)
        EXPECT_LE(std::abs(ph.time(q) - target), std::abs(ph.time(i) - target)) << "node " << i;
}

TEST(corruption, control_5deg_moves_one_control_by_5_degrees)
{
    const auto a = sixteen_nodes(), b = corrupted("control-5deg");
    EXPECT_EQ(changed(a, b), std::set<std::string>{"/phases/0/controls"});
    const Eigen::Index q = tools::quarter_node(a.phases[0]);
    const Eigen::MatrixXd d = b.phases[0].controls - a.phases[0].controls;
    EXPECT_NEAR(d(q, 0), 5.0 * degree, roundoff);
    EXPECT_NEAR(d.cwiseAbs().sum(), 5.0 * degree, roundoff) << "no other node changes";
}

TEST(corruption, control2_5deg_moves_the_second_control_at_one_node_by_5_degrees)
{
    const auto a = sixteen_nodes_two_controls();
    const auto& ph = a.phases[0];
    auto b = a;
    tools::find_corruption("control2-5deg").apply(b);
    EXPECT_EQ(changed(a, b), std::set<std::string>{"/phases/0/controls"});
    const Eigen::Index q = tools::quarter_node(ph);
    const Eigen::MatrixXd d = b.phases[0].controls - ph.controls;
    EXPECT_NEAR(d(q, 1), 5.0 * degree, roundoff);
    EXPECT_NEAR(d.cwiseAbs().sum(), 5.0 * degree, roundoff) << "no other node, not the first control";
    auto one_control = sixteen_nodes();
    EXPECT_THROW(tools::find_corruption("control2-5deg").apply(one_control), ocpaudit::input_error)
        << "a model with one control has no second";
}

TEST(corruption, state_1e3_moves_one_radius_by_1e3)
{
    const auto a = sixteen_nodes(), b = corrupted("state-1e-3");
    EXPECT_EQ(changed(a, b), std::set<std::string>{"/phases/0/states"});
    const Eigen::Index q = tools::quarter_node(a.phases[0]);
    const Eigen::MatrixXd d = b.phases[0].states - a.phases[0].states;
    EXPECT_NEAR(d(q, 0), 1e-3, roundoff);
    EXPECT_NEAR(d.cwiseAbs().sum(), 1e-3, roundoff) << "only r at that node";
}

TEST(corruption, wrong_beta_changes_only_beta)
{
    const auto a = sixteen_nodes(), b = corrupted("wrong-beta");
    EXPECT_EQ(changed(a, b), std::set<std::string>{"/parameters@beta"});
    EXPECT_NEAR(b.parameters.at("beta"), 0.18, roundoff);
}

TEST(corruption, time_stretch_multiplies_every_time_by_1_01)
{
    const auto a = sixteen_nodes(), b = corrupted("time-stretch-1pct");
    EXPECT_EQ(changed(a, b), std::set<std::string>{"/phases/0/time"});
    for (Eigen::Index i = 0; i < a.phases[0].nodes(); ++i)
        EXPECT_DOUBLE_EQ(b.phases[0].time(i), 1.01 * a.phases[0].time(i));
}

TEST(corruption, costate_flip_negates_the_costates)
{
    const auto a = sixteen_nodes(), b = corrupted("costate-flip");
    EXPECT_EQ(changed(a, b), std::set<std::string>{"/phases/0/costates"});
    EXPECT_EQ(*b.phases[0].costates, -*a.phases[0].costates);
}

TEST(corruption, steering_drift_grows_linearly_to_3_degrees)
{
    const auto a = sixteen_nodes(), b = corrupted("steering-drift");
    EXPECT_EQ(changed(a, b), std::set<std::string>{"/phases/0/controls"});
    const auto& ph = a.phases[0];
    for (Eigen::Index i = 0; i < ph.nodes(); ++i)
        EXPECT_NEAR(b.phases[0].controls(i, 0) - ph.controls(i, 0), 3.0 * degree * ph.time(i) / ph.tf(), roundoff);
}

TEST(corruption, steering2_drift_grows_the_second_control_linearly_to_3_degrees)
{
    const auto a = sixteen_nodes_two_controls();
    const auto& ph = a.phases[0];
    auto b = a;
    tools::find_corruption("steering2-drift").apply(b);
    EXPECT_EQ(changed(a, b), std::set<std::string>{"/phases/0/controls"});
    for (Eigen::Index i = 0; i < ph.nodes(); ++i) {
        EXPECT_NEAR(b.phases[0].controls(i, 1) - ph.controls(i, 1), 3.0 * degree * ph.time(i) / ph.tf(), roundoff);
        EXPECT_EQ(b.phases[0].controls(i, 0), ph.controls(i, 0)) << "the first control is untouched, node " << i;
    }
    auto one_control = sixteen_nodes();
    EXPECT_THROW(tools::find_corruption("steering2-drift").apply(one_control), ocpaudit::input_error)
        << "a model with one control has no second";
}

TEST(corruption, bad_input_is_an_input_error)
{
    EXPECT_THROW((void)tools::find_corruption("control-6deg"), ocpaudit::input_error);
    auto no_costates = sixteen_nodes();
    no_costates.phases[0].costates.reset();
    EXPECT_THROW(tools::find_corruption("costate-flip").apply(no_costates), ocpaudit::input_error);
    auto no_beta = sixteen_nodes();
    no_beta.parameters.erase("beta");
    EXPECT_THROW(tools::find_corruption("wrong-beta").apply(no_beta), ocpaudit::input_error);
    auto two_nodes = sixteen_nodes();
    auto& ph = two_nodes.phases[0];
    ph.time = Eigen::Vector2d(0.0, 1.0);
    ph.states.conservativeResize(2, 4);
    ph.controls.conservativeResize(2, 1);
    EXPECT_THROW(tools::find_corruption("control-5deg").apply(two_nodes), ocpaudit::input_error)
        << "no interior node";
}
