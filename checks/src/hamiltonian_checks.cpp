#include "check_helpers.hpp"
#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/checks/checks.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace ocpaudit {

using namespace detail;

namespace {
constexpr const char* scale_unit = "relative to max(|F|, max |lambda.f|)";

/// H at every node of a phase from the file's states, controls and costates.
Eigen::VectorXd node_hamiltonians(const phase& ph, const model& m, double F)
{
    const Eigen::Index n = ph.nodes(), nx = ph.states.cols(), nu = ph.controls.cols();
    Eigen::VectorXd h(n);
    row_buffer x, u, l;
    for (Eigen::Index i = 0; i < n; ++i)
        h(i) = m.hamiltonian(x.of(ph.states, i, nx), u.of(ph.controls, i, nu), l.of(*ph.costates, i, nx), F);
    return h;
}

/// max(|F|, max |lambda . f|) from a phase's node Hamiltonians h = F + lambda . f.
double scale_of(const Eigen::VectorXd& h, double F)
{
    const double lf = (h.array() - F).abs().maxCoeff();
    return std::max({std::abs(F), lf, std::numeric_limits<double>::min()});
}
} // namespace

double hamiltonian_scale(const phase& ph, const model& m, double running_cost)
{
    return scale_of(node_hamiltonians(ph, m, running_cost), running_cost);
}

check_result check_hamiltonian_spread(const solution& sol, const model& m, double threshold)
{
    const char* name = "hamiltonian_spread";
    if (int p = phase_without_costates(sol); p >= 0)
        return skipped(name, threshold, scale_unit, fmt::format("phase {} has no costates", p));
    const double F = running_cost(sol.cost);
    extreme worst(true);
    std::string where;
    std::vector<std::pair<double, std::size_t>> over; // (spread, phase) over the threshold
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        const Eigen::VectorXd h = node_hamiltonians(ph, m, F);
        Eigen::Index lo = 0, hi = 0;
        const double spread = (h.maxCoeff(&hi) - h.minCoeff(&lo)) / scale_of(h, F);
        if (worst.take(spread, static_cast<int>(p), static_cast<int>(hi)))
            where = fmt::format("phase {}, max H {:.6g} at node {}, min H {:.6g} at node {}", p, h(hi), hi, h(lo), lo);
        if (judge_at_most(spread, threshold) == check_status::fail) over.emplace_back(spread, p);
    }
    // NOTE: the value is the worst phase's; with several phases, the detail names every
    // phase over the threshold (worst first), so that one phase's failure cannot hide
    // another's (seen on a reference cycler: 4.3e-6 on one phase hid 1.8e-6 on another).
    std::string detail;
    if (sol.phases.size() > 1 && !over.empty()) {
        std::stable_sort(over.begin(), over.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
        std::vector<std::string> items;
        for (const auto& [spread, p] : over) items.push_back(fmt::format("{} ({:.3e})", p, spread));
        detail = fmt::format("phases over the threshold, worst first: {}", fmt::join(items, ", "));
    }
    return {name, judge_at_most(worst.value, threshold), worst.value, threshold, scale_unit, where, detail};
}

check_result check_hamiltonian_zero(const solution& sol, const model& m, double threshold,
                                    bool time_dependent_events)
{
    const char* name = "hamiltonian_zero";
    if (sol.cost != cost_kind::minimum_time)
        return skipped(name, threshold, scale_unit, "applies to minimum time (free final time, F = 1) only");
    if (time_dependent_events)
        return skipped(name, threshold, scale_unit,
                       "the event constraints depend on the times (e.g. phasing with a planet): transversality "
                       "gives H(tf) = -nu . de/dtf, not 0");
    if (int p = phase_without_costates(sol); p >= 0)
        return skipped(name, threshold, scale_unit, fmt::format("phase {} has no costates", p));
    const double F = running_cost(sol.cost);
    extreme worst(true);
    double h_at = nan;
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const auto& ph = sol.phases[p];
        const Eigen::VectorXd h = node_hamiltonians(ph, m, F);
        const double scale = scale_of(h, F);
        for (Eigen::Index i = 0; i < h.size(); ++i) {
            if (worst.take(std::abs(h(i)) / scale, static_cast<int>(p), static_cast<int>(i))) h_at = h(i);
        }
    }
    return {name, judge_at_most(worst.value, threshold), worst.value, threshold, scale_unit,
            fmt::format("phase {}, node {} (H = {:.6g})", worst.phase, worst.node, h_at),
            "free final time with F = 1 requires H = 0 along the extremal"};
}

