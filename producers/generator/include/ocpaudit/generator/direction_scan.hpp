#pragma once
/// @file
/// Initial guesses for the shooting solve by a brute-force scan over the
/// directions of lambda(0) with the H = 0 normalisation.
///
/// The steering law depends on the direction of lambda only, so a unit direction
/// d of (lambda_r, lambda_u, lambda_v)(0) fixes alpha(0) and f(x0, alpha(0)); the
/// scale k > 0 then follows from H(0) = 1 + k d . f = 0 (H is constant, so
/// H(tf) = 0 holds for every candidate). Each direction is integrated once up to
/// t_max and the time of least terminal miss is recorded, leaving three
/// conditions (the r, u, v or r, lambda_u, lambda_v part of the residual) to be
/// met by the two angles of d and tf. The best few minima seed Newton solves.

#include "ocpaudit/generator/transfer_problem.hpp"

#include <vector>

namespace ocpaudit::generator {

struct scan_settings {
    int azimuth_steps = 96;    ///< over [0, 2 pi)
    int elevation_steps = 48;  ///< over (-pi/2, pi/2), cell centres
    double t_max = 12.0;       ///< TU, about two years: beyond any beta = 0.17 Earth-Mars transfer
    double sample_step = 0.01; ///< TU between miss evaluations
    /// NOTE: a guess only seeds Newton, so 1e-9 (dense-output Dormand-Prince 5)
    /// is ample and keeps the scan to seconds.
    double tolerance = 1e-9;
    double r_min = 0.2;        ///< a trajectory leaving [r_min, r_max] is abandoned
    double r_max = 4.0;
    int candidates = 8;        ///< best distinct minima returned
};

struct scan_candidate {
    shooting_unknowns z{};
    double miss = 0.0;         ///< Euclidean norm of the three conditions at z[3]
    int azimuth_index = 0;
    int elevation_index = 0;
};

/// Best @p settings.candidates local minima of the miss, ascending by miss;
/// minima closer than two grid cells to a better one are dropped.
[[nodiscard]] std::vector<scan_candidate> scan_directions(const transfer_problem& problem,
                                                          const sail2d_polar& model,
                                                          const scan_settings& settings = {});

} // namespace ocpaudit::generator
