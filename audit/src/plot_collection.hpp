#pragma once
// The plot-data section of the audit document (internal to ocpaudit_audit).

#include "ocpaudit/audit/plot_data.hpp"
#include "ocpaudit/checks/audit.hpp"
#include "ocpaudit/core/body.hpp"
#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"

namespace ocpaudit::detail {

/// The plot data of @p checked (the solution the checks read: with the
/// reconstructed costates, if any) from what @p report computed: every
/// propagation of @p reference (the reference integrator) is flown again with
/// its interpolant and sampled (plot_samples_per_phase), the node series come
/// from the model at the nodes, d2H/du2 through second_order_at_node; with
/// geometry, the orbit of each of @p bodies (plot_orbit_samples positions).
[[nodiscard]] plot_section collect_plot_data(const solution& checked, const model& m, const audit_report& report,
                                             const integrator_settings& reference, const std::vector<body>& bodies);

} // namespace ocpaudit::detail