check_result check_hamiltonian_file(const solution& sol, const model& m, double threshold)
{
    const char* name = "hamiltonian_file";
    if (int p = phase_without_costates(sol); p >= 0)
        return skipped(name, threshold, scale_unit, fmt::format("phase {} has no costates", p));
    for (std::size_t p = 0; p < sol.phases.size(); ++p)
        if (!sol.phases[p].hamiltonian)
            return skipped(name, threshold, scale_unit, fmt::format("phase {} has no 'hamiltonian' dataset", p));
    const double F = running_cost(sol.cost);
    // NOTE: the format allows a producer to report lambda . f alone (H - F);
    // the convention closer to the file's values over all phases is the one judged.
    std::vector<Eigen::VectorXd> hs;
    std::vector<double> scales;
    double err_full = 0.0, err_lf = 0.0;
    for (const auto& ph : sol.phases) {
        hs.push_back(node_hamiltonians(ph, m, F));
        scales.push_back(scale_of(hs.back(), F));
        err_full = std::max(err_full, (*ph.hamiltonian - hs.back()).cwiseAbs().maxCoeff() / scales.back());
        err_lf = std::max(err_lf, (ph.hamiltonian->array() - (hs.back().array() - F)).abs().maxCoeff() / scales.back());
    }
    const bool lf = F != 0.0 && err_lf < err_full;
    const double offset = lf ? F : 0.0;
    extreme worst(true);
    for (std::size_t p = 0; p < sol.phases.size(); ++p) {
        const Eigen::VectorXd& file = *sol.phases[p].hamiltonian;
        for (Eigen::Index i = 0; i < file.size(); ++i)
            worst.take(std::abs(file(i) - (hs[p](i) - offset)) / scales[p], static_cast<int>(p), static_cast<int>(i));
    }
    return {name, judge_at_most(worst.value, threshold), worst.value, threshold, scale_unit,
            fmt::format("phase {}, node {}", worst.phase, worst.node),
            lf ? "the file reports lambda . f (H - F); compared as such" : "the file reports H = F + lambda . f"};
}

/// The registry entry (check_registry.cpp: CHECK(hamiltonian_spread)).
check_definition hamiltonian_spread_check()
{
    return reading_costates(node_check("hamiltonian_spread", h_scale,
                      "(max H - min H) / scale at the nodes, per phase, from the file's costates",
                      member_threshold("hamiltonian_spread", &audit_thresholds::hamiltonian_spread, "relative",
                                       "relative (a Mayer problem's costates have any scale); the reference "
                                       "extremals give 1e-12"),
                      [](const node_check_context& c) {
                          return check_hamiltonian_spread(c.sol, c.m, c.settings.thresholds.hamiltonian_spread);
                      }));
}

/// The registry entry (check_registry.cpp: CHECK(hamiltonian_zero)).
check_definition hamiltonian_zero_check()
{
    return reading_costates(node_check("hamiltonian_zero", h_scale, "max |H| / scale; minimum time only (free final time, F = 1)",
                      member_threshold("hamiltonian_zero", &audit_thresholds::hamiltonian_zero, "relative",
                                       "H = 0 along a free-final-time extremal"),
                      [](const node_check_context& c) {
                          return check_hamiltonian_zero(c.sol, c.m, c.settings.thresholds.hamiltonian_zero,
                                                        c.settings.time_dependent_events);
                      }));
}

/// The registry entry (check_registry.cpp: CHECK(hamiltonian_file)).
check_definition hamiltonian_file_check()
{
    return reading_costates(node_check("hamiltonian_file", h_scale, "max |H_file - H| / scale, where the file has hamiltonian",
                      member_threshold("hamiltonian_file", &audit_thresholds::hamiltonian_file, "relative",
                                       "the file's own H should be ours to rounding"),
                      [](const node_check_context& c) {
                          // NOTE: the producer's H belongs to its own costates; reconstructed
                          // ones have the scale of their rule (unit norm for a Mayer cost) and
                          // at H = 0 were fitted to it, so there is nothing to compare.
                          for (std::size_t p = 0; p < c.reconstructions.size(); ++p)
                              if (c.reconstructions[p] && c.reconstructions[p]->success)
                                  return skipped("hamiltonian_file", c.settings.thresholds.hamiltonian_file, h_scale,
                                                 fmt::format("phase {}: the costates are reconstructed, not the "
                                                             "producer's whose H the file holds",
                                                             p));
                          return check_hamiltonian_file(c.sol, c.m, c.settings.thresholds.hamiltonian_file);
                      }));
}

} // namespace ocpaudit
