// Oracles for the minimum lightness number on knotted legs (minimum_lightness_on_mesh),
// at a resolution small enough for the default test set (16 nodes per segment, knots
// from a 20-node solve, one switch knot per leg, no refinement: ~15 s):
// - the root: the kept solution's total time is the synodic period to what the beta
//   tolerance allows (|dT/dbeta| times it), its beta lies inside the range, the range's
//   ends bracket S, and T falls as beta grows along the evaluated betas;
// - the root agrees with the committed file's beta (20 nodes from 60, brackets and wrap
//   knots; case minimum_beta_cycler_segmented) to the discretisation difference;
// - a range whose ends do not bracket S is a result (converged = false), not thrown,
//   and a range out of order is refused (input_error).

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/optimizer/fixed_mesh.hpp"
#include "ocpaudit/optimizer/minimum_lightness.hpp"
#include "ocpaudit/optimizer/pseudospectral.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace opt = ocpaudit::optimizer;

namespace {

opt::ps_settings coarse_settings()
{
    opt::ps_settings s;
    s.nodes = 16;
    s.periodic_controls = true;
    return s;
}

opt::fixed_mesh_settings coarse_mesh()
{
    opt::fixed_mesh_settings m;
    m.coarse_nodes = 20;
    m.segments = 1;
    m.switch_knots = 1;
    m.refinement.max_passes = 0;
    return m;
}

// NOTE: T(beta) falls by 0.3667 TU from beta = 0.28 to 0.32 (measured at these
// settings: 13.6040 and 13.2373 TU), |dT/dbeta| ~ 9.2 TU; a final bracket of width
// beta_tolerance then leaves |T - S| <= 9.2 beta_tolerance at its better end. Twice that
// is the bound.
constexpr double slope_bound = 2.0 * 9.2;
constexpr double beta_tolerance = 1e-7;

// NOTE: the committed root on the finer mesh is 0.3001249758609262 (cases README); this
// mesh's root is 0.3001260842 (measured at tol 1e-10 in beta): 1.1e-6 apart, the
// discretisation difference of 16 against 20 nodes per segment without the wrap knots.
constexpr double committed_root = 0.3001249758609262;
constexpr double discretisation_bound = 1e-5;

} // namespace

TEST(minimum_lightness_on_mesh, root_meets_the_synodic_period_between_its_bracketing_betas)
{
    const double lo = 0.29, hi = 0.31;
    const auto r = opt::minimum_lightness_on_mesh(coarse_settings(), coarse_mesh(), lo, hi, beta_tolerance);
    ASSERT_TRUE(r.converged);
    ASSERT_GE(r.steps.size(), 3u);
    EXPECT_GT(r.steps[0].total_time, r.synodic_period) << "T(lo) must exceed S";
    EXPECT_LE(r.steps[1].total_time, r.synodic_period) << "T(hi) must not exceed S";
    EXPECT_GT(r.beta, lo);
    EXPECT_LT(r.beta, hi);
    EXPECT_NEAR(r.solution.objective, r.synodic_period, slope_bound * beta_tolerance);
    EXPECT_NEAR(r.beta, committed_root, discretisation_bound);
    // T falls as beta grows: compared only between betas 1e-4 apart (T then differs by
    // ~1e-3 TU), since the same beta can end 7e-8 TU apart by its warm start.
    auto steps = r.steps;
    std::sort(steps.begin(), steps.end(), [](const auto& a, const auto& b) { return a.beta < b.beta; });
    for (std::size_t i = 0; i < steps.size(); ++i)
        for (std::size_t j = i + 1; j < steps.size(); ++j)
            if (steps[j].beta - steps[i].beta > 1e-4) {
                EXPECT_LT(steps[j].total_time, steps[i].total_time)
                    << "beta " << steps[i].beta << " -> " << steps[j].beta;
            }
}

TEST(minimum_lightness_on_mesh, a_range_that_does_not_bracket_the_root_is_reported_not_thrown)
{
    const auto r = opt::minimum_lightness_on_mesh(coarse_settings(), coarse_mesh(), 0.31, 0.32, beta_tolerance);
    EXPECT_FALSE(r.converged);
    ASSERT_EQ(r.steps.size(), 2u);
    EXPECT_LT(r.steps[0].total_time, r.synodic_period);
    EXPECT_LT(r.steps[1].total_time, r.synodic_period);
}

TEST(minimum_lightness_on_mesh, refuses_a_range_out_of_order)
{
    EXPECT_THROW((void)opt::minimum_lightness_on_mesh(coarse_settings(), coarse_mesh(), 0.31, 0.29),
                 ocpaudit::input_error);
    EXPECT_THROW((void)opt::minimum_lightness_on_mesh(coarse_settings(), coarse_mesh(), 0.0, 0.29),
                 ocpaudit::input_error);
}
