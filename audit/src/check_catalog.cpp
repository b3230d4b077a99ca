#include "ocpaudit/audit/check_catalog.hpp"

#include "ocpaudit/cases/check_event_constraints.hpp"
#include "ocpaudit/mission/corner_conditions.hpp"
#include "ocpaudit/mission/mission_settings.hpp"

#include <cctype>
#include <optional>
#include <string>

namespace ocpaudit {

namespace {

check_definition produced_elsewhere(std::string name, std::string unit, std::optional<double> default_threshold,
                                    std::string reason)
{
    check_definition d;
    d.name = std::move(name);
    d.unit = std::move(unit);
    d.default_threshold = default_threshold;
    d.reason = std::move(reason);
    return d;
}

/// The end of the text @p placeholder matches at @p name[from..], or npos.
std::size_t match_placeholder(std::string_view placeholder, std::string_view name, std::size_t from,
                              char next_literal)
{
    std::size_t i = from;
    if (placeholder == "<k>") {
        while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
    } else if (placeholder == "<kind>") {
        while (i < name.size() && (std::isalpha(static_cast<unsigned char>(name[i])) || name[i] == '_')) ++i;
    } else {
        while (i < name.size() && name[i] != ':' && name[i] != next_literal) ++i;
    }
    return i == from ? std::string_view::npos : i;
}

} // namespace

const std::vector<check_definition>& mission_check_definitions()
{
    // NOTE: the defaults are mission_settings.hpp's (a case's /mission section
    // replaces them), none of them a --threshold: they are the linkage
    // tolerances of a converged NLP (1e-6 DU = 150 km, 1e-6 TU = 5 s, 1e-6 VU = 3 cm/s).
    const double position = default_knot_position_tolerance, time = default_knot_time_tolerance;
    const double state = default_knot_state_tolerance, vinf = default_vinf_tolerance;
    static const std::vector<check_definition> checks{
        produced_elsewhere("swingby:<k>:position", "DU", position,
                           "Cartesian distance between the two sides' positions at the knot"),
        produced_elsewhere("swingby:<k>:time", "TU", time, "|t_0(k+1) - t_f(k)|: both sides meet at one time"),
        produced_elsewhere("swingby:<k>:radius", "DU", position, "max |r - a_body| of both sides: the body is there"),
        produced_elsewhere("swingby:<k>:vinf", "VU", vinf,
                           "||V_inf-| - |V_inf+|| (eq. 16); a 1 m/s powered swingby, 3.4e-5 VU, must fail"),
        produced_elsewhere("swingby:<k>:periapsis", "body radii", periapsis_limits{}.rp_min,
                           "r_p from the turn angle (eqs. 17-19) within the case's limits; 1 radius is the surface"),
        produced_elsewhere("continuous:<k>:state", "canonical", state,
                           "max |x(k+1, first) - x(k, last)| over the components"),
        produced_elsewhere("continuous:<k>:time", "TU", time, "|t_0(k+1) - t_f(k)|"),
        produced_elsewhere("continuous:<k>:costate", "relative", default_corner_costate_tolerance,
                           "corner condition at a free continuous knot: max |lambda+ - lambda-| / max |lambda| there; "
                           "skipped where the case's events name the knot, inconclusive over it without a case"),
        produced_elsewhere("continuous:<k>:hamiltonian", "relative", default_corner_hamiltonian_tolerance,
                           "corner condition: |H+ - H-| / the hamiltonian_spread scale of both phases, H from the "
                           "model; skipped and inconclusive as the costate one"),
        produced_elsewhere("impulse:<k>:position", "DU", position, "Cartesian distance between the two sides' positions"),
        produced_elsewhere("impulse:<k>:time", "TU", time, "|t_0(k+1) - t_f(k)|"),
        produced_elsewhere("impulse:<k>:delta_v", "canonical", state,
                           "max |delta_v - (x(k+1, first) - x(k, last))|; skipped without delta_v"),
        produced_elsewhere("<kind>:<k>:delta_v", "canonical", state,
                           "a swingby, continuous or stay knot that records a delta_v: the same, per component"),
        produced_elsewhere("stay:<k>:arrival", "DU", position, "|r - a_body| at the last node of phase k"),
        produced_elsewhere("stay:<k>:departure", "DU", position, "|r - a_body| at the first node of phase k + 1"),
        produced_elsewhere("stay:<k>:time", "TU", time, "how far phase k + 1 starts before phase k ends (a gap is allowed)"),
        produced_elsewhere("<kind>:<k>", "", std::nullopt,
                           "inconclusive: a knot the model cannot judge (no geometry, states of another size)"),
        produced_elsewhere("launch_delta_v", "km/s", std::nullopt,
                           "|V_0 - V_launch_body| at phase 0 node 0 (eq. 20), when the case sets a limit"),
        produced_elsewhere("chained:final_drift", "canonical", std::nullopt,
                           "the chained propagation's drift at the last node against the phases' and knots' "
                           "tolerances carried through the STMs; inconclusive when not explained to first order"),
    };
    return checks;
}

const std::vector<check_definition>& case_check_definitions()
{
    static const std::vector<check_definition> checks{
        produced_elsewhere("case_parameters", "relative", case_parameter_tolerance,
                           "the file's model, cost, phase count and parameters are the case's (declared, not computed)"),
        produced_elsewhere("event:<name>", "canonical", std::nullopt,
                           "a case's event constraint on the solution's nodes, within the case's tolerance"),
        produced_elsewhere("event:<name>:propagated", "canonical", std::nullopt,
                           "the same on the propagated final state, the case's propagated tolerance through its gradient"),
    };
    return checks;
}

const std::vector<check_definition>& registered_checks()
{
    static const std::vector<check_definition> all = [] {
        std::vector<check_definition> out = node_checks();
        for (const auto* part : {&mission_check_definitions(), &case_check_definitions()})
            out.insert(out.end(), part->begin(), part->end());
        // NOTE: made by audit() itself (audit/src/audit.cpp), only when spent.
        out.push_back(produced_elsewhere("time_budget", "s", audit_settings{}.time_budget_seconds,
                                         "the audit's wall clock against --time-budget (300 s): when spent, the "
                                         "propagations stop and every check is inconclusive"));
        return out;
    }();
    return all;
}

bool matches_check_name(std::string_view pattern, std::string_view name)
{
    std::size_t p = 0, n = 0;
    while (p < pattern.size()) {
        if (pattern[p] == '<') {
            const std::size_t close = pattern.find('>', p);
            if (close == std::string_view::npos) return false;
            const char next = close + 1 < pattern.size() ? pattern[close + 1] : '\0';
            const std::size_t end = match_placeholder(pattern.substr(p, close + 1 - p), name, n, next);
            if (end == std::string_view::npos) return false;
            n = end;
            p = close + 1;
            continue;
        }
        if (n >= name.size() || name[n] != pattern[p]) return false;
        ++p;
        ++n;
    }
    return n == name.size();
}

const check_definition* find_check_definition(std::string_view name)
{
    // NOTE: exact names first, so `feasibility` never reads as a `<kind>:<k>`.
    for (const auto& d : registered_checks())
        if (d.name == name) return &d;
    for (const auto& d : registered_checks())
        if (matches_check_name(d.name, name)) return &d;
    return nullptr;
}

} // namespace ocpaudit
