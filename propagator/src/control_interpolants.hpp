#pragma once
// Internal: the concrete control interpolants, built by make_control_interpolant
// (interpolant_factory.cpp) from a phase whose shape the factory has checked.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

namespace ocpaudit::detail {

/// Components a hot-path function keeps on its stack (controls, costates, the
/// state-costate vector of the adjoint rhs, 2 nx). NOTE: make_model refuses a
/// model beyond max_model_states / max_model_controls, so none overflows it.
constexpr std::size_t max_stack_components =
    2 * static_cast<std::size_t>(std::max(max_model_states, max_model_controls));

/// Outside [t0, tf] every interpolant returns its end values.
[[nodiscard]] inline double clamp_time(double t, double t0, double tf) { return std::clamp(t, t0, tf); }

/// One Boost.Math interpolator per control component, evaluated at the clamped
/// time: the shell the pchip and cubic-spline interpolants share.
template <class Component>
class per_component_interpolant final : public control_interpolant {
public:
    per_component_interpolant(interpolant_kind kind, const phase& ph, std::vector<Component> components)
        : m_kind(kind), m_components(std::move(components)), m_t0(ph.t0()), m_tf(ph.tf())
    {
    }
    [[nodiscard]] interpolant_kind kind() const override { return m_kind; }
    void evaluate(double t, std::span<const double> /*x*/, std::span<double> u) const override
    {
        t = clamp_time(t, m_t0, m_tf);
        for (std::size_t k = 0; k < m_components.size(); ++k) u[k] = m_components[k](t);
    }

private:
    interpolant_kind m_kind;
    std::vector<Component> m_components; ///< one per control component
    double m_t0;
    double m_tf;
};

[[nodiscard]] std::unique_ptr<control_interpolant> make_lagrange_interpolant(const phase& ph);
[[nodiscard]] std::unique_ptr<control_interpolant> make_linear_interpolant(const phase& ph);
[[nodiscard]] std::unique_ptr<control_interpolant> make_pchip_interpolant(const phase& ph);
[[nodiscard]] std::unique_ptr<control_interpolant> make_cubic_spline_interpolant(const phase& ph);
/// @pre ph.costates
[[nodiscard]] std::unique_ptr<control_interpolant> make_steering_interpolant(const phase& ph, const model& m);

} // namespace ocpaudit::detail
