#include "ocpaudit/cases/event_constraint.hpp"

#include <algorithm>
#include <cmath>
#include <regex>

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

bool depends_on_time(const event_constraint& c)
{
    static const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
    static const std::regex time_name("t_(0|f)(_p[0-9]+)?");
    for (auto it = std::sregex_iterator(c.expression.begin(), c.expression.end(), identifier);
         it != std::sregex_iterator(); ++it)
        if (std::regex_match(it->str(), time_name)) return true;
    return false;
}

} // namespace ocpaudit
