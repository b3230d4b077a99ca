#include "ocpaudit/core/model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace ocpaudit {

double model::control_distance(std::span<const double> /*x*/, std::span<const double> u1,
                               std::span<const double> u2) const
{
    const auto& periods = capabilities().control_periods;
    double d = 0.0;
    for (std::size_t k = 0; k < u1.size(); ++k) {
        const double period = k < periods.size() ? periods[k] : 0.0;
        const double diff = u1[k] - u2[k];
        d = std::max(d, period > 0.0 ? std::abs(std::remainder(diff, period)) : std::abs(diff));
    }
    return d;
}

void model::dynamics_under_law(std::span<const double> x, std::span<const double> lambda,
                               std::span<double> dxdt) const
{
    std::array<double, max_model_controls> u{}; // NOTE: make_model refuses a model with more controls
    const std::span<double> control(u.data(), static_cast<std::size_t>(nu()));
    optimal_control(x, lambda, control);
    dynamics(x, control, dxdt);
}

cartesian_state model::to_cartesian(std::span<const double> /*x*/) const
{
    throw std::logic_error("model " + id() + " declares no geometry: to_cartesian called without asking capabilities()");
}

void model::from_cartesian(const cartesian_state& /*c*/, std::span<const double> /*reference*/,
                           std::span<double> /*x*/) const
{
    throw std::logic_error("model " + id() +
                           " declares no geometry: from_cartesian called without asking capabilities()");
}

} // namespace ocpaudit
