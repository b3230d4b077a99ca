#include "ocpaudit/cases/event_constraint.hpp"

#include <algorithm>
#include <cmath>

namespace ocpaudit {

const char* to_string(event_target target)
{
    switch (target) {
    case event_target::solution: return "solution";
    case event_target::propagated: return "propagated";
    case event_target::both: return "both";
    }
    return "?";
}

double event_violation(const event_constraint& c, double value)
{
    if (std::isnan(value)) return value;
    return std::max({c.lower - value, value - c.upper, 0.0});
}

} // namespace ocpaudit
