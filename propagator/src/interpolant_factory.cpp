#include "ocpaudit/propagator/interpolant.hpp"

#include "control_interpolants.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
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

std::string where(const phase& ph)
{
    return ph.name.empty() ? std::string("phase") : fmt::format("phase '{}'", ph.name);
}

void check_finite(const Eigen::MatrixXd& values, const std::string& what)
{
    for (Eigen::Index i = 0; i < values.rows(); ++i)
        for (Eigen::Index j = 0; j < values.cols(); ++j)
            if (!std::isfinite(values(i, j)))
                throw_input_error(fmt::format("{}[{}][{}]", what, i, j), fmt::format("{}", values(i, j)),
                                  "a finite value");
}

void check_phase(interpolant_kind kind, const phase& ph, const model& m)
{
    const std::string at = where(ph);
    const Eigen::Index n = ph.nodes();
    if (n < 2) throw_input_error(at + ": time", fmt::format("{} nodes", n), "at least 2 nodes");
    for (Eigen::Index i = 1; i < n; ++i)
        if (!(ph.time(i) > ph.time(i - 1)))
            throw_input_error(fmt::format("{}: time[{}]", at, i),
                              fmt::format("{:.17g} after {:.17g}", ph.time(i), ph.time(i - 1)),
                              "strictly increasing times");
    check_finite(ph.time, at + ": time");
    if (m.nx() < 1 || static_cast<std::size_t>(m.nx()) > detail::max_stack_components
        || static_cast<std::size_t>(m.nu()) > detail::max_stack_components)
        throw_input_error(at + ": model " + m.id(), fmt::format("nx = {}, nu = {}", m.nx(), m.nu()),
                          fmt::format("at most {} states and controls", detail::max_stack_components));
    if (ph.controls.rows() != n || ph.controls.cols() != m.nu())
        throw_input_error(at + ": controls", fmt::format("{} x {}", ph.controls.rows(), ph.controls.cols()),
                          fmt::format("{} x {} (nodes x nu of {})", n, m.nu(), m.id()));
    if (kind == interpolant_kind::steering) {
        if (!ph.costates)
            throw_input_error(at + ": costates", "none", "costates for the steering interpolant");
        if (ph.costates->rows() != n || ph.costates->cols() != m.nx())
            throw_input_error(at + ": costates", fmt::format("{} x {}", ph.costates->rows(), ph.costates->cols()),
                              fmt::format("{} x {} (nodes x nx of {})", n, m.nx(), m.id()));
        check_finite(*ph.costates, at + ": costates");
    } else {
        check_finite(ph.controls, at + ": controls");
    }
    if (kind == interpolant_kind::pchip && n < pchip_min_nodes)
        throw_input_error(at + ": time", fmt::format("{} nodes", n),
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
