// ocpaudit_generator_study_double_rendezvous [jacobian|variants|nu|free|all]
// The measurements behind producers/generator/README.md ("3-D double
// rendezvous"): the Jacobian's conditioning on circular orbits, the reference
// continued to other orbits (Earth circular, Mars coplanar), to fixed
// departure anomalies, and with the phasing or the junction removed (the
// oracles). A study, not a test: it prints, it asserts nothing.
#include "ocpaudit/core/orbit.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/generator/double_rendezvous.hpp"

#include <Eigen/SVD>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <cmath>
#include <string>

namespace gen = ocpaudit::generator;
using namespace ocpaudit;

namespace {

constexpr double pi = 3.14159265358979323846;

Eigen::MatrixXd jacobian(const sail3d_spherical& model, const gen::orbit_pair& orbits, const std::vector<double>& z,
                         const gen::double_rendezvous_options& o)
{
    const gen::integration_settings st;
    const auto n = static_cast<Eigen::Index>(z.size());
    Eigen::MatrixXd j(n, n);
    for (Eigen::Index c = 0; c < n; ++c) {
        auto zp = z, zm = z;
        const double h = 1e-6 * std::max(1.0, std::abs(z[static_cast<std::size_t>(c)]));
        zp[static_cast<std::size_t>(c)] += h;
        zm[static_cast<std::size_t>(c)] -= h;
        const auto rp = gen::evaluate_double_rendezvous(model, orbits, zp, o, st).residual;
        const auto rm = gen::evaluate_double_rendezvous(model, orbits, zm, o, st).residual;
        for (Eigen::Index r = 0; r < n; ++r)
            j(r, c) = (rp[static_cast<std::size_t>(r)] - rm[static_cast<std::size_t>(r)]) / (2 * h);
    }
    return j;
}

double tf_of(const std::vector<double>& z) { return z[gen::dr::t1] + z[gen::dr::t2]; }

void report(const char* what, const gen::newton_result& r)
{
    const auto& z = r.z;
    fmt::print("{}: {} [{}] it {} res {:.1e} tf {:.10f} TU = {:.5f} yr (out {:.5f}, in {:.5f} yr) nu_earth {:.5f} "
               "({:.2f} deg) nu_mars {:.5f} ({:.2f} deg)\n",
               what, r.converged ? "ok" : "FAIL", r.message, r.iterations, r.residual_norm, tf_of(z),
               units::tu_to_years(tf_of(z)), units::tu_to_years(z[gen::dr::t1]), units::tu_to_years(z[gen::dr::t2]),
               z[gen::dr::nu_earth], std::remainder(z[gen::dr::nu_earth], 2 * pi) * 180 / pi, z[gen::dr::nu_mars],
               std::remainder(z[gen::dr::nu_mars], 2 * pi) * 180 / pi);
}

} // namespace

