#pragma once
/// @file
/// The minimum-time transfers between circular coplanar orbits that the generator
/// solves (Stevens 2002, chapter III), as a table, and their shooting residual.
///
/// Unknowns z = (lambda_r(0), lambda_u(0), lambda_v(0), tf); lambda_theta = 0
/// throughout because theta(tf) is free (transversality) and H does not depend on
/// theta (lambda_theta' = 0).
///
/// Residual, minimum time (F = 1, free tf so H(tf) = 0):
///  - flyby:      r(tf) - r_f, lambda_u(tf), lambda_v(tf), H
///                (u(tf), v(tf) free => their costates vanish);
///  - rendezvous: r(tf) - r_f, u(tf), v(tf) - 1/sqrt(r_f), H.
/// NOTE: H is imposed at t = 0, not at tf. The problem is autonomous, so H is
/// constant along an extremal and H(0) = 0 is the same condition; but at a flyby's
/// tf lambda_u = lambda_v = 0, the steering law is undefined there, and H(tf)
/// evaluated through it is not differentiable in z, which stalls Newton at
/// |H| ~ 1e-5. H(0) = 1 + lambda(0) . f(x0, alpha(lambda(0))) is smooth in z.

#include "ocpaudit/generator/extremal.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit::generator {

enum class terminal_kind {
    flyby,     ///< reach the radius, velocity free
    rendezvous ///< reach the circular orbit: radius and circular velocity
};

/// z = (lambda_r(0), lambda_u(0), lambda_v(0), tf).
using shooting_unknowns = std::array<double, 4>;

struct transfer_problem {
    std::string_view id;          ///< command-line name, e.g. "earth-mars-flyby"
    std::string_view description;
    std::string_view thesis_reference;
    double beta = 0.17;
    std::array<double, 4> x0{};   ///< r, theta, u, v at t = 0
    double r_target = 1.0;
    terminal_kind terminal = terminal_kind::flyby;
    /// Known starting point of the Newton solve; absent => direction scan (direction_scan.hpp).
    std::optional<shooting_unknowns> guess;
};

/// Every problem the generator knows, in a fixed order.
[[nodiscard]] const std::vector<transfer_problem>& transfer_problems();
/// @throws input_error naming @p id and the known ids.
[[nodiscard]] const transfer_problem& find_transfer_problem(std::string_view id);

/// Circular speed 1/sqrt(r) (mu = 1).
[[nodiscard]] double circular_speed(double r);

/// y(0) = (x0, lambda_r, 0, lambda_u, lambda_v) from the unknowns.
[[nodiscard]] extremal_state initial_extremal_state(const transfer_problem& problem, const shooting_unknowns& z);

/// The 4 conditions (see the file comment): three at y(tf), H at y(0).
[[nodiscard]] std::array<double, 4> shooting_residual(const transfer_problem& problem, const sail2d_polar& model,
                                                      const extremal_state& y_initial,
                                                      const extremal_state& y_final);

/// Speed relative to the circular velocity of the target orbit at y(tf), DU/TU.
[[nodiscard]] double relative_speed_to_target(const transfer_problem& problem, const extremal_state& y_final);

} // namespace ocpaudit::generator
