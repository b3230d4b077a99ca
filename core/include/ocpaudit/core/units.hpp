#pragma once
/// @file
/// Canonical heliocentric units (DU = 1 AU, mu_sun = 1, TU = sqrt(DU^3/mu_sun) =
/// year / 2 pi). Everything inside ocpaudit is canonical; these are for reports.

namespace ocpaudit::units {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double du_km = 1.495978707e8;     ///< IAU astronomical unit
inline constexpr double mu_sun_km3_s2 = 1.32712440018e11;
/// TU in seconds, sqrt(DU^3 / mu_sun) = 5.0226e6 s (thesis Table 1: 5.023e6 s).
[[nodiscard]] double tu_s();
/// VU = DU / TU in km/s, 29.78 km/s.
[[nodiscard]] double vu_km_s();
[[nodiscard]] double tu_days();
/// Canonical time to years: one year is 2 pi TU in these units.
[[nodiscard]] inline double tu_to_years(double t) { return t / (2.0 * pi); }
[[nodiscard]] inline double rad_to_deg(double a) { return a * 180.0 / pi; }

} // namespace ocpaudit::units
