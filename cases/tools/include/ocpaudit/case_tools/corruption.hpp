#pragma once
/// @file
/// Deliberate defects applied to a correct solution, to check that the audit
/// catches them. The list is data: one table, each entry a name, what it does,
/// and the function that does it. Only the named data change; in particular the
/// file's own hamiltonian dataset is left as the producer wrote it.

#include "ocpaudit/core/solution.hpp"

#include <string_view>
#include <vector>

namespace ocpaudit::case_tools {

struct corruption {
    std::string_view name;        ///< command-line name, e.g. "control-5deg"
    std::string_view description;
    /// @throws input_error when @p sol lacks what the corruption changes.
    void (*apply)(solution& sol);
};

/// Every corruption, in a fixed order.
[[nodiscard]] const std::vector<corruption>& corruptions();
/// @throws input_error naming @p name and the known names.
[[nodiscard]] const corruption& find_corruption(std::string_view name);

/// The interior node "about a quarter of the way in" that the single-node
/// corruptions change: of nodes 1 .. N - 2, the one whose time is nearest
/// t0 + (tf - t0) / 4 (by time, since LGL nodes crowd the ends). Needs N >= 3.
[[nodiscard]] Eigen::Index quarter_node(const phase& ph);

} // namespace ocpaudit::case_tools
