#include "ocpaudit/generator/orbit_reference.hpp"

#include "ocpaudit/core/lgl.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ocpaudit::generator {

namespace {

constexpr double pi = 3.14159265358979323846;

/// z of the planar extremal y0 (solved to tf, final angle theta_f) embedded in
/// 3-D and rotated by psi (orbit_reference.hpp).
std::vector<double> embedded_guess(const orbit_pair& orbits, const extremal_state& y0, double tf, double theta_f,
                                   double psi)
{
    const auto lambda = embedded_costates(y0);
    std::vector<double> z(orbit_unknowns);
    std::copy(lambda.begin(), lambda.end(), z.begin());
    z[z_tf] = tf;
    z[z_nu_departure] = psi + y0[1] - (orbits.departure.raan + orbits.departure.arg_periapsis);
    z[z_nu_arrival] = psi + theta_f - (orbits.arrival.raan + orbits.arrival.arg_periapsis);
    return z;
}

std::vector<double> constraints()
{
    // NOTE: 0 = free; 2 = tf > 0 (a time-reversed extremal is no answer).
    std::vector<double> c(orbit_unknowns, 0.0);
    c[z_tf] = 2.0;
    return c;
}

newton_result solve_at(const orbit_transfer_problem& problem, const sail3d_spherical& model, double fraction,
                       const std::vector<double>& guess, const shooting_settings& settings)
{
    const orbit_pair orbits = orbits_of(problem, fraction);
    const residual_function f = [&](const std::vector<double>& z) -> std::optional<std::vector<double>> {
        auto e = evaluate_orbit_residual(problem, model, orbits, z, settings.integration);
        if (!e.ok) return std::nullopt;
        return std::move(e.residual);
    };
    return solve_newton(f, guess, constraints(), settings);
}

double reduced_angle(double a)
{
    const double r = std::fmod(a, 2.0 * pi);
    return r < 0.0 ? r + 2.0 * pi : r;
}

} // namespace

std::array<double, 6> embedded_costates(const extremal_state& y)
{
    const double r = y[0], omega_theta = y[3] / r;
    return {y[4] + y[7] * omega_theta, y[5], 0.0, y[6], y[7] * r, 0.0};
}

orbit_reference_extremal solve_orbit_reference(const orbit_transfer_problem& problem,
                                               const reference_settings& settings)
{
    orbit_reference_extremal out;
    const auto planar = solve_reference(find_transfer_problem(problem.planar_seed), settings);
    if (!planar.converged) {
        out.how_guessed = fmt::format("planar seed {} did not converge: {}", problem.planar_seed,
                                      planar.shooting.message);
        return out;
    }
    const auto& planar_problem = find_transfer_problem(problem.planar_seed);
    const extremal_state y0 = initial_extremal_state(planar_problem, planar.shooting.z);
    const double planar_tf = planar.shooting.z[3], theta_f = planar.final_state[1];
    out.how_guessed = fmt::format(
        "continuation from the planar {} extremal (tf = {:.6f} TU) embedded in 3-D: e and i times s = k/{}, "
        "k = 1..{}, {} rotations at s = 1/{}",
        problem.planar_seed, planar_tf, problem.continuation_steps, problem.continuation_steps, problem.phase_seeds,
        problem.continuation_steps);

    const sail3d_spherical model(problem.beta, 1.0);
    std::vector<double> z;
    for (int k = 1; k <= problem.continuation_steps; ++k) {
        const double s = static_cast<double>(k) / problem.continuation_steps;
        continuation_step step;
        step.fraction = s;
        if (k == 1) {
            const orbit_pair orbits = orbits_of(problem, s);
            step.seeds = problem.phase_seeds;
            bool have = false;
            // NOTE: attempts within this of each other's tf are one extremal; a
            // later one wins only when shorter by more (ties to the first seed).
            constexpr double same_extremal_tf = 1e-8;
            for (int j = 0; j < problem.phase_seeds; ++j) {
                const double psi = 2.0 * pi * j / problem.phase_seeds;
                auto r = solve_at(problem, model, s, embedded_guess(orbits, y0, planar_tf, theta_f, psi),
                                  settings.shooting);
                step.attempts.push_back(r);
                if (!r.converged) continue;
                ++step.converged_seeds;
                if (!have || r.z[z_tf] < step.newton.z[z_tf] - same_extremal_tf) {
                    step.newton = std::move(r);
                    have = true;
                }
            }
            if (!have) {
                out.steps.push_back(step);
                return out;
            }
        } else {
            step.newton = solve_at(problem, model, s, z, settings.shooting);
            step.attempts.push_back(step.newton);
            step.converged_seeds = step.newton.converged ? 1 : 0;
        }
        const bool ok = step.newton.converged;
        z = step.newton.z;
        out.steps.push_back(std::move(step));
        if (!ok) return out;
    }
    out.solution = out.steps.back().newton;
    out.converged = true;
    const auto e = evaluate_orbit_residual(problem, model, orbits_of(problem, 1.0), z, settings.shooting.integration);
    out.final_state = e.final_state;
    return out;
}

orbit_sampled_solution sample_orbit_reference(const orbit_transfer_problem& problem, const std::vector<double>& z,
                                              int nodes, const std::string& producer,
                                              const integration_settings& settings)
{
    orbit_sampled_solution out;
    const sail3d_spherical model(problem.beta, 1.0);
    const orbit_pair orbits = orbits_of(problem, 1.0);
    const Eigen::VectorXd t = lgl_times(nodes, 0.0, z[z_tf]);
    const auto p = propagate_spherical_extremal(model, initial_orbit_state(orbits, z),
                                                std::span<const double>(t.data(), static_cast<std::size_t>(t.size())),
                                                settings);
    if (!p.ok) {
        out.sampled.failure = p.failure;
        return out;
    }
    phase ph = spherical_phase(model, t, p.samples);
    solution& sol = out.sampled.sol;
    sol.model = sail3d_spherical::model_id;
    sol.cost = cost_kind::minimum_time;
    sol.producer = producer;
    sol.parameters = {{"beta", problem.beta}, {"mu", 1.0}};
    sol.phases.push_back(std::move(ph));
    out.anomalies = {reduced_angle(z[z_nu_departure]), reduced_angle(z[z_nu_arrival])};
    sol.static_parameters = {{std::string(problem.departure_anomaly_name), out.anomalies[0]},
                             {std::string(problem.arrival_anomaly_name), out.anomalies[1]}};
    out.sampled.ok = true;
    return out;
}

} // namespace ocpaudit::generator
