#pragma once
/// @file
/// The 3-D Earth-Mars-Earth double rendezvous with Kepler phasing at Earth
/// (Stevens 2002, chapter IV: 2.42 years), minimum total time, model
/// sail3d-spherical, beta = 0.17, Earth and Mars on their Table 9 orbits: two
/// phases joined at Mars with no stay, by indirect shooting.
///
/// Problem: x(0) = X_E(nu_E) (Earth's state at a free true anomaly),
/// x(T1) = X_M(nu_M) (Mars's state at a free anomaly; the state is continuous
/// there and phase 2 starts at once), x(tf) = X_E(N), tf = T1 + T2, where N is
/// where Earth actually is at tf: N = true_anomaly_after(earth, nu_E, tf).
///
/// Unknowns z (16): lambda(0) (6), T1, lambda(T1+) (6, the costates jump at the
/// interior rendezvous), T2, nu_E, nu_M.
/// Conditions (16), H = 1 + lambda . f, lambda(tf) the terminal multiplier:
///  - x(T1-) - X_M(nu_M) (6), x(tf) - X_E(N) (6), spherical coordinates, theta
///    on the sail's branch;
///  - (lambda(T1-) - lambda(T1+)) . dX_M/dnu_M = 0 (the jump is the interior
///    multiplier; stationarity in nu_M);
///  - lambda(0) . dX_E/dnu(nu_E) - lambda(tf) . dX_E/dnu(N) dN/dnu_E = 0
///    (stationarity in nu_E: the departure and, through Kepler, the arrival);
///  - H(T1-) - H(T1+) = 0 (T1 free, the interior condition independent of time);
///  - H(tf) - lambda(tf) . dX_E/dnu(N) dN/dtf = 0 (tf free, the target moving:
///    H(tf) + dPhi/dtf = 0 with Phi = lambda(tf) . (x(tf) - X_E(N(tf)))).
/// Kepler (M = M0 + n t, dM/dnu = n r^2 / h): dN/dnu_E = r(nu_E)^2 / r(K)^2,
/// dN/dtf = h / r(K)^2, h = sqrt(mu a (1 - e^2)), K the Kepler anomaly (N
/// itself but for the homotopy's offset below). dX/dnu is orbit_tangent
/// (orbit_transfer_problem.hpp). H is constant on each phase but not zero.
///
/// Homotopy (double_rendezvous_options::return_offset): Earth's return anomaly
/// N = true_anomaly_after(nu_E, tf) + delta (the derivatives unchanged). At
/// delta_0, the phase by which the two single-leg extremals, concatenated, miss
/// Earth, they solve the conditions: the target reaches the point where the
/// reachable set is born (tf = T1 + T2 of the legs), H = 0 and lambda_theta = 0
/// satisfy H(tf) = lambda(tf) . dX_E/dt. delta = 0 is the problem.
/// free_return (an oracle): N is an unknown of its own (z[16]) with
/// lambda(tf) . dX_E/dnu(N) = 0, lambda(0) . dX_E/dnu(nu_E) = 0 and H(tf) = 0.
/// separate_junction (with free_return, an oracle): phase 2 starts at Mars's
/// state at its own anomaly z[17], lambda(T1+) . dX_M/dnu(z[17]) = 0,
/// lambda(T1-) . dX_M/dnu(nu_M) = 0, H(T1-) = 0: two independent single legs.

#include "ocpaudit/generator/orbit_reference.hpp"

#include <array>
#include <string>
#include <vector>

namespace ocpaudit::generator {

/// Positions in z.
namespace dr {
inline constexpr std::size_t lambda0 = 0;
inline constexpr std::size_t t1 = 6;
inline constexpr std::size_t lambda1 = 7;
inline constexpr std::size_t t2 = 13;
inline constexpr std::size_t nu_earth = 14;
inline constexpr std::size_t nu_mars = 15;
inline constexpr std::size_t nu_return = 16;      ///< free_return only
inline constexpr std::size_t nu_mars_depart = 17; ///< separate_junction only
inline constexpr std::size_t unknowns = 16;
/// Residual positions that differ from z's.
inline constexpr std::size_t nu_earth_condition = 13;
} // namespace dr

struct double_rendezvous_options {
    double return_offset = 0.0;  ///< delta (rad): 0 is Kepler phasing at Earth
    bool free_return = false;
    bool separate_junction = false;
    /// sigma (rad, an oracle's homotopy): phase 2 starts at Mars's state at
    /// nu_M + sigma (a stay of fixed anomaly); the nu_M condition becomes
    /// lambda(T1-) . dX_M/dnu(nu_M) - lambda(T1+) . dX_M/dnu(nu_M + sigma) = 0.
    double junction_offset = 0.0;

