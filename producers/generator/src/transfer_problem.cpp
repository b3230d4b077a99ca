#include "ocpaudit/generator/transfer_problem.hpp"

#include "ocpaudit/core/body.hpp"
#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ocpaudit::generator {

namespace {
/// The orbital radii of the circular coplanar model (thesis chapter III): the
/// semi-major axes of the core body table, DU.
const double mars_radius = builtin_body_named("mars").a;
const double earth_radius = builtin_body_named("earth").a;

std::vector<transfer_problem> make_table()
{
    std::vector<transfer_problem> table;
    table.push_back({
        .id = "earth-mars-flyby",
        .description = "Earth-Mars minimum-time flyby, beta = 0.17",
        .thesis_reference = "Stevens 2002, section III.C (Earth-Mars flyby, tf = 0.45 years)",
        .x0 = {earth_radius, 0.0, 0.0, 1.0},
        .r_target = mars_radius,
        .terminal = terminal_kind::flyby,
        // NOTE: the known answer (to about 3 digits) of the flyby, given with the task.
        .guess = shooting_unknowns{-7.83, -1.36, -13.25, 2.85},
    });
    table.push_back({
        .id = "earth-mars-rendezvous",
        .description = "Earth-Mars minimum-time rendezvous, beta = 0.17",
        .thesis_reference = "Stevens 2002, section III.C (Earth-Mars rendezvous, tf = 1.11-1.116 years, "
                            "theta_f = 4.337 rad)",
        .x0 = {earth_radius, 0.0, 0.0, 1.0},
        .r_target = mars_radius,
        .terminal = terminal_kind::rendezvous,
        .guess = std::nullopt,
    });
    table.push_back({
        .id = "mars-earth-rendezvous",
        .description = "Mars-Earth minimum-time rendezvous, beta = 0.17",
        .thesis_reference = "Stevens 2002, Table 3 (Mars-Earth leg: the time reversal of Earth-Mars)",
        .x0 = {mars_radius, 0.0, 0.0, 1.0 / std::sqrt(mars_radius)},
        .r_target = earth_radius,
        .terminal = terminal_kind::rendezvous,
        .guess = std::nullopt,
    });
    return table;
}
} // namespace

const std::vector<transfer_problem>& transfer_problems()
{
    static const std::vector<transfer_problem> table = make_table();
    return table;
}

const transfer_problem& find_transfer_problem(std::string_view id)
{
    std::string known;
    for (const auto& p : transfer_problems()) {
        if (p.id == id) return p;
        if (!known.empty()) known += ", ";
        known += p.id;
    }
    throw_input_error("problem", fmt::format("'{}'", id), fmt::format("one of {}", known));
}

double circular_speed(double r) { return 1.0 / std::sqrt(r); }

extremal_state initial_extremal_state(const transfer_problem& problem, const shooting_unknowns& z)
{
    const auto& x = problem.x0;
    return {x[0], x[1], x[2], x[3], z[0], 0.0, z[1], z[2]};
}

std::array<double, 4> shooting_residual(const transfer_problem& problem, const sail2d_polar& model,
                                        const extremal_state& y_initial, const extremal_state& y)
{
    const double h = minimum_time_hamiltonian(model, y_initial);
    if (problem.terminal == terminal_kind::flyby) return {y[0] - problem.r_target, y[6], y[7], h};
    return {y[0] - problem.r_target, y[2], y[3] - circular_speed(problem.r_target), h};
}

double relative_speed_to_target(const transfer_problem& problem, const extremal_state& y)
{
    return std::hypot(y[2], y[3] - circular_speed(problem.r_target));
}

} // namespace ocpaudit::generator
