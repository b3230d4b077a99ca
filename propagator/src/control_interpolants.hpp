#pragma once
// Internal: the concrete control interpolants, built by make_control_interpolant
// (interpolant_factory.cpp) from a phase whose shape the factory has checked.

#include "ocpaudit/propagator/interpolant.hpp"

#include <algorithm>
#include <cstddef>
#include <memory>

namespace ocpaudit::detail {

/// Components a hot-path function keeps on its stack (controls, costates, the
/// state-costate vector of the adjoint rhs). The factories reject larger models.
constexpr std::size_t max_stack_components = 32;

/// Outside [t0, tf] every interpolant returns its end values.
[[nodiscard]] inline double clamp_time(double t, double t0, double tf) { return std::clamp(t, t0, tf); }

[[nodiscard]] std::unique_ptr<control_interpolant> make_lagrange_interpolant(const phase& ph);
[[nodiscard]] std::unique_ptr<control_interpolant> make_linear_interpolant(const phase& ph);
[[nodiscard]] std::unique_ptr<control_interpolant> make_pchip_interpolant(const phase& ph);
[[nodiscard]] std::unique_ptr<control_interpolant> make_cubic_spline_interpolant(const phase& ph);
/// @pre ph.costates
[[nodiscard]] std::unique_ptr<control_interpolant> make_steering_interpolant(const phase& ph, const model& m);

} // namespace ocpaudit::detail
