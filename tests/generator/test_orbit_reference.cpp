// The 3-D reference extremals (producers/generator, orbit_transfer_problem.hpp:
// sail3d-spherical, beta = 0.17, Earth and Mars on their Table 9 orbits, Stevens
// 2002 chapter IV) against the thesis and against their own conditions.

#include "ocpaudit/core/orbit.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/generator/orbit_reference.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gen = ocpaudit::generator;
namespace units = ocpaudit::units;

namespace {

/// Newton's acceptance (shooting_settings::accept_tolerance).
constexpr double newton_tolerance = 1e-10;
/// The conditions at the nodes of a committed file: Newton's residual plus the
/// integration error of the samples (as test_reference.cpp).
constexpr double committed_condition_tolerance = 1e-10;

} // namespace

TEST(orbit_reference, the_embedded_planar_extremal_is_a_3d_extremal_on_circular_coplanar_orbits)
{
    // At s = 0 (circular coplanar orbits) the planar extremal, embedded by
    // omega_theta = v / r, lambda_r += lambda_v omega_theta, lambda_omega_theta =
    // lambda_v r, must meet all 9 conditions of the 3-D rendezvous: the 2-D and
    // 3-D models agree at phi = 0, delta = pi/2 and the transversality conditions
    // reduce to lambda_theta = 0 (orbit_reference.hpp).
    const auto& planar_problem = gen::find_transfer_problem("earth-mars-rendezvous");
    const auto planar = gen::solve_reference(planar_problem);
    ASSERT_TRUE(planar.converged);
    const auto& problem = *gen::find_orbit_transfer_problem("earth-mars-rendezvous-3d");
    const auto orbits = gen::orbits_of(problem, 0.0);
    const auto y0 = gen::initial_extremal_state(planar_problem, planar.shooting.z);
    const double omega_theta = y0[3] / y0[0];
    std::vector<double> z{y0[4] + y0[7] * omega_theta, 0.0, 0.0, y0[6], y0[7] * y0[0], 0.0, planar.shooting.z[3],
                          -(orbits.departure.raan + orbits.departure.arg_periapsis),
                          planar.final_state[1] - (orbits.arrival.raan + orbits.arrival.arg_periapsis)};
    const ocpaudit::sail3d_spherical model(problem.beta, 1.0);
    const auto e = gen::evaluate_orbit_residual(problem, model, orbits, z, {});
    ASSERT_TRUE(e.ok);
    for (std::size_t i = 0; i < e.residual.size(); ++i)
        EXPECT_NEAR(e.residual[i], 0.0, newton_tolerance) << "condition " << i;
}

TEST(orbit_reference, earth_mars_flyby_3d_matches_the_thesis)
{
    const auto& problem = *gen::find_orbit_transfer_problem("earth-mars-flyby-3d");
    const auto ext = gen::solve_orbit_reference(problem);
    ASSERT_TRUE(ext.converged) << ext.how_guessed;
    EXPECT_LT(ext.solution.residual_norm, 1e-12);
    const double days = ext.solution.z[gen::z_tf] * units::tu_days();
    EXPECT_NEAR(days, 137.83, 0.01) << "measured (producers/generator/README.md)";
    EXPECT_NEAR(days, 138.0, 0.5) << "thesis chapter IV: 138 days";
    const auto& y = ext.final_state;
    for (std::size_t i = 9; i < 12; ++i) EXPECT_NEAR(y[i], 0.0, 1e-12) << "velocity free => its costate vanishes";
}

TEST(orbit_reference, earth_mars_rendezvous_3d_against_the_thesis)
{
    const auto& problem = *gen::find_orbit_transfer_problem("earth-mars-rendezvous-3d");
    const auto ext = gen::solve_orbit_reference(problem);
    ASSERT_TRUE(ext.converged) << ext.how_guessed;
    EXPECT_LT(ext.solution.residual_norm, 1e-12);
    const double years = units::tu_to_years(ext.solution.z[gen::z_tf]);
    EXPECT_NEAR(years, 0.9704, 1e-4) << "measured (producers/generator/README.md)";
    // NOTE: the thesis's 1.01 years is 0.040 years longer; the README measures
    // why (our coplanar elliptic variant gives the thesis's own 2-D 0.977).
    EXPECT_LT(years, 1.01) << "thesis chapter IV: 1.01 years; a shorter extremal exists";
    EXPECT_EQ(ext.steps.size(), 4u);
    EXPECT_EQ(ext.steps.front().converged_seeds, ext.steps.front().seeds);
}

TEST(orbit_reference, committed_files_start_on_earth_and_end_at_mars)
{
    struct expected {
        std::string file;
        bool rendezvous;
    };
    const std::vector<expected> files{
        {"earth_mars_rendezvous_3d/rendezvous_3d_20.h5", true},
        {"earth_mars_rendezvous_3d/rendezvous_3d_40.h5", true},
        {"earth_mars_flyby_3d/flyby_3d_20.h5", false},
        {"earth_mars_flyby_3d/flyby_3d_40.h5", false},
    };
    const auto& earth = ocpaudit::builtin_body_named("earth");
    const auto& mars = ocpaudit::builtin_body_named("mars");
    const ocpaudit::sail3d_spherical geometry(0.17, 1.0);
    for (const auto& e : files) {
        SCOPED_TRACE(e.file);
        const auto sol = ocpaudit::read_solution_in_process(std::string(OCPAUDIT_CASES_DIR) + "/" + e.file);
        ASSERT_EQ(sol.phases.size(), 1u);
        const auto& ph = sol.phases[0];
        ASSERT_TRUE(ph.costates && ph.hamiltonian);
        const Eigen::Index last = ph.nodes() - 1;
        const Eigen::VectorXd x0 = ph.states.row(0).transpose(), xf = ph.states.row(last).transpose();
        const auto c0 = ocpaudit::cartesian_of(geometry, x0), cf = ocpaudit::cartesian_of(geometry, xf);
        // The anomalies where the sail meets each orbit (in the orbit's plane).
        const double nu_earth = ocpaudit::true_anomaly_at_position(earth, c0.position);
        const double nu_mars = ocpaudit::true_anomaly_at_position(mars, cf.position);
        const auto pe = ocpaudit::state_at_true_anomaly(earth, nu_earth);
        const auto pm = ocpaudit::state_at_true_anomaly(mars, nu_mars);
        EXPECT_LT((c0.position - pe.position).norm(), committed_condition_tolerance);
        EXPECT_LT((c0.velocity - pe.velocity).norm(), committed_condition_tolerance);
        EXPECT_LT((cf.position - pm.position).norm(), committed_condition_tolerance);
        if (e.rendezvous) {
            EXPECT_LT((cf.velocity - pm.velocity).norm(), committed_condition_tolerance);
        } else {
            for (int j = 3; j < 6; ++j)
                EXPECT_NEAR((*ph.costates)(last, j), 0.0, committed_condition_tolerance) << "costate " << j;
        }
        EXPECT_LT(ph.hamiltonian->cwiseAbs().maxCoeff(), committed_condition_tolerance) << "H = 0 at every node";
    }
}
