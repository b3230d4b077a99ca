#include "ocpaudit/generator/shooting.hpp"

#include "ocpaudit/generator/newton_solve.hpp"

#include <algorithm>

namespace ocpaudit::generator {

residual_evaluation evaluate_residual(const transfer_problem& problem, const sail2d_polar& model,
                                      const shooting_unknowns& z, const integration_settings& settings)
{
    residual_evaluation e;
    if (!(z[3] > 0.0)) return e;
    const std::array<double, 2> times{0.0, z[3]};
    const extremal_state y0 = initial_extremal_state(problem, z);
    const auto p = propagate_extremal(model, y0, times, settings);
    if (!p.ok) return e;
    e.final_state = p.samples.back();
    e.residual = shooting_residual(problem, model, y0, e.final_state);
    e.ok = true;
    return e;
}

shooting_result solve_shooting(const transfer_problem& problem, const sail2d_polar& model,
                               const shooting_unknowns& guess, const shooting_settings& settings)
{
    const residual_function f = [&](const std::vector<double>& z) -> std::optional<std::vector<double>> {
        const auto e = evaluate_residual(problem, model, {z[0], z[1], z[2], z[3]}, settings.integration);
        if (!e.ok) return std::nullopt;
        return std::vector<double>(e.residual.begin(), e.residual.end());
    };
    // NOTE: 0 = unconstrained costates; 2 = tf > 0 (a time-reversed extremal is no answer).
    const std::vector<double> constraints{0.0, 0.0, 0.0, 2.0};
    shooting_settings planar = settings;
    planar.line_search_stall_converges = false;
    const newton_result n = solve_newton(f, {guess.begin(), guess.end()}, constraints, planar);
    shooting_result result;
    result.converged = n.converged;
    result.message = n.message;
    std::copy(n.z.begin(), n.z.end(), result.z.begin());
    if (n.residual.size() == result.residual.size()) std::copy(n.residual.begin(), n.residual.end(), result.residual.begin());
    result.residual_norm = n.residual_norm;
    result.iterations = n.iterations;
    result.residual_evaluations = n.residual_evaluations;
    return result;
}

} // namespace ocpaudit::generator
