#include "ocpaudit/cases/check_event_constraints.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ocpaudit {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string bounds_text(const event_constraint& c)
{
    if (c.lower == c.upper) return fmt::format("= {:.17g}", c.lower);
    return fmt::format("in [{:.17g}, {:.17g}]", c.lower, c.upper);
}

check_result event_result(const event_constraint& c, double value, double tolerance, bool propagated,
                          const solution& sol)
{
    check_result r;
    r.name = propagated ? fmt::format("event:{}:propagated", c.name) : fmt::format("event:{}", c.name);
    r.threshold = tolerance;
    r.unit = "canonical";
    const auto last = sol.phases.empty() ? 0 : sol.phases.size() - 1;
    const auto last_node = sol.phases.empty() ? 0 : sol.phases.back().nodes() - 1;
    r.where = propagated ? fmt::format("propagated state at phase {} node {} (reference integrator, each "
                                       "phase's feasibility witness); initial values from phase 0 node 0",
                                       last, last_node)
                         : fmt::format("solution nodes: phase 0 node 0, phase {} node {}", last, last_node);
    r.value = event_violation(c, value);
    r.detail = fmt::format("{} = {:.17g}, required {} (expression '{}')", c.name, value, bounds_text(c), c.expression);
    if (!std::isfinite(value)) {
        r.status = check_status::inconclusive;
        r.detail += "; the expression is not finite here";
    } else {
        r.status = r.value <= tolerance ? check_status::pass : check_status::fail;
    }
    return r;
}

/// Per constraint, |d value / d x_f|_1 over the components of @p final_state (the
/// propagated final state): central differences of step 2^-20 of each component's
/// binade (exact for a linear expression of a component whose neighbours at that
/// step are representable, as x -+ h within one binade are).
std::vector<double> final_state_gradient_norms(const event_program& program, const solution& sol,
                                               const Eigen::VectorXd& final_state)
{
    std::vector<double> norms(program.constraints().size(), 0.0);
    Eigen::VectorXd x = final_state;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        const double xi = final_state(i);
        const double h = std::ldexp(1.0, std::ilogb(std::max(std::abs(xi), 1.0)) - propagated_gradient_step_bits);
        x(i) = xi + h;
        const auto plus = program.evaluate(program.variables().bind(sol, x));
        x(i) = xi - h;
        const auto minus = program.evaluate(program.variables().bind(sol, x));
        x(i) = xi;
        for (std::size_t c = 0; c < norms.size(); ++c) norms[c] += std::abs((plus[c] - minus[c]) / (2.0 * h));
    }
    return norms;
}

} // namespace

std::vector<check_result> check_event_constraints(const case_definition& c, const solution& sol,
                                                  const std::optional<Eigen::VectorXd>& propagated_final_state)
{
    std::vector<check_result> out;
    if (!c.program || c.program->constraints().empty()) return out;
    const auto& constraints = c.program->constraints();
    const auto& vars = c.program->variables();

    const auto on_nodes = c.program->evaluate(vars.bind(sol));
    for (std::size_t i = 0; i < constraints.size(); ++i)
        if (constraints[i].on != event_target::propagated)
            out.push_back(event_result(constraints[i], on_nodes[i], c.event_tolerance, false, sol));

    std::vector<double> on_propagated, gradients;
    if (propagated_final_state) {
        on_propagated = c.program->evaluate(vars.bind(sol, propagated_final_state));
        gradients = final_state_gradient_norms(*c.program, sol, *propagated_final_state);
    }
    for (std::size_t i = 0; i < constraints.size(); ++i) {
        if (constraints[i].on == event_target::solution) continue;
        if (propagated_final_state) {
            const double g = gradients[i];
            const bool mapped = std::isfinite(g);
            auto r = event_result(constraints[i], on_propagated[i],
                                  mapped ? c.propagated_event_tolerance * g : c.propagated_event_tolerance, true, sol);
            r.detail += mapped ? fmt::format("; threshold = propagated tolerance {:.3g} (per state component) x "
                                             "|d {} / d x_f|_1 = {:.6g} (to first order, a final state within the "
                                             "tolerance of the propagated one meets the bounds)",
                                             c.propagated_event_tolerance, constraints[i].name, g)
                               : fmt::format("; its derivative in the final state is not finite here, so the threshold "
                                             "is the propagated tolerance {:.3g} unmapped",
                                             c.propagated_event_tolerance);
            out.push_back(std::move(r));
        } else {
            check_result r;
            r.name = fmt::format("event:{}:propagated", constraints[i].name);
            r.status = check_status::skipped;
            r.value = nan;
            r.threshold = c.propagated_event_tolerance;
            r.unit = "canonical";
            r.detail = fmt::format("no propagated final state (expression '{}')", constraints[i].expression);
            out.push_back(std::move(r));
        }
    }
    return out;
}

