#include "ocpaudit/core/units.hpp"

#include <cmath>

namespace ocpaudit::units {

double tu_s() { return std::sqrt(du_km * du_km * du_km / mu_sun_km3_s2); }
double vu_km_s() { return du_km / tu_s(); }
double tu_days() { return tu_s() / 86400.0; }

} // namespace ocpaudit::units