int main(int argc, char** argv)
{
    const std::string mode = argc > 1 ? argv[1] : "all";
    const sail3d_spherical model(gen::double_rendezvous_beta, 1.0);
    const auto st = gen::double_rendezvous_shooting();
    if (mode == "jacobian" || mode == "all") {
        const auto seed = gen::planar_double_rendezvous_seed();
        gen::double_rendezvous_options o;
        o.return_offset = seed.return_offset;
        const auto j = jacobian(model, gen::double_rendezvous_orbits(0.0), seed.z, o);
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
        fmt::print("circular, concatenated legs at delta_0 = {:.6f}: singular values [{:.3e}]\n", seed.return_offset,
                   fmt::join(svd.singularValues(), ", "));
    }
    const auto ext = gen::solve_double_rendezvous();
    if (!ext.converged) {
        fmt::print("the reference did not converge\n");
        return 1;
    }
    const auto z1 = ext.solution.z;
    report("reference (Table 9)", ext.solution);
    const gen::double_rendezvous_options kepler;
    const auto table9 = gen::double_rendezvous_orbits(1.0);
    if (mode == "all" || mode == "variants") {
        struct named {
            const char* name;
            double e_earth, i_earth, e_mars, i_mars;
        };
        for (const auto& v : {named{"earth circular, mars coplanar elliptic (2-D elliptic: optimizer 14.4705035083 TU)", 0, 0, 1, 0},
                              named{"earth circular, mars table 9", 0, 0, 1, 1},
                              named{"earth table 9, mars coplanar elliptic", 1, 1, 1, 0},
                              named{"earth table 9, mars circular inclined", 1, 1, 0, 1}}) {
            gen::orbit_pair to = table9;
            to.departure.e *= v.e_earth;
            to.departure.inclination *= v.i_earth;
            to.arrival.e *= v.e_mars;
            to.arrival.inclination *= v.i_mars;
            report(v.name, gen::continue_double_rendezvous(model, table9, to, z1, 8, kepler));
        }
    }
    if (mode == "all" || mode == "nu") {
        // tf with the departure anomaly held, 2.5 deg steps either side of ours
        // (secant predictor), reported every 10 deg.
        for (const int sign : {+1, -1}) {
            std::vector<double> z = z1, before;
            for (int k = 1; k <= 24; ++k) {
                std::vector<double> guess = z;
                if (!before.empty())
                    for (std::size_t i = 0; i < z.size(); ++i) guess[i] = 2 * z[i] - before[i];
                guess[gen::dr::nu_earth] = z1[gen::dr::nu_earth] + sign * k * 2.5 * pi / 180.0;
                const auto r = gen::solve_double_rendezvous_on(model, table9, guess, kepler, true, st);
                if (k % 4 == 0 || !r.converged)
                    report(fmt::format("nu_earth fixed at ours {:+.1f} deg", sign * k * 2.5).c_str(), r);
                if (!r.converged) break;
                before = z;
                z = r.z;
            }
        }
    }
    if (mode == "all" || mode == "free") {
        // Oracle: the phasing removed (Earth's return anomaly free) and the
        // junction too (Mars's departure anomaly free of the arrival's): two
        // independent single legs, whose minima must add up.
        std::array<gen::newton_result, 2> legs;
        const char* ids[2] = {"earth-mars-rendezvous-3d", "mars-earth-rendezvous-3d"};
        for (int k = 0; k < 2; ++k) {
            const auto leg = gen::solve_orbit_reference(*gen::find_orbit_transfer_problem(ids[k]));
            legs[static_cast<std::size_t>(k)] = leg.solution;
            fmt::print("single leg {}: {} tf {:.10f} TU = {:.5f} yr, nu_dep {:.6f}, nu_arr {:.6f}, residual {:.1e}\n",
                       ids[k], leg.converged ? "ok" : "FAIL", leg.solution.z[gen::z_tf],
                       units::tu_to_years(leg.solution.z[gen::z_tf]), leg.solution.z[gen::z_nu_departure],
                       leg.solution.z[gen::z_nu_arrival], leg.solution.residual_norm);
        }
        const double sum = legs[0].z[gen::z_tf] + legs[1].z[gen::z_tf];
        fmt::print("sum of the single legs: {:.10f} TU = {:.5f} yr\n", sum, units::tu_to_years(sum));
        gen::double_rendezvous_options decoupled;
        decoupled.free_return = true;
        decoupled.separate_junction = true;
        std::vector<double> z(decoupled.unknowns());
        for (std::size_t i = 0; i < 6; ++i) {
            z[gen::dr::lambda0 + i] = legs[0].z[i];
            z[gen::dr::lambda1 + i] = legs[1].z[i];
        }
        z[gen::dr::t1] = legs[0].z[gen::z_tf];
        z[gen::dr::t2] = legs[1].z[gen::z_tf];
        z[gen::dr::nu_earth] = legs[0].z[gen::z_nu_departure];
        z[gen::dr::nu_mars] = legs[0].z[gen::z_nu_arrival];
        z[gen::dr::nu_return] = legs[1].z[gen::z_nu_arrival];
        z[gen::dr::nu_mars_depart] = legs[1].z[gen::z_nu_departure];
        const auto at_guess = gen::evaluate_double_rendezvous(model, table9, z, decoupled, {});
        double worst = 0.0;
        for (double v : at_guess.residual) worst = std::max(worst, std::abs(v));
        fmt::print("two-phase conditions (phasing and junction removed) at the concatenated legs: max {:.1e}\n", worst);
        // Perturbed guess: Newton must come back to the sum.
        std::vector<double> perturbed = z;
        perturbed[gen::dr::t1] += 0.05;
        perturbed[gen::dr::t2] -= 0.05;
        perturbed[gen::dr::nu_mars] += 0.02;
        const auto r2 = gen::solve_double_rendezvous_on(model, table9, perturbed, decoupled, false, st);
        report("phasing and junction removed, from T1 + 0.05, T2 - 0.05, nu_mars + 0.02", r2);
        fmt::print("  total - sum of legs = {:.2e} TU\n", tf_of(r2.z) - sum);
        // The junction restored (phase 2 leaves Mars where phase 1 met it), the
        // phasing still removed: sigma = Mars's departure - arrival anomaly,
        // from the legs' value to 0.
        gen::double_rendezvous_options shared;
        shared.free_return = true;
        std::vector<double> w(r2.z.begin(), r2.z.end() - 1);
        const double sigma0 = r2.z[gen::dr::nu_mars_depart] - r2.z[gen::dr::nu_mars];
        fmt::print("Mars's departure - arrival anomaly of the legs: {:.6f} rad ({:.2f} deg)\n", sigma0, sigma0 * 180 / pi);
        std::vector<double> before;
        double s_before = 0.0, s_done = 0.0, ds = 1.0 / 16;
        gen::newton_result last;
        while (s_done < 1.0 - 1e-12) {
            const double s = std::min(1.0, s_done + ds);
            shared.junction_offset = sigma0 * (1.0 - s);
            std::vector<double> guess = w;
            if (!before.empty())
                for (std::size_t i = 0; i < w.size(); ++i)
                    guess[i] = w[i] + (s - s_done) / (s_done - s_before) * (w[i] - before[i]);
            const auto r = gen::solve_double_rendezvous_on(model, table9, guess, shared, false, st);
            if (!r.converged) {
                if (ds < 1.0 / 1024) { report("junction offset continuation failed", r); break; }
                ds /= 2;
                continue;
            }
            before = w;
            s_before = s_done;
            w = r.z;
            s_done = s;
            last = r;
        }
        if (s_done >= 1.0 - 1e-12) {
            report("Earth's return anomaly free, Mars's anomaly shared (no stay)", last);
            fmt::print("  total - sum of legs = {:.6f} TU ({:.2f} days)\n", tf_of(last.z) - sum,
                       (tf_of(last.z) - sum) * units::tu_days());
        }
    }
    return 0;
}
