#pragma once
/// @file
/// The thesis problems (Stevens 2002) the pseudospectral optimizer solves, beta =
/// 0.17, canonical units (DU = 1 AU, mu = 1), Earth on its circular orbit r = 1, the
/// planets' elements from the core body table (ocpaudit/core/body.hpp, thesis Table 9).
/// Every guess is honest: states linear in time between rough boundary values and a
/// constant control, never a known answer.

#include "ocpaudit/optimizer/ps_problem.hpp"

#include <string>
#include <vector>

namespace ocpaudit::optimizer {

/// Earth-Mars flyby in minimum time (Table 2): x0 = (1, 0, 0, 1), r(tf) = a_mars.
[[nodiscard]] ps_problem earth_mars_flyby();
/// Earth-Mars rendezvous in minimum time: also u(tf) = 0, v(tf) = 1/sqrt(a_mars).
[[nodiscard]] ps_problem earth_mars_rendezvous();
/// Earth-Mars-Earth double rendezvous in minimum total time (Table 4), no stay:
/// two phases joined by a continuous knot at Mars's orbit, back on Earth's orbit at
/// Earth's angle one revolution behind (theta(tf) = tf - 2 pi).
[[nodiscard]] ps_problem earth_mars_earth_rendezvous();
/// The double rendezvous with a stay at Mars (a stay knot riding with Mars, theta
/// advancing at Mars's mean motion), minimising the transit time (the two legs).
[[nodiscard]] ps_problem earth_mars_earth_stay();
/// Flyby of an elliptic coplanar Mars (the table's a and e, perihelion on the x
/// axis): r(tf) on Mars's orbit at theta(tf); the departure angle theta(0) is free.
[[nodiscard]] ps_problem earth_mars_flyby_elliptic();
/// Rendezvous with the elliptic Mars: r, u, v of Mars's orbit at theta(tf).
[[nodiscard]] ps_problem earth_mars_rendezvous_elliptic();

/// The double rendezvous of earth_mars_earth_rendezvous with the elliptic Mars of
/// earth_mars_rendezvous_elliptic (Earth circular): departure angle theta(0) free, the
/// outbound leg ends on Mars's orbit with its velocity at theta(tf_0), a continuous knot,
/// the return ends on Earth's orbit where Earth is, theta(tf) - theta(0) = n_E tf - 2 pi.
[[nodiscard]] ps_problem earth_mars_earth_rendezvous_elliptic();

/// The sail-angle rate bound of the rate-limited rendezvous, rad/TU (its reason:
/// NOTES.md, "The rate-limited rendezvous").
inline constexpr double rendezvous_rate_bound = 1.0;
/// earth_mars_rendezvous with model sail2d-rate: x = (r, theta, u, v, alpha), alpha
/// free at both ends, the control alpha_dot within +-@p alpha_dot_max.
[[nodiscard]] ps_problem earth_mars_rendezvous_rate(double alpha_dot_max);

/// Synodic period of the circular Earth (a = 1) and Mars (a_mars),
/// 2 pi / (n_earth - n_mars) = 13.4119568498 TU (2.1346 years).
[[nodiscard]] double earth_mars_synodic_period();

/// Earth-Mars synodic cycler with swingbys (thesis III.D.3, Tables 5 and 6): two
/// phases joined by a Mars swingby knot, one synodic period in all, closed by an
/// Earth swingby onto the next cycle's departure; Mayer cost V_inf(Mars) + V_inf(Earth).
[[nodiscard]] ps_problem synodic_cycler();

/// The double rendezvous with a free stay at Mars in minimum total time, lightness
/// number @p beta (the inner problem of the minimum-beta synodic cycler).
[[nodiscard]] ps_problem double_rendezvous_total_time(double beta);

/// By name. @throws input_error for an unknown name, listing the known ones.
[[nodiscard]] ps_problem problem_by_name(const std::string& name);
[[nodiscard]] std::vector<std::string> problem_names();

} // namespace ocpaudit::optimizer
