#include "ocpaudit/propagator/interpolant.hpp"

#include <array>
#include <cstddef>

namespace ocpaudit {

void control_interpolant::dynamics(const model& m, double t, std::span<const double> x, std::span<double> dxdt) const
{
    std::array<double, max_model_controls> u; // NOTE: make_model refuses a model with more controls
    const std::span<double> control(u.data(), static_cast<std::size_t>(m.nu()));
    evaluate(t, x, control);
    m.dynamics(x, control, dxdt);
}

} // namespace ocpaudit
