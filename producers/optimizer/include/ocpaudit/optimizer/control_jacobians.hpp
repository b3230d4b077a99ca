#pragma once
/// @file
/// The derivatives of the models' steering laws, which only the optimizer needs
/// (the steering-line segments of pseudospectral.hpp, the primer brackets of
/// fixed_mesh.hpp): a registry keyed by model id. A model's derivative is one file
/// (src/<model>_control_jacobian.cpp) and one line in src/control_jacobians.cpp.

#include <span>
#include <string_view>

namespace ocpaudit {
class model;
}

namespace ocpaudit::optimizer {

/// du*/dx and du*/dlambda of @p m's steering law u* = m.optimal_control(x, lambda), nu x
/// nx entries each, row-major (du_dx[c * nx + j] = du*_c/dx_j).
/// @return false, leaving both untouched, where the law is not differentiable at (x, lambda).
using control_jacobian = bool (*)(const model& m, std::span<const double> x, std::span<const double> lambda,
                                  std::span<double> du_dx, std::span<double> du_dlambda);

/// The derivative registered for model @p model_id; nullptr when there is none.
[[nodiscard]] control_jacobian find_control_jacobian(std::string_view model_id);

/// The registered derivative of m's steering law at (x, lambda) (see control_jacobian).
/// @return false, leaving both untouched, when none is registered for m.id() or the law
///         is not differentiable at (x, lambda).
[[nodiscard]] bool optimal_control_jacobian(const model& m, std::span<const double> x,
                                            std::span<const double> lambda, std::span<double> du_dx,
                                            std::span<double> du_dlambda);

} // namespace ocpaudit::optimizer
