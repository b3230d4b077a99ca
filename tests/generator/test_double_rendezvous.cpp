// The 3-D Earth-Mars-Earth double rendezvous of the generator
// (double_rendezvous.hpp: sail3d-spherical, beta = 0.17, Kepler phasing at
// Earth, Stevens 2002 chapter IV) against what must hold whatever the orbits.

#include "ocpaudit/core/orbit.hpp"
#include "ocpaudit/generator/double_rendezvous.hpp"

#include <gtest/gtest.h>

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
    EXPECT_LT(ext.solution.residual_norm, gen::double_rendezvous_shooting().accept_tolerance);
    EXPECT_LT(std::abs(ext.evaluation.residual[gen::dr::nu_earth_condition]), 1e-8) << "rotation symmetry";
    const ocpaudit::sail3d_spherical model(gen::double_rendezvous_beta, 1.0);
    const double h_after = gen::spherical_hamiltonian(model, ext.evaluation.junction_after);
    EXPECT_NEAR(gen::spherical_hamiltonian(model, ext.evaluation.junction_before), h_after, 1e-8);
    EXPECT_GT(h_after, 0.1) << "H is not zero: the target moves (H(tf) = lambda(tf) . dX_E/dt)";
}
