// The reference extremals (producers/generator) against the thesis (Stevens 2002,
// chapter III, beta = 0.17, circular coplanar orbits) and against physics:
// the Mars-Earth rendezvous is the time reversal of the Earth-Mars one.

#include "ocpaudit/core/units.hpp"
#include "ocpaudit/generator/reference_solution.hpp"
#include "ocpaudit/case_tools/solution_compare.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace gen = ocpaudit::generator;
namespace units = ocpaudit::units;

namespace {

const std::string cases_dir = OCPAUDIT_CASES_DIR;

/// What the solved extremals must satisfy at the nodes of a committed file:
/// Newton's residual (< 1e-12) plus the integration error of the samples.
constexpr double committed_condition_tolerance = 1e-10;
/// The mirrored files agree to their reproduction tolerance (CMakeLists.txt).
constexpr double mirror_tolerance = 1e-9;

} // namespace

TEST(reference, earth_mars_flyby_matches_the_thesis)
{
    const auto& problem = gen::find_transfer_problem("earth-mars-flyby");
    const auto ext = gen::solve_reference(problem);
    ASSERT_TRUE(ext.converged) << ext.shooting.message;
    EXPECT_LT(ext.shooting.residual_norm, 1e-12);
    const double tf = ext.shooting.z[3];
    EXPECT_NEAR(tf, 2.8494, 5e-5) << "known flyby answer, 2.8494 TU";
    EXPECT_NEAR(units::tu_to_years(tf), 0.45, 0.005) << "thesis III.C: 0.45 years";
    const double v_inf = gen::relative_speed_to_target(problem, ext.final_state) * units::vu_km_s();
    EXPECT_NEAR(v_inf, 8.69, 0.005) << "Mars approach speed, km/s";
    EXPECT_NEAR(ext.final_state[0], 1.524, 1e-12) << "r(tf) = Mars radius";
    EXPECT_NEAR(ext.final_state[6], 0.0, 1e-12) << "u(tf) free => lambda_u(tf) = 0";
    EXPECT_NEAR(ext.final_state[7], 0.0, 1e-12) << "v(tf) free => lambda_v(tf) = 0";
}

TEST(reference, earth_mars_rendezvous_matches_the_thesis)
{
    const auto& problem = gen::find_transfer_problem("earth-mars-rendezvous");
    const auto ext = gen::solve_reference(problem);
    ASSERT_TRUE(ext.converged) << ext.shooting.message;
    const double years = units::tu_to_years(ext.shooting.z[3]);
    EXPECT_NEAR(years, 1.1134, 1e-4) << "expected 1.1134 years";
    EXPECT_GE(years, 1.11) << "thesis III.C: 1.11 to 1.116 years";
    EXPECT_LE(years, 1.116) << "thesis III.C: 1.11 to 1.116 years";
    EXPECT_NEAR(ext.final_state[1], 4.3264, 1e-4) << "expected final angle (thesis: 4.337 rad)";
    EXPECT_NEAR(ext.final_state[2], 0.0, 1e-12) << "u(tf) = 0";
    EXPECT_NEAR(ext.final_state[3], 1.0 / std::sqrt(1.524), 1e-12) << "v(tf) = Mars circular speed";
}

