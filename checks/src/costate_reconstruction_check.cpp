#include "check_helpers.hpp"
#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/checks/costate_reconstruction.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <string>
#include <vector>

namespace ocpaudit {

using namespace detail;

namespace {
constexpr const char* name = "costate_reconstruction";
constexpr const char* unit = "max |dH/du| relative to its terms, or |H| relative to max(|F|, |lambda.f|)";
} // namespace

check_result check_costate_reconstruction(const std::vector<std::optional<phase_costate_reconstruction>>& phases,
                                          bool asked, double threshold, double uncertainty_threshold)
{
    if (!asked) return skipped(name, threshold, unit, "not asked (--reconstruct-costates)");
    bool any = false;
    for (const auto& p : phases) any = any || p.has_value();
    if (!any) return skipped(name, threshold, unit, "every phase has the file's costates");
    extreme worst(true);
    std::string worst_condition;
    std::vector<std::string> items, ill_posed, failed;
    for (std::size_t p = 0; p < phases.size(); ++p) {
        if (!phases[p]) continue;
        const auto& r = *phases[p];
        if (!r.success) {
            failed.push_back(fmt::format("phase {}: {}", p, r.message));
            continue;
        }
        // NOTE: the figure is the larger of the two fitted conditions' residuals,
        // dH/du = 0 and (minimum time) H = 0: how far the file is from any extremal.
        // A phase with every control on a bound has no stationarity to judge.
        if (r.interior_nodes > 0 && worst.take(r.stationarity_residual, static_cast<int>(p), r.stationarity_node))
            worst_condition = "dH/du";
        if (r.scale_rule == costate_scale_rule::hamiltonian_zero
            && worst.take(r.hamiltonian_residual, static_cast<int>(p), r.hamiltonian_node))
            worst_condition = "H";
        std::string item = fmt::format("phase {}: {}; {} interior nodes, {} + {} equations; residual {:.3e}", p,
                                       to_string(r.scale_rule), r.interior_nodes, r.stationarity_rows,
                                       r.hamiltonian_rows, r.stationarity_residual);
        if (r.scale_rule == costate_scale_rule::hamiltonian_zero)
            item += fmt::format(", H residual {:.3e}", r.hamiltonian_residual);
        else
            item += fmt::format(", minimum-principle gap {:.3e} (other sign {:.3e})", r.minimum_principle_gap,
                                r.other_sign_gap);
        item += fmt::format(", determinacy {:.3e}, uncertainty {:.3e}", r.determinacy, r.uncertainty);
        items.push_back(std::move(item));
        // NOTE: the equations leave lambda0 (nearly) free, or its sign: any answer
        // would be one of many, so it is not judged confidently.
        if (!well_posed(r, uncertainty_threshold))
            ill_posed.push_back(r.uncertainty <= uncertainty_threshold
                                    ? fmt::format("{} (the minimum principle fixes no sign)", p)
                                    : fmt::format("{} (uncertainty {:.3e})", p, r.uncertainty));
    }
    std::string detail = fmt::format("{}", fmt::join(items, "; "));
    check_status status = check_status::pass;
    if (worst.found()) status = judge_at_most(worst.value, threshold);
    // NOTE: a residual over the threshold fails even when lambda0 is not fixed:
    // the least-squares minimum over every lambda0 is still not an extremal.
    if (status == check_status::pass && (!ill_posed.empty() || !failed.empty())) status = check_status::inconclusive;
    if (!ill_posed.empty())
        detail += fmt::format("; ill-posed (uncertainty over {:g}): phase {}", uncertainty_threshold,
                              fmt::join(ill_posed, ", "));
    if (!failed.empty()) detail += fmt::format("; not reconstructed: {}", fmt::join(failed, "; "));
    if (!worst.found())
        return {name, check_status::inconclusive, nan, threshold, unit, "", detail};
    return {name, status, worst.value, threshold, unit,
            fmt::format("phase {}, node {} ({})", worst.phase, worst.node, worst_condition), detail};
}

/// The registry entry (check_registry.cpp: CHECK(costate_reconstruction)).
check_definition costate_reconstruction_check()
{
    return node_check(
        name, unit,
        "with --reconstruct-costates: dH/du = 0 (and H = 0 for minimum time) left unmet by the costates fitted to a "
        "primal-only file",
        {name, 1e-2, "relative",
         "a control off the steering law by d rad leaves a residual ~ d: 1e-2 is the steering law's 0.5 deg; the "
         "exact extremals give 6e-15 to 4e-12, a smooth 0.05 rad bump 3.8e-2 to 7.5e-2",
         nullptr},
        [](const node_check_context& c) {
            return check_costate_reconstruction(c.reconstructions, c.settings.reconstruct_costates,
                                                c.threshold("costate_reconstruction"),
                                                c.threshold("costate_uncertainty"));
        },
        {{"costate_uncertainty", 1e-1, "relative",
          "lambda0 known to about max(residual, rtol) / determinacy; past 10 % the costates are a guess: "
          "inconclusive; the committed files give 1.3e-10 to 1.3e-2 where their costates pass the steering law",
          nullptr}});
}

} // namespace ocpaudit
