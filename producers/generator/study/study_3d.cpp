// ocpaudit_generator_study_3d <3-D problem> [variants|nu|thesis|steps|seeds|all]
// The measurements of producers/generator/README.md ("3-D problems"): the
// reference continued to other orbits (Earth circular, Mars coplanar or
// circular), to fixed departure anomalies, the continuation with 1 to 8 steps,
// and Newton at Table 9 from rotated copies of the reference. A study, not a
// test: it prints, it asserts nothing.
#include "ocpaudit/core/orbit.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/generator/orbit_reference.hpp"
#include <fmt/format.h>
#include <cmath>
namespace gen = ocpaudit::generator;
using namespace ocpaudit;
constexpr double pi = 3.14159265358979323846;

struct variant { double s_e_dep, s_i_dep, s_e_arr, s_i_arr; };

gen::orbit_pair pair_of(const gen::orbit_transfer_problem& p, variant v) {
    body d = builtin_body_named(p.departure), a = builtin_body_named(p.arrival);
    d.e *= v.s_e_dep; d.inclination *= v.s_i_dep; a.e *= v.s_e_arr; a.inclination *= v.s_i_arr;
    return {d, a};
}

gen::newton_result solve(const gen::orbit_transfer_problem& p, const gen::orbit_pair& orbits, std::vector<double> z,
                         std::optional<double> fixed_nu_dep, std::optional<double> fixed_nu_arr = std::nullopt) {
    const sail3d_spherical model(p.beta, 1.0);
    gen::shooting_settings st;
    gen::residual_function f = [&](const std::vector<double>& zz) -> std::optional<std::vector<double>> {
        auto e = gen::evaluate_orbit_residual(p, model, orbits, zz, st.integration);
        if (!e.ok) return std::nullopt;
        if (fixed_nu_dep) e.residual[6] = zz[7] - *fixed_nu_dep;
        if (fixed_nu_arr) e.residual[7] = zz[8] - *fixed_nu_arr;
        return e.residual;
    };
    std::vector<double> c(9, 0.0); c[6] = 2.0;
    if (fixed_nu_dep) z[7] = *fixed_nu_dep;
    if (fixed_nu_arr) z[8] = *fixed_nu_arr;
    return gen::solve_newton(f, z, c, st);
}

