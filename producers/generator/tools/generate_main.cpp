// ocpaudit_generate <problem> --nodes N --output FILE
// Solves a minimum-time solar-sail transfer by indirect shooting (Pontryagin) and
// writes the extremal, sampled at LGL nodes, as a version-1 solution file.

#include "ocpaudit/core/command_line.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/node_sets.hpp"
#include "ocpaudit/core/run_tool.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/generator/double_rendezvous.hpp"
#include "ocpaudit/generator/orbit_reference.hpp"
#include "ocpaudit/generator/reference_solution.hpp"
#include "ocpaudit/importers/solution_writer.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>

namespace gen = ocpaudit::generator;
namespace units = ocpaudit::units;

namespace {

/// The 3-D problems (orbit_transfer_problem.hpp): continuation, then LGL sampling.
int generate_orbit_transfer(const gen::orbit_transfer_problem& problem, int nodes, const std::string& output,
                            double integration_tolerance)
{
    const auto start = std::chrono::steady_clock::now();
    gen::reference_settings settings;
    settings.shooting.integration.abs_tol = integration_tolerance;
    settings.shooting.integration.rel_tol = integration_tolerance;
    const gen::orbit_reference_extremal ext = gen::solve_orbit_reference(problem, settings);
    fmt::print("problem: {} ({})\n", problem.id, problem.description);
    fmt::print("guess: {}\n", ext.how_guessed);
    for (const auto& step : ext.steps)
        fmt::print("  s = {:.4f}: {}/{} seeds converged; chosen: {} after {} iterations, max|residual| = {:.3e}, "
                   "tf = {:.10f}, nu_dep = {:.8f}, nu_arr = {:.8f}\n",
                   step.fraction, step.converged_seeds, step.seeds, step.newton.converged ? "converged" : "failed",
                   step.newton.iterations, step.newton.residual_norm, step.newton.z[gen::z_tf],
                   step.newton.z[gen::z_nu_departure], step.newton.z[gen::z_nu_arrival]);
    if (!ext.steps.empty() && ext.steps.front().attempts.size() > 1)
        for (std::size_t i = 0; i < ext.steps.front().attempts.size(); ++i) {
            const auto& a = ext.steps.front().attempts[i];
            fmt::print("    seed {}: {} after {} iterations, max|residual| = {:.3e}, tf = {:.10f}, nu_dep = {:.8f}, "
                       "nu_arr = {:.8f}\n", i, a.converged ? "converged" : "failed", a.iterations, a.residual_norm,
                       a.z[gen::z_tf], a.z[gen::z_nu_departure], a.z[gen::z_nu_arrival]);
        }
    if (!ext.converged) {
        fmt::print(stderr, "the continuation did not converge{}\n",
                   ext.steps.empty() ? std::string() : ": " + ext.steps.back().newton.message);
        return 1;
    }
    const auto& s = ext.solution;
    const double tf = s.z[gen::z_tf];
    fmt::print("converged: {} ({} Newton iterations, {} residual evaluations)\n", s.message, s.iterations,
               s.residual_evaluations);
    fmt::print("residual: [{:.3e}], max = {:.3e}\n", fmt::join(s.residual, ", "), s.residual_norm);
    fmt::print("lambda(0): [{:.12f}]\n", fmt::join(s.z.begin(), s.z.begin() + 6, ", "));
    fmt::print("tf: {:.10f} TU = {:.6f} years = {:.4f} days\n", tf, units::tu_to_years(tf), tf * units::tu_days());
    const auto& y = ext.final_state;
    fmt::print("final state: r = {:.8f}, theta = {:.8f}, phi = {:.8f}, v_r = {:.8f}, omega_theta = {:.8f}, "
               "omega_phi = {:.8f}\n", y[0], y[1], y[2], y[3], y[4], y[5]);
    if (!output.empty()) {
        const auto& integ = settings.shooting.integration;
        const std::string producer = fmt::format(
            "ocpaudit_generate {} (indirect shooting: Boost.Odeint runge_kutta_fehlberg78 controlled, "
            "abs_tol = {:g}, rel_tol = {:g}; SUNDIALS KINSOL line-search Newton, central-difference Jacobian, "
            "{} iterations, max|residual| = {:.2e}; guess: {}), {} LGL nodes sampled by integration",
            problem.id, integ.abs_tol, integ.rel_tol, s.iterations, s.residual_norm, ext.how_guessed, nodes);
        auto sampled = gen::sample_orbit_reference(problem, s.z, nodes, producer, integ);
        if (!sampled.sampled.ok) {
            fmt::print(stderr, "sampling at {} LGL nodes failed: {}\n", nodes, sampled.sampled.failure);
            return 1;
        }
        fmt::print("static parameters: {} = {:.12f}, {} = {:.12f}\n", problem.departure_anomaly_name,
                   sampled.anomalies[0], problem.arrival_anomaly_name, sampled.anomalies[1]);
        ocpaudit::write_solution(output, sampled.sampled.sol);
        fmt::print("wrote {} ({} LGL nodes)\n", output, nodes);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print("runtime: {:.2f} s\n", seconds);
    return 0;
}

/// The 3-D Earth-Mars-Earth double rendezvous (double_rendezvous.hpp): two
/// continuations, then LGL sampling of each phase.
constexpr std::string_view double_rendezvous_id = "earth-mars-earth-rendezvous-3d";

void print_step(const gen::continuation_step& step, const char* what)
{
    const auto& z = step.newton.z;
    fmt::print("  {} = {:.4f}: {}/{} seeds converged; chosen: {} after {} iterations, max|residual| = {:.3e}, "
               "T1 = {:.10f}, T2 = {:.10f}, nu_earth = {:.8f}, nu_mars = {:.8f}\n",
               what, step.fraction, step.converged_seeds, step.seeds, step.newton.converged ? "converged" : "failed",
               step.newton.iterations, step.newton.residual_norm, z[gen::dr::t1], z[gen::dr::t2],
               z[gen::dr::nu_earth], z[gen::dr::nu_mars]);
    if (step.attempts.size() > 1)
        for (std::size_t i = 0; i < step.attempts.size(); ++i) {
            const auto& a = step.attempts[i];
            fmt::print("    seed {}: {} after {} iterations, max|residual| = {:.3e}, tf = {:.10f}, nu_earth = {:.8f}, "
                       "nu_mars = {:.8f}\n", i, a.converged ? "converged" : "failed", a.iterations, a.residual_norm,
                       a.z[gen::dr::t1] + a.z[gen::dr::t2], a.z[gen::dr::nu_earth], a.z[gen::dr::nu_mars]);
        }
}

int generate_double_rendezvous(int nodes, const std::string& output, double integration_tolerance)
{
    const auto start = std::chrono::steady_clock::now();
    gen::double_rendezvous_settings settings;
    settings.reference.shooting.integration.abs_tol = integration_tolerance;
    settings.reference.shooting.integration.rel_tol = integration_tolerance;
    const auto ext = gen::solve_double_rendezvous(settings);
    fmt::print("problem: {} (3-D Earth-Mars-Earth minimum-time double rendezvous, no stay, Kepler phasing at Earth, "
               "beta = 0.17, Table 9 orbits)\n", double_rendezvous_id);
    fmt::print("guess: {}\n", ext.how_guessed);
    for (const auto& step : ext.phasing_steps) print_step(step, "delta");
    for (const auto& step : ext.orbit_steps) print_step(step, "s");
    if (!ext.converged) {
        fmt::print(stderr, "the continuation did not converge\n");
        return 1;
    }
    const auto& s = ext.solution;
    const double t1 = s.z[gen::dr::t1], t2 = s.z[gen::dr::t2], tf = t1 + t2;
    fmt::print("converged: {} ({} Newton iterations, {} residual evaluations)\n", s.message, s.iterations,
               s.residual_evaluations);
    fmt::print("residual: [{:.3e}], max = {:.3e}\n", fmt::join(s.residual, ", "), s.residual_norm);
    fmt::print("lambda(0): [{:.12f}]\n", fmt::join(s.z.begin(), s.z.begin() + 6, ", "));
    fmt::print("lambda(T1+): [{:.12f}]\n", fmt::join(s.z.begin() + gen::dr::lambda1, s.z.begin() + gen::dr::lambda1 + 6, ", "));
    fmt::print("tf: {:.10f} TU = {:.6f} years (outbound {:.10f} TU = {:.6f} years, inbound {:.10f} TU = {:.6f} years)\n",
               tf, units::tu_to_years(tf), t1, units::tu_to_years(t1), t2, units::tu_to_years(t2));
    const ocpaudit::sail3d_spherical model(gen::double_rendezvous_beta, 1.0);
    fmt::print("H: {:.12f} (0), {:.12f} (T1-), {:.12f} (T1+), {:.12f} (tf)\n",
               gen::spherical_hamiltonian(model, gen::initial_double_rendezvous_state(s.z)),
               gen::spherical_hamiltonian(model, ext.evaluation.junction_before),
               gen::spherical_hamiltonian(model, ext.evaluation.junction_after),
               gen::spherical_hamiltonian(model, ext.evaluation.final_state));
    if (!output.empty()) {
        const auto& integ = settings.reference.shooting.integration;
        const std::string producer = fmt::format(
            "ocpaudit_generate {} (indirect shooting: Boost.Odeint runge_kutta_fehlberg78 controlled, "
            "abs_tol = {:g}, rel_tol = {:g}; SUNDIALS KINSOL line-search Newton, central-difference Jacobian, "
            "{} iterations, max|residual| = {:.2e}; guess: {}), {} LGL nodes per phase sampled by integration",
            double_rendezvous_id, integ.abs_tol, integ.rel_tol, s.iterations, s.residual_norm, ext.how_guessed, nodes);
        auto sampled = gen::sample_double_rendezvous(s.z, nodes, producer, integ);
        if (!sampled.sampled.ok) {
            fmt::print(stderr, "sampling at {} LGL nodes per phase failed: {}\n", nodes, sampled.sampled.failure);
            return 1;
        }
        fmt::print("static parameters: nu_earth = {:.12f}, nu_mars = {:.12f}\n", sampled.anomalies[0],
                   sampled.anomalies[1]);
        ocpaudit::write_solution(output, sampled.sampled.sol);
        fmt::print("wrote {} (2 phases x {} LGL nodes)\n", output, nodes);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print("runtime: {:.2f} s\n", seconds);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    CLI::App app{"Indirect (Pontryagin) reference-solution generator for the sail2d-polar and sail3d-spherical cases"};
    std::string problem_id;
    int nodes = 40;
    std::string output;
    std::vector<std::string> ids;
    for (const auto& p : gen::transfer_problems()) ids.emplace_back(p.id);
    for (const auto& p : gen::orbit_transfer_problems()) ids.emplace_back(p.id);
    ids.emplace_back(double_rendezvous_id);
    app.add_option("problem", problem_id, "Transfer to solve")->required()->check(CLI::IsMember(ids));
    app.add_option("--nodes", nodes, "LGL nodes of the written solution")->check(CLI::Range(2, 100000));
    app.add_option("--output", output, "Solution file to write (omit to solve only)");
    int intervals = 0;
    std::string points = "lgl";
    app.add_option("--mesh", intervals,
                   "Sample on an hp mesh of this many equal intervals, each at --nodes listed nodes of --points "
                   "(shared boundaries once), as hp producers lay out a phase (0: one LGL set)")
        ->check(CLI::Range(0, 10000));
    app.add_option("--points", points, "The node set of each --mesh interval")
        ->check(CLI::IsMember({"lgl", "lgr", "lg", "cgl"}));
    double integration_tolerance = gen::integration_settings{}.abs_tol;
    app.add_option("--integration-tolerance", integration_tolerance,
                   "Absolute and relative tolerance of the RKF78 steps (for sensitivity studies)")
        ->check(CLI::Range(1e-16, 1e-6));
    if (const auto stop = ocpaudit::parse_command_line(app, argc, argv)) return *stop;

    return ocpaudit::run_tool([&] {
        if (problem_id == double_rendezvous_id) {
            if (intervals > 0)
                ocpaudit::throw_input_error("--mesh", fmt::format("{} intervals for {}", intervals, problem_id),
                                            "no --mesh: the 3-D problems are sampled at one LGL set per phase");
            return generate_double_rendezvous(nodes, output, integration_tolerance);
        }
        if (const auto* orbit_problem = gen::find_orbit_transfer_problem(problem_id)) {
            if (intervals > 0)
                ocpaudit::throw_input_error("--mesh", fmt::format("{} intervals for {}", intervals, problem_id),
                                            "no --mesh: the 3-D problems are sampled at one LGL set");
            return generate_orbit_transfer(*orbit_problem, nodes, output, integration_tolerance);
        }
        const auto start = std::chrono::steady_clock::now();
        const gen::transfer_problem& problem = gen::find_transfer_problem(problem_id);
        gen::reference_settings settings;
        settings.shooting.integration.abs_tol = integration_tolerance;
        settings.shooting.integration.rel_tol = integration_tolerance;
        const gen::reference_extremal ext = gen::solve_reference(problem, settings);

        fmt::print("problem: {} ({})\n", problem.id, problem.description);
        fmt::print("guess: {}\n", ext.how_guessed);
        for (std::size_t i = 0; i < ext.attempts.size(); ++i) {
            const auto& a = ext.attempts[i];
            fmt::print("  attempt {}: {} after {} iterations, max|residual| = {:.3e}, tf = {:.10f}\n", i,
                       a.converged ? "converged" : "failed", a.iterations, a.residual_norm, a.z[3]);
        }
        if (!ext.converged) {
            fmt::print(stderr, "no attempt converged: {}\n", ext.shooting.message);
            return 1;
        }
        const auto& s = ext.shooting;
        const auto& y = ext.final_state;
        const double tf = s.z[3];
        fmt::print("converged: {} ({} Newton iterations, {} propagations)\n", s.message, s.iterations,
                   s.residual_evaluations);
        fmt::print("residual: [{:.3e}, {:.3e}, {:.3e}, {:.3e}], max = {:.3e}\n", s.residual[0], s.residual[1],
                   s.residual[2], s.residual[3], s.residual_norm);
        fmt::print("lambda(0): lambda_r = {:.12f}, lambda_theta = 0, lambda_u = {:.12f}, lambda_v = {:.12f}\n",
                   s.z[0], s.z[1], s.z[2]);
        fmt::print("tf: {:.10f} TU = {:.6f} years = {:.4f} days\n", tf, units::tu_to_years(tf),
                   tf * units::tu_days());
        fmt::print("final angle: theta(tf) = {:.6f} rad = {:.4f} deg\n", y[1], units::rad_to_deg(y[1]));
        const double approach = gen::relative_speed_to_target(problem, y);
        fmt::print("speed relative to the target's circular velocity: {:.6e} DU/TU = {:.4f} km/s\n", approach,
                   approach * units::vu_km_s());

        if (!output.empty()) {
            const auto& integ = settings.shooting.integration;
            const std::string producer = fmt::format(
                "ocpaudit_generate {} (indirect shooting: Boost.Odeint runge_kutta_fehlberg78 controlled, "
                "abs_tol = {:g}, rel_tol = {:g}; SUNDIALS KINSOL line-search Newton, central-difference "
                "Jacobian, {} iterations, max|residual| = {:.2e}; guess: {}), {} sampled by integration",
                problem.id, integ.abs_tol, integ.rel_tol, s.iterations, s.residual_norm, ext.how_guessed,
                intervals > 0 ? fmt::format("an hp mesh of {} intervals of {} {} nodes", intervals, nodes, points)
                              : fmt::format("{} LGL nodes", nodes));
            std::string layout = fmt::format("{} LGL nodes", nodes);
            gen::sampled_solution sampled;
            if (intervals > 0) {
                const auto mesh = ocpaudit::mesh_times(*ocpaudit::mesh_points_from_string(points), intervals, nodes,
                                                       0.0, tf);
                layout = fmt::format("an hp mesh of {} intervals of {} {} nodes ({} nodes)", intervals, nodes, points,
                                     mesh.time.size());
                sampled = gen::sample_reference_at(problem, s.z, mesh.time, mesh.mesh, producer, integ);
            } else {
                sampled = gen::sample_reference(problem, s.z, nodes, producer, integ);
            }
            if (!sampled.ok) {
                fmt::print(stderr, "sampling at {} failed: {}\n", layout, sampled.failure);
                return 1;
            }
            ocpaudit::write_solution(output, sampled.sol);
            fmt::print("wrote {} ({})\n", output, layout);
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        fmt::print("runtime: {:.2f} s\n", seconds);
        return 0;
    });
}
