#pragma once
/// @file
/// Number-by-number comparison of two solutions (times, states, controls,
/// costates, hamiltonian) for the reproduction tests of the committed references.

#include "ocpaudit/core/solution.hpp"

#include <string>
#include <vector>

namespace ocpaudit::case_tools {

/// The largest absolute difference in one dataset of one phase.
struct dataset_difference {
    std::string dataset;       ///< e.g. "/phases/0/states"
    bool same_shape = true;    ///< false: missing on one side or another shape
    double max_abs = 0.0;
    long row = -1, column = -1; ///< where max_abs occurs
};

struct solution_difference {
    bool same_layout = true;   ///< same model, cost, parameters names, phase count
    std::string layout_note;   ///< what differs when !same_layout
    std::vector<dataset_difference> datasets;
    [[nodiscard]] double max_abs() const;
    /// same layout, every shape equal, every difference <= @p tolerance (NaN never passes).
    [[nodiscard]] bool within(double tolerance) const;
};

[[nodiscard]] solution_difference compare_solutions(const solution& reference, const solution& candidate);

} // namespace ocpaudit::case_tools
