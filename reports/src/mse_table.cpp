#include "ocpaudit/reports/mse_table.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

namespace ocpaudit {

namespace {

std::string failing_checks(const audit_document& doc)
{
    if (doc.error) return *doc.error;
    std::vector<std::string> named;
    for (const auto& c : doc.checks)
        if (c.status == check_status::fail || c.status == check_status::inconclusive)
            named.push_back(fmt::format("{}{}", c.name, c.status == check_status::inconclusive ? " (?)" : ""));
    return fmt::format("{}", fmt::join(named, ", "));
}

std::vector<std::string> units_of(const solution_summary& sol, std::size_t count)
{
    try {
        auto units = make_model(sol.model, sol.parameters)->capabilities().state_units;
        units.resize(count);
        return units;
    } catch (const std::exception&) {
        return std::vector<std::string>(count);
    }
}

std::string settings_text(const std::optional<settings_summary>& s)
{
    if (!s) return "";
    std::vector<std::string> integrators, thresholds;
    for (const auto& i : s->integrators)
        integrators.push_back(fmt::format("{} (rtol {}, atol {}, max step {}{})", i.kind, i.rel_tol, i.abs_tol, i.max_step,
                                          i.node_to_node ? "" : ", steps over nodes"));
    // NOTE: by name: a JSON report read back holds them in its object's (sorted) order, an audit in the registry's.
    auto sorted = s->thresholds;
    std::sort(sorted.begin(), sorted.end());
    for (const auto& [name, value] : sorted) thresholds.push_back(fmt::format("{} = {}", name, value));
    return fmt::format(
        "integrators {}; interpolant {}; compared {}; full matrix {}; samples {}; time budget {}; thresholds {}",
        fmt::join(integrators, ", "), s->interpolant, fmt::join(s->compared_interpolants, ", "),
        s->full_matrix ? "yes" : "no", s->samples_per_interval, time_budget_text(s->time_budget_seconds), fmt::join(thresholds, ", "));
}

} // namespace

bool mse_table::add(const audit_document& doc, std::string source)
{
    const auto& p = doc.provenance;
    for (auto& f : files) {
        const bool same = !p.input_sha256.empty() ? f.input_sha256 == p.input_sha256
                                                   : f.input_sha256.empty() && f.input_file == p.input_file;
        if (same) {
            f.duplicates.push_back(fmt::format("{} ({})", source, p.input_file));
            return false;
        }
    }
    mse_table_file f;
    f.input_file = p.input_file;
    f.input_sha256 = p.input_sha256;
    f.source = std::move(source);
    f.verdict = doc.verdict_name();
    f.failing = failing_checks(doc);
    f.settings = settings_text(doc.settings);
    if (doc.solution && !doc.error) {
        f.model = doc.solution->model;
        f.state_names = doc.state_names;
        f.propagations = doc.propagations;
        const auto units = units_of(*doc.solution, doc.state_names.size());
        for (std::size_t i = 0; i < doc.state_names.size(); ++i)
            if (std::find(state_names.begin(), state_names.end(), doc.state_names[i]) == state_names.end()) {
                state_names.push_back(doc.state_names[i]);
                state_units.push_back(units[i]);
            }
    }
    files.push_back(std::move(f));
    return true;
}

int mse_table::worst_status() const
{
    int worst = 0;
    for (const auto& f : files) worst = std::max(worst, f.verdict == "pass" ? 0 : f.verdict == "error" ? 2 : 1);
    return worst;
}

std::size_t mse_table::count(std::string_view verdict) const
{
    return static_cast<std::size_t>(std::count_if(files.begin(), files.end(), [&](const auto& f) { return f.verdict == verdict; }));
}

std::vector<std::string> mse_table::distinct_settings() const
{
    std::vector<std::string> out;
    for (const auto& f : files)
        if (!f.settings.empty() && std::find(out.begin(), out.end(), f.settings) == out.end()) out.push_back(f.settings);
    return out;
}

std::size_t mse_table::settings_number(const mse_table_file& file) const
{
    if (file.settings.empty()) return 0;
    const auto all = distinct_settings();
    return static_cast<std::size_t>(std::find(all.begin(), all.end(), file.settings) - all.begin()) + 1;
}

std::string exact_figure(double v)
{
    // NOTE: fmt's "{}" for a double is the shortest representation that parses
    // back to the same value (Dragonbox), so a reader recovers it bit for bit.
    return std::isfinite(v) ? fmt::format("{}", v) : std::string();
}

} // namespace ocpaudit
