#include "ocpaudit/propagator/interpolant.hpp"

#include "control_interpolants.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/validate_solution.hpp"

#include <fmt/format.h>

#include <array>
#include <utility>

namespace ocpaudit {

namespace {

constexpr std::array<std::pair<interpolant_kind, const char*>, 5> interpolant_names{{
    {interpolant_kind::lagrange, "lagrange"},
    {interpolant_kind::linear, "linear"},
    {interpolant_kind::pchip, "pchip"},
    {interpolant_kind::cubic_spline, "cubic-spline"},
    {interpolant_kind::steering, "steering"},
}};

// NOTE: Boost.Math's pchip needs four points for its one-sided end slopes.
constexpr Eigen::Index pchip_min_nodes = 4;

void check_phase(interpolant_kind kind, const phase& ph, const model& m)
{
    const std::string at = ph.name.empty() ? std::string("phase") : fmt::format("phase '{}'", ph.name);
    if (m.nx() < 1 || static_cast<std::size_t>(m.nx()) > detail::max_stack_components
        || static_cast<std::size_t>(m.nu()) > detail::max_stack_components)
        throw_input_error(at + ": model " + m.id(), fmt::format("nx = {}, nu = {}", m.nx(), m.nu()),
                          fmt::format("at most {} states and controls", detail::max_stack_components));
    // NOTE: the format's rules (times, shapes, finite values) are
    // validate_solution's; a solution read from a file has passed them already.
    // They are applied here once more, by the same code, only because a phase
    // may be built in memory, and an interpolant over a misshapen one would read
    // out of bounds. What follows are the interpolants' own needs.
    validate_phase(ph, m, at);
    if (kind == interpolant_kind::steering && !ph.costates)
        throw_input_error(at + ": costates", "none", "costates for the steering interpolant");
    if (kind == interpolant_kind::pchip && ph.nodes() < pchip_min_nodes)
        throw_input_error(at + ": time", fmt::format("{} nodes", ph.nodes()),
                          fmt::format("at least {} nodes for pchip", pchip_min_nodes));
}

} // namespace

const char* to_string(interpolant_kind kind)
{
    for (const auto& [k, name] : interpolant_names)
        if (k == kind) return name;
    return "unknown-interpolant";
}

std::optional<interpolant_kind> interpolant_kind_from_string(const std::string& text)
{
    for (const auto& [k, name] : interpolant_names)
        if (text == name) return k;
    return std::nullopt;
}

std::vector<interpolant_kind> all_interpolant_kinds()
{
    std::vector<interpolant_kind> kinds;
    for (const auto& entry : interpolant_names) kinds.push_back(entry.first);
    return kinds;
}

std::unique_ptr<control_interpolant> make_control_interpolant(interpolant_kind kind, const phase& ph, const model& m)
{
    check_phase(kind, ph, m);
    switch (kind) {
    case interpolant_kind::lagrange:
        return detail::make_lagrange_interpolant(ph);
    case interpolant_kind::linear:
        return detail::make_linear_interpolant(ph);
    case interpolant_kind::pchip:
        return detail::make_pchip_interpolant(ph);
    case interpolant_kind::cubic_spline:
        return detail::make_cubic_spline_interpolant(ph);
    case interpolant_kind::steering:
        return detail::make_steering_interpolant(ph, m);
    }
    throw_input_error("interpolant kind", fmt::format("{}", static_cast<int>(kind)), "a known interpolant_kind");
}

} // namespace ocpaudit
