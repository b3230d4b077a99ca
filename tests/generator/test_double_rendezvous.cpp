// The 3-D Earth-Mars-Earth double rendezvous of the generator
// (double_rendezvous.hpp: sail3d-spherical, beta = 0.17, Kepler phasing at
// Earth, Stevens 2002 chapter IV) against what must hold whatever the orbits.

#include "ocpaudit/core/orbit.hpp"
#include "ocpaudit/generator/double_rendezvous.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace gen = ocpaudit::generator;

TEST(double_rendezvous, return_anomaly_derivatives_are_keplers)
{
    // N = true_anomaly_after(nu_E, tf): M(N) = M(nu_E) + n tf with dM/dnu = n r^2 / h,
    // so dN/dnu_E = r(nu_E)^2 / r(N)^2 and dN/dtf = h / r(N)^2 (Table 9 Earth, e = 0.0167).
    const auto earth = ocpaudit::builtin_body_named("earth");
    const gen::double_rendezvous_options options;
    for (const double nu : {0.0, 1.3, 3.0, 5.2}) {
        const double tf = 15.1;
        const auto n = gen::double_rendezvous_return_anomaly(earth, nu, tf, options);
        const double h = 1e-6;
        const double d_nu = (ocpaudit::true_anomaly_after(earth, nu + h, tf) - ocpaudit::true_anomaly_after(earth, nu - h, tf)) / (2 * h);
        const double d_tf = (ocpaudit::true_anomaly_after(earth, nu, tf + h) - ocpaudit::true_anomaly_after(earth, nu, tf - h)) / (2 * h);
        EXPECT_NEAR(n.nu, ocpaudit::true_anomaly_after(earth, nu, tf), 1e-15);
        EXPECT_NEAR(n.d_nu_earth, d_nu, 1e-8) << "nu = " << nu;
        EXPECT_NEAR(n.d_tf, d_tf, 1e-8) << "nu = " << nu;
    }
}

TEST(double_rendezvous, the_concatenated_planar_legs_solve_the_offset_problem)
{
    // At the offset delta_0 by which the two single-leg extremals (6.9959289471 TU
    // each, producers/generator/README.md) miss Earth, the reachable set is born
    // where Earth is: H = 0 and lambda_theta = 0 meet H(tf) = lambda(tf) . dX_E/dt.
    const auto seed = gen::planar_double_rendezvous_seed();
    ASSERT_TRUE(seed.ok) << seed.failure;
    gen::double_rendezvous_options options;
    options.return_offset = seed.return_offset;
    const ocpaudit::sail3d_spherical model(gen::double_rendezvous_beta, 1.0);
    const auto e = gen::evaluate_double_rendezvous(model, gen::double_rendezvous_orbits(0.0), seed.z, options, {});
    ASSERT_TRUE(e.ok);
    for (std::size_t i = 0; i < e.residual.size(); ++i)
        EXPECT_LT(std::abs(e.residual[i]), 2e-9) << "condition " << i << " (the planar and 3-D integrations of one extremal differ by ~1e-9)";
    EXPECT_NEAR(seed.z[gen::dr::t1] + seed.z[gen::dr::t2], 2 * 6.9959289471, 1e-9);
}

TEST(double_rendezvous, circular_coplanar_orbits_give_the_planar_double_rendezvous)
{
    // Oracle: on circular coplanar orbits (s = 0) the 3-D two-phase solve must be
    // the 2-D circular double rendezvous of cases/earth_mars_earth_rendezvous,
    // 15.1013649301 TU = 2.403457 years (the pseudospectral optimizer's
    // ps_double_rendezvous_5x20_refined, cases/README.md; thesis Table 4: 2.41
    // years, 1.205 each leg). The legs mirror each other (equal T1, T2), and the
    // condition of nu_E, left out there (every rotation is an extremal), holds.
    gen::double_rendezvous_settings settings;
    settings.orbit_steps = 0;
    const auto ext = gen::solve_double_rendezvous(settings);
    ASSERT_TRUE(ext.converged);
    const auto& z = ext.solution.z;
    const double t1 = z[gen::dr::t1], t2 = z[gen::dr::t2];
    EXPECT_NEAR(t1 + t2, 15.1013649301, 1e-9) << "the optimizer's figure, to the 10 decimals it carries";
    EXPECT_NEAR(t1, t2, 1e-7) << "mirror legs";
    EXPECT_LT(std::abs(ext.evaluation.residual[gen::dr::nu_earth_condition]), 1e-8) << "rotation symmetry";
    const ocpaudit::sail3d_spherical model(gen::double_rendezvous_beta, 1.0);
    const double h_after = gen::spherical_hamiltonian(model, ext.evaluation.junction_after);
    EXPECT_NEAR(gen::spherical_hamiltonian(model, ext.evaluation.junction_before), h_after, 1e-8);
    EXPECT_GT(h_after, 0.1) << "H is not zero: the target moves (H(tf) = lambda(tf) . dX_E/dt)";
}

namespace {

const gen::double_rendezvous_extremal& table9_reference()
{
    static const gen::double_rendezvous_extremal ext = gen::solve_double_rendezvous();
    return ext;
}

} // namespace