check_result check_case_parameters(const case_definition& c, const solution& sol)
{
    check_result r;
    r.name = "case_parameters";
    r.threshold = case_parameter_tolerance;
    r.unit = "relative";
    r.where = fmt::format("{} against {}", sol.source.empty() ? "the solution" : sol.source, c.source);
    std::vector<std::string> problems;
    if (sol.model != c.model) problems.push_back(fmt::format("model '{}', the case has '{}'", sol.model, c.model));
    if (sol.cost != c.cost)
        problems.push_back(fmt::format("cost '{}', the case has '{}'", to_string(sol.cost), to_string(c.cost)));
    double worst = 0.0;
    if (c.phases && sol.phases.size() != static_cast<std::size_t>(*c.phases)) {
        problems.push_back(fmt::format("{} phases, the case has {}", sol.phases.size(), *c.phases));
        worst = std::numeric_limits<double>::infinity();
    }
    for (const auto& [name, expected] : c.parameters) {
        const auto it = sol.parameters.find(name);
        if (it == sol.parameters.end()) {
            problems.push_back(fmt::format("no parameter {} (the case has {:.17g})", name, expected));
            worst = std::numeric_limits<double>::infinity();
            continue;
        }
        const double rel = std::abs(it->second - expected) / std::max(1.0, std::abs(expected));
        if (!(rel <= case_parameter_tolerance))
            problems.push_back(fmt::format("{} = {:.17g}, the case has {:.17g}", name, it->second, expected));
        if (!(rel <= worst)) worst = rel;
    }
    for (const auto& [name, value] : sol.parameters)
        if (!c.parameters.contains(name)) problems.push_back(fmt::format("parameter {} = {:.17g} not in the case", name, value));
    r.value = worst;
    if (problems.empty()) {
        r.status = check_status::pass;
        r.detail = fmt::format("model '{}', cost '{}', parameters as declared", c.model, to_string(c.cost));
    } else {
        r.status = check_status::fail;
        r.detail = fmt::format("solution differs from case '{}': {}", c.name, fmt::join(problems, "; "));
    }
    return r;
}

std::map<std::size_t, std::vector<std::string>> knots_named_by_events(const case_definition& c,
                                                                      const solution& sol)
{
    std::map<std::size_t, std::vector<std::string>> out;
    if (!c.program) return out;
    const auto& constraints = c.program->constraints();
    for (std::size_t i = 0; i < constraints.size(); ++i) {
        for (const std::size_t v : c.program->used_variables(i)) {
            const auto k = c.program->variables().knot_of(v, sol);
            if (!k) continue;
            auto& names = out[*k];
            if (std::find(names.begin(), names.end(), constraints[i].name) == names.end())
                names.push_back(constraints[i].name);
        }
    }
    return out;
}

std::vector<check_result> check_case(const case_definition& c, const solution& sol,
                                     const std::optional<Eigen::VectorXd>& propagated_final_state)
{
    std::vector<check_result> out{check_case_parameters(c, sol)};
    auto events = check_event_constraints(c, sol, propagated_final_state);
    out.insert(out.end(), std::make_move_iterator(events.begin()), std::make_move_iterator(events.end()));
    return out;
}

} // namespace ocpaudit
