#include "check_helpers.hpp"
#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/core/units.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <span>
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
    std::array<double, max_model_controls> law{};
    const std::span<double> law_view(law.data(), static_cast<std::size_t>(nu));
    extreme worst(true);
    double sum_sq = 0.0;
    int count = 0;
    row_buffer x, u, l;
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        // NOTE: interior nodes only: at the ends transversality may zero the
        // costates that steer (a flyby's lambda_u(tf) = lambda_v(tf) = 0), where the law is undefined.
        for (Eigen::Index i = 1; i + 1 < ph.nodes(); ++i) {
            const auto xi = x.of(ph.states, i, nx);
            m.optimal_control(xi, l.of(*ph.costates, i, nx), law_view);
            // NOTE: the model's own metric (the sail: the angle between the sail
            // normals, so edge-on at -pi/2 and +pi/2 is one sail; a cone and clock
            // pair: the angle between the directions, defined at a zero cone angle).
            const double diff = units::rad_to_deg(m.control_distance(xi, u.of(ph.controls, i, nu), law_view));
            sum_sq += diff * diff;
            ++count;
            worst.take(diff, static_cast<int>(p), static_cast<int>(i));
        }
    }
    if (count == 0) return skipped(name, threshold_deg, unit, "no interior nodes");
    return {name, judge_at_most(worst.value, threshold_deg), worst.value, threshold_deg, unit,
            fmt::format("phase {}, node {}", worst.phase, worst.node),
            fmt::format("RMS {:.4g} deg over {} interior nodes ({})", std::sqrt(sum_sq / count), count,
                        m.capabilities().control_metric)};
}

/// The registry entry (check_registry.cpp: CHECK(steering_law)).
check_definition steering_law_check()
{
    return reading_costates(node_check("steering_law", "deg",
                      "largest angle between the file's controls and the steering law at interior nodes",
                      member_threshold("steering_law", &audit_thresholds::steering_law_deg, "deg",
                                       "a direct method misses the law by its discretisation error; a few degrees "
                                       "must fail"),
                      [](const node_check_context& c) {
                          return check_steering_law(c.sol, c.m, c.settings.thresholds.steering_law_deg);
                      }));
}

} // namespace ocpaudit
