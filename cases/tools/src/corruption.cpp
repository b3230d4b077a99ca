#include "ocpaudit/case_tools/corruption.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ocpaudit::case_tools {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double degree = pi / 180.0;

/// Single-node control error (deg) of control-5deg.
constexpr double control_offset = 5.0 * degree;
/// Single-node radius error (DU) of state-1e-3.
constexpr double radius_offset = 1e-3;
/// beta + 0.01: 0.17 -> 0.18 in the thesis cases.
constexpr double beta_offset = 0.01;
constexpr double time_factor = 1.01;
/// Control drift reached at the final node, growing linearly in time from 0 at t0.
constexpr double final_drift = 3.0 * degree;

phase& single_phase(solution& sol, std::string_view what)
{
    if (sol.phases.empty())
        throw_input_error(sol.source + ": /phases", "no phase", fmt::format("at least one phase for {}", what));
    phase& ph = sol.phases.front();
    if (ph.nodes() < 3)
        throw_input_error(sol.source + ": /phases/0/time", fmt::format("{} nodes", ph.nodes()),
                          fmt::format("at least 3 nodes (an interior node) for {}", what));
    return ph;
}

void control_5deg(solution& sol)
{
    phase& ph = single_phase(sol, "control-5deg");
    ph.controls(quarter_node(ph), 0) += control_offset;
}

void control2_5deg(solution& sol)
{
    phase& ph = single_phase(sol, "control2-5deg");
    if (ph.controls.cols() < 2)
        throw_input_error(sol.source + ": /phases/0/controls", fmt::format("{} control", ph.controls.cols()),
                          "a second control (e.g. the 3-D sail's clock angle) for control2-5deg");
    ph.controls(quarter_node(ph), 1) += control_offset;
}

void state_1e3(solution& sol)
{
    phase& ph = single_phase(sol, "state-1e-3");
    ph.states(quarter_node(ph), 0) += radius_offset;
}

void wrong_beta(solution& sol)
{
    const auto it = sol.parameters.find("beta");
    if (it == sol.parameters.end())
        throw_input_error(sol.source + ": /parameters", "no @beta", "a @beta attribute for wrong-beta");
    it->second += beta_offset;
}

void time_stretch(solution& sol)
{
    for (auto& ph : sol.phases) ph.time *= time_factor;
}

void costate_flip(solution& sol)
{
    for (std::size_t k = 0; k < sol.phases.size(); ++k) {
        auto& ph = sol.phases[k];
        if (!ph.costates)
            throw_input_error(fmt::format("{}: /phases/{}/costates", sol.source, k), "no dataset",
                              "costates for costate-flip");
        *ph.costates = -*ph.costates;
    }
}

/// Control @p column drifting linearly in time from 0 at t0 to final_drift at tf.
void drift(solution& sol, Eigen::Index column, std::string_view what)
{
    if (sol.phases.empty()) throw_input_error(sol.source + ": /phases", "no phase", fmt::format("a phase for {}", what));
    const double t0 = sol.phases.front().t0(), tf = sol.phases.back().tf();
    if (!(tf > t0))
        throw_input_error(sol.source + ": /phases", fmt::format("time span [{}, {}]", t0, tf),
                          fmt::format("tf > t0 for {}", what));
    for (std::size_t k = 0; k < sol.phases.size(); ++k)
        if (sol.phases[k].controls.cols() <= column)
            throw_input_error(fmt::format("{}: /phases/{}/controls", sol.source, k),
                              fmt::format("{} control", sol.phases[k].controls.cols()),
                              fmt::format("at least {} controls for {}", column + 1, what));
    for (auto& ph : sol.phases)
        for (Eigen::Index i = 0; i < ph.nodes(); ++i)
            ph.controls(i, column) += final_drift * (ph.time(i) - t0) / (tf - t0);
}

void steering_drift(solution& sol) { drift(sol, 0, "steering-drift"); }
void steering2_drift(solution& sol) { drift(sol, 1, "steering2-drift"); }

} // namespace

Eigen::Index quarter_node(const phase& ph)
{
    const double target = ph.t0() + 0.25 * (ph.tf() - ph.t0());
    Eigen::Index best = 1;
    for (Eigen::Index i = 2; i + 1 < ph.nodes(); ++i)
        if (std::abs(ph.time(i) - target) < std::abs(ph.time(best) - target)) best = i;
    return best;
}

const std::vector<corruption>& corruptions()
{
    static const std::vector<corruption> table{
        {"control-5deg", "one interior control node, about a quarter of the way in, off by +5 degrees",
         control_5deg},
        {"control2-5deg",
         "the second control (the 3-D sail's clock angle) at that same interior node off by +5 degrees; "
         "refused for a model with one control",
         control2_5deg},
        {"state-1e-3", "the radius r at that same interior node off by +1e-3 DU", state_1e3},
        {"wrong-beta", "parameter beta raised by 0.01 (0.17 -> 0.18); the data unchanged", wrong_beta},
        {"time-stretch-1pct", "every node time multiplied by 1.01", time_stretch},
        {"costate-flip", "every costate negated", costate_flip},
        {"steering-drift",
         "the first control drifting linearly in time from the steering law, +3 degrees at the final node",
         steering_drift},
        {"steering2-drift",
         "the second control (the 3-D sail's clock angle) drifting the same way; refused for a model with one control",
         steering2_drift},
    };
    return table;
}

const corruption& find_corruption(std::string_view name)
{
    std::string known;
    for (const auto& c : corruptions()) {
        if (c.name == name) return c;
        if (!known.empty()) known += ", ";
        known += c.name;
    }
    throw_input_error("corruption", fmt::format("'{}'", name), fmt::format("one of {}", known));
}

} // namespace ocpaudit::case_tools
