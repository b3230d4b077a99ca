#include "check_helpers.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/core/units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

namespace ocpaudit {

using namespace detail;

check_result check_steering_law(const solution& sol, const model& m, double threshold_deg)
{
    const char* name = "steering_law";
    const char* unit = "deg";
    if (int p = phase_without_costates(sol); p >= 0)
        return skipped(name, threshold_deg, unit, fmt::format("phase {} has no costates", p));
    const int nx = m.nx(), nu = m.nu();
    std::vector<double> law(nu);
    extreme worst(true);
    double sum_sq = 0.0;
    int count = 0, worst_component = 0;
    row_buffer x, u, l;
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        // NOTE: interior nodes only: at the ends transversality may zero the
        // costates that steer (a flyby's lambda_u(tf) = lambda_v(tf) = 0), where the law is undefined.
        for (Eigen::Index i = 1; i + 1 < ph.nodes(); ++i) {
            m.optimal_control(x.of(ph.states, i, nx), l.of(*ph.costates, i, nx), law);
            const auto ui = u.of(ph.controls, i, nu);
            for (int k = 0; k < nu; ++k) {
                const double diff = units::rad_to_deg(std::abs(ui[k] - law[k]));
                sum_sq += diff * diff;
                ++count;
                if (worst.take(diff, static_cast<int>(p), static_cast<int>(i))) worst_component = k;
            }
        }
    }
    if (count == 0) return skipped(name, threshold_deg, unit, "no interior nodes");
    return {name, judge_at_most(worst.value, threshold_deg), worst.value, threshold_deg, unit,
            fmt::format("phase {}, node {}, control {}", worst.phase, worst.node,
                        m.control_names().at(static_cast<std::size_t>(worst_component))),
            fmt::format("RMS {:.4g} deg over {} interior node controls", std::sqrt(sum_sq / count), count)};
}

} // namespace ocpaudit