TEST(double_rendezvous, earth_circular_and_mars_coplanar_give_the_2d_elliptic_double_rendezvous)
{
    // Oracle: continued to Earth circular and Mars coplanar elliptic (e = 0.0935),
    // the 3-D solve must be cases/earth_mars_earth_rendezvous_elliptic's
    // 14.4705035083 TU = 2.303052 years (the optimizer's
    // ps_double_rendezvous_elliptic_5x20_refined, cases/README.md; thesis 2.3
    // years), with its legs mirrored about Mars's apse line: Mars met at aphelion,
    // T1 = T2. (Earth circular: Mars's orbit orientation does not matter.)
    const auto& ext = table9_reference();
    ASSERT_TRUE(ext.converged);
    const auto table9 = gen::double_rendezvous_orbits(1.0);
    auto to = table9;
    to.departure.e = 0.0;
    to.departure.inclination = 0.0;
    to.arrival.inclination = 0.0;
    const ocpaudit::sail3d_spherical model(gen::double_rendezvous_beta, 1.0);
    const auto r = gen::continue_double_rendezvous(model, table9, to, ext.solution.z, 8, {});
    ASSERT_TRUE(r.converged) << r.message;
    const double t1 = r.z[gen::dr::t1], t2 = r.z[gen::dr::t2];
    EXPECT_NEAR(t1 + t2, 14.4705035083, 1e-9) << "the optimizer's figure, to the 10 decimals it carries";
    EXPECT_NEAR(t1, t2, 1e-7) << "legs mirrored about Mars's apse line";
    EXPECT_NEAR(std::remainder(r.z[gen::dr::nu_mars] - 3.14159265358979323846, 2 * 3.14159265358979323846), 0.0, 1e-7)
        << "Mars met at aphelion";
}

TEST(double_rendezvous, without_phasing_or_junction_the_total_is_the_sum_of_the_single_legs)
{
    // Oracle: Earth's return anomaly free and phase 2 leaving Mars at an anomaly of
    // its own, the 18 two-phase conditions are those of two independent single
    // legs (earth-mars-rendezvous-3d 6.0973516548 TU, mars-earth-rendezvous-3d), so
    // Newton from a perturbed guess must return their sum. (With the junction kept,
    // one Mars anomaly for both legs, the total is longer: the legs' optimal Mars
    // anomalies differ; producers/generator/README.md has the figure.)
    std::array<gen::newton_result, 2> legs;
    const std::array<const char*, 2> ids{"earth-mars-rendezvous-3d", "mars-earth-rendezvous-3d"};
    for (std::size_t k = 0; k < 2; ++k) {
        const auto leg = gen::solve_orbit_reference(*gen::find_orbit_transfer_problem(ids[k]));
        ASSERT_TRUE(leg.converged) << ids[k];
        legs[k] = leg.solution;
    }
    EXPECT_NEAR(legs[0].z[gen::z_tf], 6.0973516548, 1e-9) << "the committed single-leg reference";
    gen::double_rendezvous_options decoupled;
    decoupled.free_return = true;
    decoupled.separate_junction = true;
    std::vector<double> z(decoupled.unknowns());
    for (std::size_t i = 0; i < 6; ++i) {
        z[gen::dr::lambda0 + i] = legs[0].z[i];
        z[gen::dr::lambda1 + i] = legs[1].z[i];
    }
    z[gen::dr::t1] = legs[0].z[gen::z_tf] + 0.05;
    z[gen::dr::t2] = legs[1].z[gen::z_tf] - 0.05;
    z[gen::dr::nu_earth] = legs[0].z[gen::z_nu_departure];
    z[gen::dr::nu_mars] = legs[0].z[gen::z_nu_arrival] + 0.02;
    z[gen::dr::nu_return] = legs[1].z[gen::z_nu_arrival];
    z[gen::dr::nu_mars_depart] = legs[1].z[gen::z_nu_departure];
    const ocpaudit::sail3d_spherical model(gen::double_rendezvous_beta, 1.0);
    const auto r = gen::solve_double_rendezvous_on(model, gen::double_rendezvous_orbits(1.0), z, decoupled, false,
                                                   gen::double_rendezvous_shooting());
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_NEAR(r.z[gen::dr::t1] + r.z[gen::dr::t2], legs[0].z[gen::z_tf] + legs[1].z[gen::z_tf], 1e-10);
    EXPECT_NEAR(r.z[gen::dr::t1], legs[0].z[gen::z_tf], 1e-9);
}

TEST(double_rendezvous, table9_reference_meets_its_conditions)
{
    // The solve behind cases/earth_mars_earth_rendezvous_3d: 16 conditions below
    // Newton's acceptance, H constant through the Mars junction (T1 free) and equal
    // to lambda(tf) . dX_E/dt at tf (Earth's target moves).
    const auto& ext = table9_reference();
    ASSERT_TRUE(ext.converged);
    EXPECT_LT(ext.solution.residual_norm, gen::double_rendezvous_shooting().accept_tolerance);
    const ocpaudit::sail3d_spherical model(gen::double_rendezvous_beta, 1.0);
    const double h0 = gen::spherical_hamiltonian(model, gen::initial_double_rendezvous_state(ext.solution.z));
    EXPECT_NEAR(gen::spherical_hamiltonian(model, ext.evaluation.final_state), h0, 1e-10);
    EXPECT_NEAR(gen::spherical_hamiltonian(model, ext.evaluation.junction_after), h0, 1e-10);
}
