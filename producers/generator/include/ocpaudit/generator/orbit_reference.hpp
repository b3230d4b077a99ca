#pragma once
/// @file
/// From a 3-D problem of the table (orbit_transfer_problem.hpp) to a solution
/// file: the planar extremal embedded in 3-D, the continuation in the orbits'
/// eccentricity and inclination, and the extremal sampled at LGL nodes.
///
/// Guess: the problem's planar seed (transfer_problem.hpp), solved by the planar
/// generator, embedded at phi = 0, delta = pi/2 (omega_theta = v / r,
/// lambda_r += lambda_v omega_theta, lambda_omega_theta = lambda_v r,
/// lambda_phi = lambda_omega_phi = 0; the change of variables v = r omega_theta),
/// rotated by psi (nu_dep = psi - (Omega + omega) of the departure body,
/// nu_arr = theta_f + psi - (Omega + omega) of the arrival body).
/// NOTE: at s = 0 (circular coplanar) every rotation is an extremal: the
/// transversality conditions both reduce to lambda_theta = 0 and the Jacobian
/// has a null direction, so the continuation starts at s = 1 / steps. There the
/// rotation is fixed only to first order in s and both the least and the
/// greatest tf over psi are stationary; the first step is therefore solved
/// from phase_seeds rotations and the converged extremal of least tf is kept.
/// Every later step starts from the previous one's solution.

#include "ocpaudit/generator/newton_solve.hpp"
#include "ocpaudit/generator/orbit_transfer_problem.hpp"
#include "ocpaudit/generator/reference_solution.hpp"

#include <string>
#include <vector>

namespace ocpaudit::generator {

/// One Newton solve of the continuation.
struct continuation_step {
    double fraction = 0.0;       ///< s: eccentricities and inclinations times s
    int seeds = 1;               ///< Newton solves tried at this step
    int converged_seeds = 0;
    newton_result newton;        ///< the chosen one
    std::vector<newton_result> attempts; ///< every seed's solve, the chosen one included
};

/// The solved extremal, or why there is none.
struct orbit_reference_extremal {
    bool converged = false;
    std::string how_guessed;
    std::vector<continuation_step> steps;
    newton_result solution;                    ///< the last step's (s = 1)
    spherical_extremal_state final_state{};
};

/// The costates of the planar extremal state @p y embedded in 3-D (file
/// comment: lambda_r + lambda_v omega_theta, lambda_theta, 0, lambda_u,
/// lambda_v r, 0), for lambda(0) of a guess.
[[nodiscard]] std::array<double, 6> embedded_costates(const extremal_state& y);

[[nodiscard]] orbit_reference_extremal solve_orbit_reference(const orbit_transfer_problem& problem,
                                                             const reference_settings& settings = {});

/// The extremal from z (s = 1) sampled at the @p nodes LGL times of [0, tf],
/// stepping onto each node. Controls the steering law (spherical_steering),
/// H = 1 + lambda . f at each node; the anomalies, reduced to [0, 2 pi), are
/// the solution's static parameters (the problem's anomaly names) and @p anomalies
/// (departure, arrival).
struct orbit_sampled_solution {
    sampled_solution sampled;
    std::array<double, 2> anomalies{};
};
[[nodiscard]] orbit_sampled_solution sample_orbit_reference(const orbit_transfer_problem& problem,
                                                            const std::vector<double>& z, int nodes,
                                                            const std::string& producer,
                                                            const integration_settings& settings = {});

} // namespace ocpaudit::generator