    [[nodiscard]] std::size_t unknowns() const
    {
        return dr::unknowns + (free_return ? 1 : 0) + (separate_junction ? 1 : 0);
    }
};

/// The problem's constants.
inline constexpr double double_rendezvous_beta = 0.17;

/// Earth (departure and return) and Mars at a continuation fraction
/// (orbit_at_fraction: e and i times s).
[[nodiscard]] orbit_pair double_rendezvous_orbits(double fraction);

/// The return anomaly N and its derivatives in nu_E and tf (file comment).
struct return_anomaly {
    double nu = 0.0;
    double d_nu_earth = 0.0;
    double d_tf = 0.0;
};
[[nodiscard]] return_anomaly double_rendezvous_return_anomaly(const body& earth, double nu_earth, double tf,
                                                              const double_rendezvous_options& options);

/// y(0): Earth's state at z[14] on the Table 9 orbit (s = 1), lambda(0) = z[0..5].
[[nodiscard]] spherical_extremal_state initial_double_rendezvous_state(const std::vector<double>& z,
                                                                       double fraction = 1.0);

struct double_rendezvous_evaluation {
    bool ok = false;
    std::vector<double> residual;
    spherical_extremal_state junction_before{}; ///< y(T1-)
    spherical_extremal_state junction_after{};  ///< y(T1+)
    spherical_extremal_state final_state{};     ///< y(tf)
};
[[nodiscard]] double_rendezvous_evaluation evaluate_double_rendezvous(const sail3d_spherical& model,
                                                                      const orbit_pair& orbits,
                                                                      const std::vector<double>& z,
                                                                      const double_rendezvous_options& options,
                                                                      const integration_settings& settings);

/// Newton on the conditions at one fraction. With @p fixed_nu_earth (circular
/// coplanar orbits, where every rotation is an extremal), nu_E is held at
/// z[14] and its condition left out (it then holds by the rotation symmetry).
[[nodiscard]] newton_result solve_double_rendezvous_at(const sail3d_spherical& model, double fraction,
                                                       const std::vector<double>& guess,
                                                       const double_rendezvous_options& options,
                                                       bool fixed_nu_earth, const shooting_settings& settings);
/// The same on any orbits (the studies: Earth circular, Mars coplanar, ...).
[[nodiscard]] newton_result solve_double_rendezvous_on(const sail3d_spherical& model, const orbit_pair& orbits,
                                                       const std::vector<double>& guess,
                                                       const double_rendezvous_options& options,
                                                       bool fixed_nu_earth, const shooting_settings& settings);

/// From the solution @p z on @p from to the one on @p to: e and i of each
/// body blended linearly in @p steps equal steps, a secant predictor from the
/// two previous solutions, a failed step retried at half the step (down to
/// 1 / (64 steps)). The last solve (converged or the failure).
[[nodiscard]] newton_result continue_double_rendezvous(const sail3d_spherical& model, const orbit_pair& from,
                                                       const orbit_pair& to, std::vector<double> z, int steps,
                                                       const double_rendezvous_options& options);

/// z of the two planar single-leg extremals (earth-mars-rendezvous,
/// mars-earth-rendezvous), embedded in 3-D and concatenated, at nu_E =
/// -(Omega + omega)_earth (longitude 0), and the return offset delta_0 that
/// makes it a solution on circular coplanar orbits.
struct double_rendezvous_seed {
    bool ok = false;
    std::string failure;
    std::vector<double> z;
    double return_offset = 0.0;
};
[[nodiscard]] double_rendezvous_seed planar_double_rendezvous_seed(const reference_settings& settings = {});

struct double_rendezvous_extremal {
    bool converged = false;
    std::string how_guessed;
    std::vector<continuation_step> phasing_steps;  ///< delta = (1 - k / n) delta_0 at s = 0, nu_E fixed
    std::vector<continuation_step> orbit_steps;    ///< s = k / m at delta = 0
    newton_result solution;                        ///< s = 1, delta = 0
    double_rendezvous_evaluation evaluation;       ///< at the solution
};

/// The shooting settings of the double rendezvous: the planar ones but for
/// the Jacobian step and the acceptance.
/// NOTE: over 14 to 15 TU and two phases the Earth-arrival conditions carry
/// about 1e-10 to 1e-9 of integration noise (the planar and the 3-D
/// integrations of one single-leg extremal differ by 1e-9 after 7 TU), and on
/// circular orbits the conditions are ill-conditioned (least singular value of
/// the Jacobian 1.6e-5 beside the rotation's null direction): KINSOL's line
/// search stalls between 1e-12 and 9.4e-9 along the circular path (measured),
/// so acceptance is 1e-8; at Table 9 it converges to 4.4e-13. Central
/// differences of relative step 1e-5 mislead Newton there (it stalled at
/// 1.8e-7 from a 1e-9 guess); 1e-6 converges.
[[nodiscard]] shooting_settings double_rendezvous_shooting();

struct double_rendezvous_settings {
    reference_settings reference{.shooting = double_rendezvous_shooting()};
    int phasing_steps = 16;
    int orbit_steps = 4;   ///< 0: stop on circular coplanar orbits (the planar oracle)
    int phase_seeds = 8;
};

/// Continuation: delta from delta_0 to 0 on circular coplanar orbits (nu_E fixed), then
/// s from 0 to 1 (phase_seeds rotations at the first step, least tf kept).
[[nodiscard]] double_rendezvous_extremal solve_double_rendezvous(const double_rendezvous_settings& settings = {});

/// The extremal from z (s = 1, delta = 0) sampled at @p nodes LGL times per phase,
/// phase 2 from phase 1's last node (state) and lambda(T1+); a continuous knot
/// at Mars; static parameters nu_earth, nu_mars reduced to [0, 2 pi).
struct double_rendezvous_sampled {
    sampled_solution sampled;
    std::array<double, 2> anomalies{};
};
[[nodiscard]] double_rendezvous_sampled sample_double_rendezvous(const std::vector<double>& z, int nodes,
                                                                 const std::string& producer,
                                                                 const integration_settings& settings = {});

} // namespace ocpaudit::generator