TEST(reference, committed_files_meet_their_boundary_conditions)
{
    struct expected {
        std::string file;
        double r0, v0, rf;
        bool rendezvous;
    };
    const std::vector<expected> files{
        {"earth_mars_flyby/flyby_16.h5", 1.0, 1.0, 1.524, false},
        {"earth_mars_flyby/flyby_40.h5", 1.0, 1.0, 1.524, false},
        {"earth_mars_rendezvous/rendezvous_40.h5", 1.0, 1.0, 1.524, true},
        {"earth_mars_rendezvous/rendezvous_60.h5", 1.0, 1.0, 1.524, true},
        {"mars_earth_rendezvous/rendezvous_40.h5", 1.524, 1.0 / std::sqrt(1.524), 1.0, true},
    };
    for (const auto& e : files) {
        SCOPED_TRACE(e.file);
        const auto sol = ocpaudit::read_solution_in_process(cases_dir + "/" + e.file);
        ASSERT_EQ(sol.phases.size(), 1u);
        const auto& ph = sol.phases[0];
        ASSERT_TRUE(ph.costates && ph.hamiltonian);
        const Eigen::Index last = ph.nodes() - 1;
        EXPECT_EQ(ph.t0(), 0.0);
        EXPECT_EQ(ph.states(0, 0), e.r0);
        EXPECT_EQ(ph.states(0, 3), e.v0);
        EXPECT_NEAR(ph.states(last, 0), e.rf, committed_condition_tolerance);
        if (e.rendezvous) {
            EXPECT_NEAR(ph.states(last, 2), 0.0, committed_condition_tolerance);
            EXPECT_NEAR(ph.states(last, 3), 1.0 / std::sqrt(e.rf), committed_condition_tolerance);
        } else {
            EXPECT_NEAR((*ph.costates)(last, 2), 0.0, committed_condition_tolerance);
            EXPECT_NEAR((*ph.costates)(last, 3), 0.0, committed_condition_tolerance);
        }
        EXPECT_LT(ph.hamiltonian->cwiseAbs().maxCoeff(), committed_condition_tolerance) << "H = 0 at every node";
        EXPECT_EQ(ph.costates->col(1).cwiseAbs().maxCoeff(), 0.0) << "lambda_theta = 0 (theta_f free)";
    }
}

TEST(reference, mars_earth_is_the_time_reversal_of_earth_mars)
{
    // x~(t) = (r, theta(T) - theta(T - t), -u, v)(T - t) with alpha~ = -alpha(T - t)
    // solves the sail equations; min time is preserved, and with f~ = -P f,
    // P = diag(1, -1, -1, 1), H~ = 0 gives lambda~(t) = -P lambda(T - t).
    // LGL nodes are symmetric, so node i of one file is node N-1-i of the other.
    const auto em = ocpaudit::read_solution_in_process(cases_dir + "/earth_mars_rendezvous/rendezvous_40.h5");
    const auto me = ocpaudit::read_solution_in_process(cases_dir + "/mars_earth_rendezvous/rendezvous_40.h5");
    const auto& a = em.phases.at(0);
    const auto& b = me.phases.at(0);
    ASSERT_EQ(a.nodes(), b.nodes());
    const Eigen::Index n = a.nodes();
    const double T = a.tf(), theta_T = a.states(n - 1, 1);
    const std::array<double, 4> state_sign{1.0, -1.0, -1.0, 1.0}, costate_sign{-1.0, 1.0, 1.0, -1.0};
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Index k = n - 1 - i;
        EXPECT_NEAR(b.time(i), T - a.time(k), mirror_tolerance);
        for (int j = 0; j < 4; ++j) {
            const double mirrored = j == 1 ? theta_T - a.states(k, 1) : state_sign[j] * a.states(k, j);
            EXPECT_NEAR(b.states(i, j), mirrored, mirror_tolerance) << "node " << i << " state " << j;
            EXPECT_NEAR((*b.costates)(i, j), costate_sign[j] * (*a.costates)(k, j), mirror_tolerance)
                << "node " << i << " costate " << j;
        }
        EXPECT_NEAR(b.controls(i, 0), -a.controls(k, 0), mirror_tolerance) << "node " << i;
    }
}

TEST(reference, flyby_16_agrees_with_the_shared_sample)
{
    const std::string sample = std::string(OCPAUDIT_SHARED_DIR) + "/samples/flyby_sample.h5";
    if (!std::filesystem::exists(sample)) GTEST_SKIP() << "no shared sample at " << sample;
    auto ours = ocpaudit::read_solution_in_process(cases_dir + "/earth_mars_flyby/flyby_16.h5");
    auto theirs = ocpaudit::read_solution_in_process(sample);
    // NOTE: at tf lambda_u = lambda_v = 0 and the final control is arbitrary for
    // the steering law; the sample holds -1.8e-4 rad (from its ~1e-14 costates),
    // ours the left limit 0. That node is left out of the comparison.
    const Eigen::Index last = ours.phases[0].nodes() - 1;
    ours.phases[0].controls(last, 0) = theirs.phases[0].controls(last, 0);
    // NOTE: 1e-9: the sample's last two nodes differ by 1.3e-10 in u, v (ours
    // are step-sequence independent to 1e-14); every other value by < 4e-12.
    const auto diff = ocpaudit::case_tools::compare_solutions(theirs, ours);
    EXPECT_TRUE(diff.within(1e-9)) << "max |difference| " << diff.max_abs();
}
