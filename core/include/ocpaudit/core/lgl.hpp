#pragma once
/// @file
/// Legendre-Gauss-Lobatto nodes, quadrature weights and differentiation matrix
/// on [-1, 1], and barycentric weights for arbitrary nodes.

#include <Eigen/Core>

namespace ocpaudit {

/// The n LGL nodes on [-1, 1], ascending: -1, the roots of P'_{n-1}, 1. n >= 2.
[[nodiscard]] Eigen::VectorXd lgl_nodes(int n);
/// Quadrature weights w_i = 2 / (n (n - 1) P_{n-1}(x_i)^2) of lgl_nodes(n).
[[nodiscard]] Eigen::VectorXd lgl_weights(int n);
/// Differentiation matrix D, (D f)_i = p'(x_i) for the interpolant p of f at lgl_nodes(n).
[[nodiscard]] Eigen::MatrixXd lgl_differentiation_matrix(int n);
/// Maps lgl_nodes(n) onto [t0, tf].
[[nodiscard]] Eigen::VectorXd lgl_times(int n, double t0, double tf);
/// Legendre polynomial P_k(x).
[[nodiscard]] double legendre(int k, double x);

/// Barycentric weights w_j proportional to 1 / prod_{k != j} (x_j - x_k), on the
/// nodes mapped to [-1, 1] and scaled to a largest |w_j| of 1 (a common factor
/// cancels in the barycentric formula); finite for any number of distinct nodes.
[[nodiscard]] Eigen::VectorXd barycentric_weights(const Eigen::VectorXd& nodes);

} // namespace ocpaudit
