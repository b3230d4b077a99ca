#pragma once
// The cells of the mse_table as the csv, markdown and html formats lay them out
// (internal to ocpaudit_reports): one row per file x propagation, or one row for a
// file without propagations (an error), the numbers as exact_figure prints them.

#include "ocpaudit/reports/mse_table.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <string>
#include <vector>

namespace ocpaudit::detail {

/// The columns of one file's rows, before the per-state ones.
inline std::vector<std::string> row_head_columns()
{
    return {"file", "verdict", "phase", "integrator", "interpolant", "success", "steps", "rhs calls"};
}

/// "MSE r (DU^2)" ... then "max r (DU)" ...: every state of the table, canonical units.
inline std::vector<std::string> state_columns(const mse_table& t)
{
    std::vector<std::string> out;
    for (std::size_t i = 0; i < t.state_names.size(); ++i)
        out.push_back(fmt::format("MSE {} ({}^2)", t.state_names[i], t.state_units[i].empty() ? "-" : t.state_units[i]));
    for (std::size_t i = 0; i < t.state_names.size(); ++i)
        out.push_back(fmt::format("max {} ({})", t.state_names[i], t.state_units[i].empty() ? "-" : t.state_units[i]));
    return out;
}

/// The rows of file @p f: head columns then state columns (empty where the file
/// lacks the state or the figure is not finite).
inline std::vector<std::vector<std::string>> file_rows(const mse_table& t, const mse_table_file& f)
{
    std::vector<std::vector<std::string>> rows;
    const std::size_t states = t.state_names.size();
    if (f.propagations.empty()) {
        std::vector<std::string> row{f.input_file, f.verdict, "", "", "", "", "", ""};
        row.resize(row.size() + 2 * states);
        rows.push_back(std::move(row));
        return rows;
    }
    for (const auto& r : f.propagations) {
        std::vector<std::string> row{f.input_file,   f.verdict,
                                     fmt::format("{}", r.phase), r.integrator,
                                     r.interpolant,  r.success ? "yes" : "failed: " + r.message,
                                     fmt::format("{}", r.steps), fmt::format("{}", r.rhs_calls)};
        std::vector<std::string> mse(states), max(states);
        for (std::size_t j = 0; j < f.state_names.size(); ++j) {
            const auto at = static_cast<std::size_t>(
                std::find(t.state_names.begin(), t.state_names.end(), f.state_names[j]) - t.state_names.begin());
            if (at >= states) continue;
            if (j < r.mean_square_error.size()) mse[at] = exact_figure(r.mean_square_error[j]);
            if (j < r.max_error.size()) max[at] = exact_figure(r.max_error[j]);
        }
        row.insert(row.end(), mse.begin(), mse.end());
        row.insert(row.end(), max.begin(), max.end());
        rows.push_back(std::move(row));
    }
    return rows;
}

/// "the units: r in DU, theta in rad, ..." for a header line.
inline std::string units_sentence(const mse_table& t)
{
    std::vector<std::string> parts;
    for (std::size_t i = 0; i < t.state_names.size(); ++i)
        parts.push_back(fmt::format("{} in {}", t.state_names[i], t.state_units[i].empty() ? "-" : t.state_units[i]));
    return fmt::format("{}", fmt::join(parts, ", "));
}

} // namespace ocpaudit::detail
