#pragma once
/// @file
/// The report of one audit as plain data: everything the text and JSON reports
/// print, built once by audit() (or error_document() for a run stopped by bad
/// input) and owning all of it (strings, numbers, vectors; no pointer into the
/// solution, the settings or the mission audit). Renderers (reports/renderers.hpp)
/// turn it into text, JSON, and whatever format comes next. Non-finite numbers
/// stay NaN or infinite here; each renderer decides how to print them.

#include "ocpaudit/audit/plot_data.hpp"
#include "ocpaudit/checks/check_result.hpp"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ocpaudit {

struct audit_settings;

/// Where the report comes from; filled by the caller (the app knows the file).
struct report_provenance {
    std::string ocpaudit_version;
    std::string input_file;
    std::string input_sha256; ///< hex; empty when the file was not read
    std::string case_file;    ///< empty without a case
};

struct integrator_entry {
    std::string kind;
    double rel_tol = 0.0;
    double abs_tol = 0.0;
    double max_step = 0.0;
    bool node_to_node = true;
};

/// What ran: every integrator with its tolerances, the interpolants, every threshold.
struct settings_summary {
    std::vector<integrator_entry> integrators;
    std::string interpolant; ///< the requested one, "auto" when chosen from the file
    std::vector<std::string> compared_interpolants;
    bool full_matrix = false;
    int samples_per_interval = 0;
    /// The audit's wall-clock budget, s (`--time-budget`; 0: none). NaN when
    /// not known: a report written before the budget was recorded.
    double time_budget_seconds = 0.0;
    /// Every registered threshold (threshold_names() order) with its value.
    std::vector<std::pair<std::string, double>> thresholds;
};

struct phase_entry {
    std::string name;
    long nodes = 0;
    double t0 = 0.0;
    double tf = 0.0;
    bool costates = false; ///< the file has costates
    bool hamiltonian = false;
    std::string costates_source = "none"; ///< what the checks read: "file", "reconstructed" or "none"
    /// Which polynomials the audit builds through the nodes (core/node_sets.hpp
    /// phase_representation::describe()): one over the phase, one per interval of
    /// a declared or detected mesh, or local cubics for nodes that are no known set.
    std::string representation;
};

struct solution_summary {
    std::string model;
    std::string cost;
    std::string producer;
    std::map<std::string, double> parameters;
    std::vector<phase_entry> phases;
    /// "file" (every phase's from the file), "reconstructed" (some phase's by
    /// --reconstruct-costates), "none" (some phase has none).
    std::string costates = "none";
    /// The file's free scalars (/static_parameters), by name.
    std::map<std::string, double> static_parameters;
};

/// One re-propagation of one phase (run_audit's propagation_record, less the states).
struct propagation_entry {
    int phase = 0;
    std::string integrator;
    std::string interpolant;
    bool success = false;
    std::string message;
    long steps = 0;
    long rhs_calls = 0;
    std::vector<double> mean_square_error; ///< per state (audit_document::state_names)
    std::vector<double> max_error;         ///< per state
    std::vector<int> max_error_node;       ///< per state
};

/// One thesis Table 5 row.
struct encounter_entry {
    std::size_t knot = 0;
    std::string body;
    double vinf_km_s = 0.0;
    double vinf_minus_km_s = 0.0;
    double vinf_plus_km_s = 0.0;
    double periapsis_body_radii = 0.0;
    double turn_angle_deg = 0.0;
    double time_to_body_months = 0.0;
    std::string detail;
};

/// The chained propagation's miss at one encounter.
struct miss_entry {
    std::size_t knot = 0;
    std::string body;
    bool success = false;
    std::string message;
    double knot_time = 0.0;
    double distance_du = 0.0;
    double distance_km = 0.0;
    std::optional<double> distance_body_radii;
    double closest_approach_time = 0.0;
    double closest_approach_km = 0.0;
    std::optional<double> closest_approach_body_radii;
};

/// How the chained propagation crossed one knot.
struct chain_knot_entry {
    std::string kind;
    std::string body;
    std::string rule;
    bool applied = false;
    std::vector<double> jump_error;
    double turn_angle = 0.0;
    double time_gap = 0.0;
};

/// One chained propagation of the whole mission (one jump mode).
struct chain_entry {
    std::string mode;
    bool applicable = true;
    bool success = false;
    std::string message;
    double final_error = 0.0;
    std::vector<miss_entry> misses;
    std::vector<chain_knot_entry> knots;
    long steps = 0;
    long rhs_calls = 0;
};

/// One thesis Table 6 row.
struct cyclic_entry {
    std::string name;
    std::string unit;
    double initial = 0.0;
    double final_solution = 0.0;
    double final_propagated = 0.0;
    double error = 0.0;
    double percent = 0.0;
};

/// The final miss of the chained propagation split over phases and knots.
struct attribution_entry {
    bool success = false;
    std::string message;
    std::vector<double> actual;
    std::vector<double> predicted;
    std::vector<std::vector<double>> phase_contributions;
    std::vector<std::vector<double>> knot_contributions;
};

/// The multi-phase part: present when the mission audit ran.
struct mission_section {
    std::vector<encounter_entry> encounters;
    std::vector<chain_entry> chained;
    std::vector<cyclic_entry> cyclic;
    std::optional<attribution_entry> attribution;
};

struct audit_document {
    report_provenance provenance;
    std::optional<settings_summary> settings; ///< absent when the run stopped before the settings were made
    std::optional<solution_summary> solution; ///< absent on an error
    std::string interpolant;                  ///< the primary one used
    std::vector<std::string> state_names;
    /// The node checks, then the mission's, then the case's, in that order.
    std::vector<check_result> checks;
    std::vector<propagation_entry> propagations;
    std::optional<mission_section> mission;
    /// The time series of the plots (plot_data.hpp): present only when the audit
    /// ran with audit_settings::collect_plot_data (a renderer that draws asked).
    std::optional<plot_section> plots;
    /// overall_verdict(checks), set once by audit().
    check_status verdict = check_status::pass;
    /// The input error that stopped the run; set: the verdict printed is "error".
    std::optional<std::string> error;

    /// "pass", "fail", "inconclusive" or "error".
    [[nodiscard]] std::string verdict_name() const;
    /// The check named @p name, or nullptr.
    [[nodiscard]] const check_result* find_check(const std::string& name) const;
};

/// What @p settings ran with, as data.
[[nodiscard]] settings_summary summarize(const audit_settings& settings);
/// settings_summary::time_budget_seconds for reports: "300 s", "none" (0) or
/// "not recorded" (NaN: a report written before the budget was recorded).
[[nodiscard]] std::string time_budget_text(double seconds);

/// The report of a run stopped by bad input (@p message): verdict "error", no checks.
[[nodiscard]] audit_document error_document(std::string message, report_provenance provenance,
                                            std::optional<settings_summary> settings);

} // namespace ocpaudit