int main(int argc, char** argv) {
    const std::string which = argc > 1 ? argv[1] : "earth-mars-rendezvous-3d";
    const std::string mode = argc > 2 ? argv[2] : "all";
    const auto& p = *gen::find_orbit_transfer_problem(which);
    const auto ext = gen::solve_orbit_reference(p);
    const auto z1 = ext.solution.z;
    fmt::print("reference tf {:.8f} TU = {:.5f} yr, nu_dep {:.6f}, nu_arr {:.6f}\n", z1[6], units::tu_to_years(z1[6]), z1[7], z1[8]);
    auto report = [&](const char* what, const gen::newton_result& r) {
        fmt::print("{} [{}]: {} it {} res {:.1e} tf {:.8f} TU = {:.5f} yr nu_dep {:.5f} ({:.2f} deg) nu_arr {:.5f} ({:.2f} deg)\n", what, r.message,
                   r.converged ? "ok" : "FAIL", r.iterations, r.residual_norm, r.z[6], units::tu_to_years(r.z[6]), r.z[7],
                   std::remainder(r.z[7], 2*pi) * 180 / pi, r.z[8], std::remainder(r.z[8], 2*pi) * 180 / pi);
    };
    if (mode == "all" || mode == "variants") {
        // continue from the reference to variants of the orbits (homotopy of 4 steps in the switched-off elements)
        struct named { const char* name; variant v; };
        for (const auto& nv : {named{"earth circular, mars table 9", {0, 0, 1, 1}},
                               named{"earth table 9, mars coplanar elliptic", {1, 1, 1, 0}},
                               named{"both coplanar, elliptic", {1, 0, 1, 0}},
                               named{"earth circular, mars coplanar elliptic (thesis 2-D elliptic 0.977)", {0, 0, 1, 0}},
                               named{"mars circular inclined, earth table 9", {1, 1, 0, 1}}}) {
            std::vector<double> z = z1; gen::newton_result r;
            for (int k = 1; k <= 4; ++k) {
                const double s = k / 4.0;
                variant v{1 + s * (nv.v.s_e_dep - 1), 1 + s * (nv.v.s_i_dep - 1), 1 + s * (nv.v.s_e_arr - 1), 1 + s * (nv.v.s_i_arr - 1)};
                r = solve(p, pair_of(p, v), z, std::nullopt);
                if (!r.converged) break;
                z = r.z;
            }
            report(nv.name, r);
        }
    }
    if (mode == "all" || mode == "nu") {
        // tf against a fixed departure anomaly (nu_arr free), continued from the reference in steps of 10 deg
        const auto orbits = gen::orbits_of(p, 1.0);
        for (int dir : {+1, -1}) {
            std::vector<double> z = z1;
            for (int k = 1; k <= 18; ++k) {
                const double nu = z1[7] + dir * k * 10.0 * pi / 180;
                auto r = solve(p, orbits, z, nu);
                if (!r.converged) { fmt::print("nu_dep {:.2f} deg: FAIL\n", nu*180/pi); break; }
                z = r.z;
                fmt::print("fixed nu_dep {:+.1f} deg from ref: ", dir*k*10.0); report("", r);
            }
        }
    }
    if (mode == "all" || mode == "thesis") {
        // fixed departures: continue the orbits, then the fixed anomaly from the reference's to the target
        struct named { const char* name; variant v; double nu_target; };
        const double om = builtin_body_named("earth").arg_periapsis;
        for (const auto& nv : {named{"earth table 9, depart at longitude 0 (nu = -omega)", {1, 1, 1, 1}, -om},
                               named{"earth circular, depart at longitude 0", {0, 0, 1, 1}, -om},
                               named{"earth table 9, depart at perihelion nu = 0", {1, 1, 1, 1}, 0.0},
                               named{"earth table 9, depart at aphelion nu = pi", {1, 1, 1, 1}, pi}}) {
            std::vector<double> z = z1; gen::newton_result r; bool ok = true;
            for (int k = 1; k <= 4 && ok; ++k) {
                const double s = k / 4.0;
                variant v{1 + s * (nv.v.s_e_dep - 1), 1 + s * (nv.v.s_i_dep - 1), 1 + s * (nv.v.s_e_arr - 1), 1 + s * (nv.v.s_i_arr - 1)};
                r = solve(p, pair_of(p, v), z, std::nullopt);
                ok = r.converged; z = r.z;
            }
            const auto orbits = pair_of(p, nv.v);
            for (int dir : {+1, -1}) {
                double target = nv.nu_target;
                while (dir > 0 && target < z1[7]) target += 2*pi;
                while (dir > 0 && target > z1[7] + 2*pi) target -= 2*pi;
                while (dir < 0 && target > z1[7]) target -= 2*pi;
                while (dir < 0 && target < z1[7] - 2*pi) target += 2*pi;
                const int n = static_cast<int>(std::ceil(std::abs(target - z1[7]) / (5 * pi / 180)));
                std::vector<double> zz = z; bool good = ok;
                for (int k = 1; k <= n && good; ++k) {
                    r = solve(p, orbits, zz, z1[7] + (target - z1[7]) * k / n);
                    good = r.converged; zz = r.z;
                }
                fmt::print("{} (dir {}): {} ", nv.name, dir, good ? "" : "FAILED ON THE WAY"); report("", r);
                if (good) break;
            }
        }
    }
    if (mode == "all" || mode == "steps") {
        for (int n : {1, 2, 3, 4, 8}) {
            auto q = p; q.continuation_steps = n;
            const auto e = gen::solve_orbit_reference(q);
            long its = 0; for (auto& s : e.steps) its += s.newton.iterations;
            fmt::print("steps {}: {} total iterations {} ", n, e.converged ? "ok" : "FAIL", its);
            for (auto& s : e.steps) fmt::print("[s {:.3f} conv {}/{} it {} tf {:.8f}] ", s.fraction, s.converged_seeds, s.seeds, s.newton.iterations, s.newton.z[6]);
            fmt::print("\n");
        }
    }
    if (mode == "all" || mode == "seeds") {
        // every seed at s = 1/4
        const auto orbits = gen::orbits_of(p, 1.0);
        for (int j = 0; j < 16; ++j) {
            // the reference with both anomalies shifted by the same angle, solved at s = 1
            std::vector<double> z = z1; z[7] += 2*pi*j/16; z[8] += 2*pi*j/16;
            auto r = solve(p, orbits, z, std::nullopt);
            fmt::print("s=1 seed reference rotated {:.1f} deg: ", 360.0*j/16); report("", r);
        }
    }
}
