#include "ocpaudit/optimizer/acceptance.hpp"

#include <cmath>

namespace ocpaudit::optimizer {

bool adoptable(const ps_result& next, const ps_result& current)
{
    const bool worse = next.objective - current.objective > objective_tolerance * std::abs(current.objective);
    return next.status == "Solve_Succeeded" && !worse;
}

} // namespace ocpaudit::optimizer
