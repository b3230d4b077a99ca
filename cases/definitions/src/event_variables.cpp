#include "ocpaudit/cases/event_variables.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>

namespace ocpaudit {

namespace {

template <class... Ts>
struct overloaded : Ts... {
    using Ts::operator()...;
};
// NOTE: clang 14 (the fuzz build's compiler) has no aggregate deduction (P1816).
template <class... Ts>
overloaded(Ts...) -> overloaded<Ts...>;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

const char* suffix(endpoint end) { return end == endpoint::initial ? "_0" : "_f"; }

/// The phase of @p sol a leg's @p end is read from: its first phase for the initial
/// end, its last for the final one; std::nullopt when no phase is named after it.
std::optional<int> leg_phase(const solution& sol, endpoint end, const std::string& leg)
{
    std::optional<int> found;
    for (std::size_t k = 0; k < sol.phases.size(); ++k) {
        const auto& name = sol.phases[k].name;
        if (name != leg && !(name.size() > leg.size() && name.compare(0, leg.size(), leg) == 0 && name[leg.size()] == '.'))
            continue;
        found = static_cast<int>(k);
        if (end == endpoint::initial) break;
    }
    return found;
}

} // namespace

event_variables event_variables::endpoints(const std::vector<std::string>& state_names)
{
    event_variables vars;
    for (const auto end : {endpoint::initial, endpoint::final}) {
        for (std::size_t j = 0; j < state_names.size(); ++j)
            vars.add(state_names[j] + suffix(end), state_source{end, static_cast<int>(j), false, std::nullopt, std::nullopt});
        vars.add(std::string("t") + suffix(end), time_source{end, std::nullopt, std::nullopt});
    }
    vars.add("pi", fixed_source{units::pi});
    return vars;
}

bool event_variables::add_phase_endpoints(const std::vector<std::string>& state_names, int phases)
{
    bool all = true;
    for (int k = 0; k < phases; ++k) {
        for (const auto end : {endpoint::initial, endpoint::final}) {
            const auto tail = fmt::format("{}_p{}", suffix(end), k);
            for (std::size_t j = 0; j < state_names.size(); ++j)
                all = add(state_names[j] + tail, state_source{end, static_cast<int>(j), false, k, std::nullopt}) && all;
            all = add("t" + tail, time_source{end, k, std::nullopt}) && all;
        }
    }
    return all;
}

bool event_variables::add_leg_endpoints(const std::vector<std::string>& state_names, const std::string& leg)
{
    bool all = true;
    for (const auto end : {endpoint::initial, endpoint::final}) {
        const auto tail = fmt::format("{}_{}", suffix(end), leg);
        for (std::size_t j = 0; j < state_names.size(); ++j)
            all = add(state_names[j] + tail, state_source{end, static_cast<int>(j), false, std::nullopt, leg}) && all;
        all = add("t" + tail, time_source{end, std::nullopt, leg}) && all;
    }
    return all;
}

bool event_variables::add_cartesian_endpoints(std::shared_ptr<const model> geometry, int phases)
{
    static const std::array<const char*, 6> components{"x", "y", "z", "vx", "vy", "vz"};
    m_geometry = std::move(geometry);
    bool all = true;
    const auto add_all = [&](endpoint end, std::optional<int> phase, const std::string& tail) {
        for (std::size_t j = 0; j < components.size(); ++j)
            all = add(components[j] + tail, state_source{end, static_cast<int>(j), true, phase, std::nullopt}) && all;
    };
    for (const auto end : {endpoint::initial, endpoint::final}) add_all(end, std::nullopt, suffix(end));
    for (int k = 0; k < phases; ++k)
        for (const auto end : {endpoint::initial, endpoint::final})
            add_all(end, k, fmt::format("{}_p{}", suffix(end), k));
    return all;
}

bool event_variables::add_static_parameter(const std::string& name)
{
    return add(name, static_parameter_source{name});
}

bool event_variables::add(const std::string& name, event_variable_source source)
{
    if (contains(name)) return false;
    m_variables.push_back({name, source});
    return true;
}

bool event_variables::contains(const std::string& name) const
{
    return std::any_of(m_variables.begin(), m_variables.end(), [&](const auto& v) { return v.name == name; });
}

std::vector<std::string> event_variables::names() const
{
    std::vector<std::string> out;
    out.reserve(m_variables.size());
    for (const auto& v : m_variables) out.push_back(v.name);
    return out;
}

double event_variables::ecliptic_component(const solution& sol, const state_source& s, std::size_t phase_index,
                                           const std::optional<Eigen::VectorXd>& propagated_final) const
{
    if (!m_geometry) throw std::logic_error("event_variables: an ecliptic source without a geometry");
    const auto& ph = sol.phases[phase_index];
    const auto nx = static_cast<Eigen::Index>(m_geometry->nx());
    Eigen::VectorXd x;
    if (s.end == endpoint::final && propagated_final && !s.phase) {
        x = *propagated_final;
    } else {
        if (ph.nodes() == 0)
            throw_input_error(fmt::format("{}: /phases/{}/time", sol.source, phase_index), "no node", "at least one node");
        x = s.end == endpoint::initial ? Eigen::VectorXd(ph.states.row(0).transpose())
                                       : Eigen::VectorXd(ph.states.row(ph.states.rows() - 1).transpose());
    }
    if (x.size() != nx)
        throw_input_error(fmt::format("{}: /phases/{}/states", sol.source, phase_index),
                          fmt::format("{} columns", x.size()),
                          fmt::format("the {} states of {} for its ecliptic coordinates", nx, m_geometry->id()));
    // NOTE: a state outside the model's domain (r = 0, a pole) has no Cartesian
    // image the constraint could use: NaN, so the constraint is inconclusive.
    if (m_geometry->outside_domain(std::span<const double>(x.data(), static_cast<std::size_t>(x.size()))))
        return nan;
    const auto c = cartesian_of(*m_geometry, x);
    return s.component < 3 ? c.position(s.component) : c.velocity(s.component - 3);
}

std::vector<double> event_variables::bind(const solution& sol,
                                          const std::optional<Eigen::VectorXd>& propagated_final) const
{
    if (sol.phases.empty()) throw_input_error(sol.source + ": /phases", "no phase", "at least one phase");
    const auto last = sol.phases.size() - 1;
    // A leg source with its phase resolved (none when no phase is named after the leg).
    const auto on_phase = [&](auto source) {
        if (source.leg) source.phase = leg_phase(sol, source.end, *source.leg);
        return source;
    };
    const auto index_of = [&](endpoint end, const std::optional<int>& p) -> std::size_t {
        if (p) return static_cast<std::size_t>(*p);
        return end == endpoint::initial ? 0 : last;
    };
    const auto phase_of = [&](endpoint end, const std::optional<int>& p) -> const phase& {
        const std::size_t k = index_of(end, p);
        const auto& ph = sol.phases[k];
        if (ph.nodes() == 0)
            throw_input_error(fmt::format("{}: /phases/{}/time", sol.source, k), "no node", "at least one node");
        return ph;
    };
    std::vector<double> values;
    values.reserve(m_variables.size());
    for (const auto& var : m_variables) {
        values.push_back(std::visit(
            overloaded{
                [&](const state_source& source) {
                    const auto s = on_phase(source);
                    if (s.leg && !s.phase) return nan;
                    if (s.phase && static_cast<std::size_t>(*s.phase) > last) return nan;
                    if (s.ecliptic) return ecliptic_component(sol, s, index_of(s.end, s.phase), propagated_final);
                    if (s.end == endpoint::final && propagated_final && !s.phase) {
                        if (s.component >= propagated_final->size())
                            throw_input_error(fmt::format("propagated final state of {}", sol.source),
                                              fmt::format("{} components", propagated_final->size()),
                                              fmt::format("at least {} for '{}'", s.component + 1, var.name));
                        return (*propagated_final)(s.component);
                    }
                    const auto& ph = phase_of(s.end, s.phase);
                    if (s.component >= ph.states.cols() || ph.states.rows() == 0)
                        throw_input_error(
                            fmt::format("{}: /phases/{}/states", sol.source, index_of(s.end, s.phase)),
                            fmt::format("{} x {}", ph.states.rows(), ph.states.cols()),
                            fmt::format("a row per node and at least {} columns for '{}'", s.component + 1,
                                                        var.name));
                    return s.end == endpoint::initial ? ph.states(0, s.component)
                                                      : ph.states(ph.states.rows() - 1, s.component);
                },
                [&](const time_source& source) {
                    const auto s = on_phase(source);
                    if (s.leg && !s.phase) return nan;
                    if (s.phase && static_cast<std::size_t>(*s.phase) > last) return nan;
                    const auto& ph = phase_of(s.end, s.phase);
                    return s.end == endpoint::initial ? ph.t0() : ph.tf();
                },
                [](const fixed_source& s) { return s.value; },
                [&](const static_parameter_source& s) {
                    const auto it = sol.static_parameters.find(s.name);
                    if (it == sol.static_parameters.end())
                        throw_input_error(fmt::format("{}: /static_parameters/@{}", sol.source, s.name),
                                          "no such attribute",
                                          fmt::format("the free scalar '{}' the case's events use", s.name));
                    return it->second;
                },
            },
            var.source));
    }
    return values;
}

std::optional<std::size_t> event_variables::knot_of(std::size_t index, const solution& sol) const
{
    const auto side = [&](const auto& source) -> std::optional<std::size_t> {
        std::optional<int> p = source.phase;
        if (source.leg) p = leg_phase(sol, source.end, *source.leg);
        // NOTE: a whole-solution endpoint (no phase, no leg) is the first phase's
        // start or the last one's end, never a knot's side.
        if (!p || *p < 0 || static_cast<std::size_t>(*p) >= sol.phases.size()) return std::nullopt;
        const auto k = static_cast<std::size_t>(*p);
        if (source.end == endpoint::final) return k + 1 < sol.phases.size() ? std::optional(k) : std::nullopt;
        return k > 0 ? std::optional(k - 1) : std::nullopt;
    };
    return std::visit(overloaded{
                          [&](const state_source& s) { return side(s); },
                          [&](const time_source& s) { return side(s); },
                          [](const fixed_source&) -> std::optional<std::size_t> { return std::nullopt; },
                          [](const static_parameter_source&) -> std::optional<std::size_t> { return std::nullopt; },
                      },
                      m_variables.at(index).source);
}

} // namespace ocpaudit
