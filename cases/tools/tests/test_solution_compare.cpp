// compare_solutions, the oracle of the reproduction tests: it must find the one
// changed number, never pass a NaN, and refuse different shapes.

#include "ocpaudit/case_tools/solution_compare.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace tools = ocpaudit::case_tools;

namespace {

ocpaudit::solution small()
{
    ocpaudit::solution sol;
    sol.model = "sail2d-polar";
    sol.parameters = {{"beta", 0.17}, {"mu", 1.0}};
    ocpaudit::phase ph;
    ph.time = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
    ph.states = Eigen::MatrixXd::Constant(5, 4, 1.0);
    ph.controls = Eigen::MatrixXd::Constant(5, 1, 0.2);
    ph.costates = Eigen::MatrixXd::Constant(5, 4, -3.0);
    sol.phases.push_back(ph);
    return sol;
}

} // namespace

TEST(solution_compare, identical_solutions_agree_exactly)
{
    const auto d = tools::compare_solutions(small(), small());
    EXPECT_TRUE(d.within(0.0));
    EXPECT_EQ(d.max_abs(), 0.0);
}

TEST(solution_compare, finds_the_one_changed_number)
{
    auto b = small();
    b.phases[0].states(3, 2) += 2e-9;
    const auto d = tools::compare_solutions(small(), b);
    EXPECT_FALSE(d.within(1e-9));
    EXPECT_TRUE(d.within(3e-9));
    bool found = false;
    for (const auto& ds : d.datasets)
        if (ds.dataset == "/phases/0/states") {
            found = true;
            EXPECT_EQ(ds.row, 3);
            EXPECT_EQ(ds.column, 2);
            EXPECT_NEAR(ds.max_abs, 2e-9, 1e-15);
        }
    EXPECT_TRUE(found);
}

TEST(solution_compare, nan_never_agrees)
{
    auto b = small();
    b.phases[0].controls(1, 0) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(tools::compare_solutions(small(), b).within(1e300));
}

TEST(solution_compare, different_shapes_and_missing_datasets_disagree)
{
    auto fewer = small();
    fewer.phases[0].states.conservativeResize(4, 4);
    EXPECT_FALSE(tools::compare_solutions(small(), fewer).within(1e300));
    auto no_costates = small();
    no_costates.phases[0].costates.reset();
    EXPECT_FALSE(tools::compare_solutions(small(), no_costates).within(1e300));
    auto other_model = small();
    other_model.model = "other";
    EXPECT_FALSE(tools::compare_solutions(small(), other_model).within(1e300));
}
