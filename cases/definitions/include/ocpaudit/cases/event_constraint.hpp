#pragma once
/// @file
/// One boundary (event) condition of a case, lower <= expression <= upper.

#include <limits>
#include <string>

namespace ocpaudit {

/// Which final state an event constraint is checked on.
enum class event_target {
    solution,   ///< the solution's own nodes: check "event:<name>"
    propagated, ///< the re-propagated final state: check "event:<name>:propagated"
    both
};

[[nodiscard]] const char* to_string(event_target target);

struct event_constraint {
    std::string name;
    std::string expression;            ///< muparser syntax over event_variables names
    double lower = -std::numeric_limits<double>::infinity();
    double upper = std::numeric_limits<double>::infinity();
    event_target on = event_target::both;
};

/// Distance of @p value outside [lower, upper]: 0 inside, NaN for NaN.
[[nodiscard]] double event_violation(const event_constraint& c, double value);

} // namespace ocpaudit
