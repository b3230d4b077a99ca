#include "ocpaudit/generator/reference_solution.hpp"

#include "ocpaudit/core/lgl.hpp"

#include <fmt/format.h>

namespace ocpaudit::generator {

reference_extremal solve_reference(const transfer_problem& problem, const reference_settings& settings)
{
    const sail2d_polar model(problem.beta, 1.0);
    reference_extremal out;
    std::vector<shooting_unknowns> guesses;
    if (problem.guess) {
        guesses.push_back(*problem.guess);
        out.how_guessed = "given";
    } else {
        const auto candidates = scan_directions(problem, model, settings.scan);
        for (const auto& c : candidates) guesses.push_back(c.z);
        out.how_guessed = fmt::format("direction scan ({}x{} directions, H = 0 scale), {} candidates",
                                      settings.scan.azimuth_steps, settings.scan.elevation_steps,
                                      candidates.size());
    }
    // NOTE: candidates that converge to one extremal agree in tf to ~1e-12; a
    // later attempt replaces the chosen one only when shorter by more than this,
    // so the choice does not hang on rounding (the first, best-scanned, wins ties).
    constexpr double same_extremal_tf = 1e-8;
    for (const auto& g : guesses) {
        auto r = solve_shooting(problem, model, g, settings.shooting);
        out.attempts.push_back(r);
        if (r.converged && (!out.converged || r.z[3] < out.shooting.z[3] - same_extremal_tf)) {
            out.converged = true;
            out.shooting = r;
        }
    }
    if (out.converged) {
        const auto e = evaluate_residual(problem, model, out.shooting.z, settings.shooting.integration);
        out.final_state = e.final_state;
    } else if (!out.attempts.empty()) {
        out.shooting = out.attempts.front();
    }
    return out;
}

sampled_solution sample_reference(const transfer_problem& problem, const shooting_unknowns& z, int nodes,
                                  const std::string& producer, const integration_settings& settings)
{
    return sample_reference_at(problem, z, lgl_times(nodes, 0.0, z[3]), std::nullopt, producer, settings);
}

sampled_solution sample_reference_at(const transfer_problem& problem, const shooting_unknowns& z,
                                     const Eigen::VectorXd& t, std::optional<phase_mesh> mesh,
                                     const std::string& producer, const integration_settings& settings)
{
    sampled_solution out;
    const sail2d_polar model(problem.beta, 1.0);
    const int nodes = static_cast<int>(t.size());
    const auto p = propagate_extremal(model, initial_extremal_state(problem, z),
                                      std::span<const double>(t.data(), static_cast<std::size_t>(t.size())),
                                      settings);
    if (!p.ok) {
        out.failure = p.failure;
        return out;
    }
    phase ph;
    ph.time = t;
    ph.states.resize(nodes, 4);
    ph.controls.resize(nodes, 1);
    Eigen::MatrixXd& costates = ph.costates.emplace(nodes, 4);
    Eigen::VectorXd& hamiltonian = ph.hamiltonian.emplace(nodes);
    for (int i = 0; i < nodes; ++i) {
        const auto& y = p.samples[static_cast<std::size_t>(i)];
        for (int j = 0; j < 4; ++j) {
            ph.states(i, j) = y[static_cast<std::size_t>(j)];
            costates(i, j) = y[static_cast<std::size_t>(j) + 4];
        }
        ph.controls(i, 0) = steering_angle(model, y);
        hamiltonian(i) = minimum_time_hamiltonian(model, y);
    }

    out.sol.model = std::string(sail2d_polar::model_id);
    out.sol.cost = cost_kind::minimum_time;
    out.sol.producer = producer;
    out.sol.parameters = {{"beta", problem.beta}, {"mu", 1.0}};
    ph.mesh = std::move(mesh);
    out.sol.phases.push_back(std::move(ph));
    out.ok = true;
    return out;
}

} // namespace ocpaudit::generator
