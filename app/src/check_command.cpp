#include "check_command.hpp"

#include "ocpaudit/cases/check_event_constraints.hpp"
#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/checks/audit.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/importers/solution_reader.hpp"
#include "ocpaudit/mission/mission_audit.hpp"
#include "ocpaudit/reports/json_report.hpp"
#include "ocpaudit/reports/text_report.hpp"
#include "ocpaudit/version.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fstream>
#include <map>
#include <optional>
#include <iostream>

namespace ocpaudit::app {

namespace {

std::vector<std::string> names_of_integrators()
{
    std::vector<std::string> n;
    for (auto k : all_integrator_kinds()) n.emplace_back(to_string(k));
    return n;
}
std::vector<std::string> names_of_interpolants()
{
    std::vector<std::string> n;
    for (auto k : all_interpolant_kinds()) n.emplace_back(to_string(k));
    return n;
}

std::string threshold_help()
{
    const audit_thresholds defaults;
    std::string text = "Sets a check threshold, NAME=VALUE, repeatable. Names and defaults:";
    for (const auto& name : threshold_names()) text += fmt::format(" {}={:g}", name, get_threshold(defaults, name));
    return text + ". See README.md, 'Checks and thresholds'.";
}

/// @param case_thresholds the case file's, applied before the command line's.
audit_settings make_settings(const check_options& o, const std::map<std::string, double>& case_thresholds)
{
    audit_settings s = default_audit_settings();
    for (const auto& [name, value] : case_thresholds) set_threshold(s.thresholds, name, value);
    if (!o.integrators.empty()) {
        s.integrators.clear();
        for (const auto& name : o.integrators) {
            const auto kind = integrator_kind_from_string(name);
            if (!kind)
                throw_input_error(fmt::format("--integrators '{}'", name), "an unknown integrator",
                                  fmt::format("one of {}", names_of_integrators()));
            s.integrators.push_back({.kind = *kind});
        }
    }
    for (auto& i : s.integrators) {
        i.rel_tol = o.rel_tol;
        i.abs_tol = o.abs_tol;
        i.max_step = o.max_step;
        i.node_to_node = !o.step_over_nodes;
    }
    auto interpolant = [](const std::string& option, const std::string& name) {
        const auto kind = interpolant_kind_from_string(name);
        if (!kind)
            throw_input_error(fmt::format("{} '{}'", option, name), "an unknown interpolant",
                              fmt::format("one of {}", names_of_interpolants()));
        return *kind;
    };
    if (o.interpolant != "auto") s.interpolant = interpolant("--interpolant", o.interpolant);
    if (!o.compared_interpolants.empty()) {
        s.compared_interpolants.clear();
        for (const auto& name : o.compared_interpolants)
            s.compared_interpolants.push_back(interpolant("--compare", name));
    }
    s.full_matrix = o.full_matrix;
    s.samples_per_interval = o.samples_per_interval;
    for (const auto& item : o.thresholds) {
        const auto eq = item.find('=');
        if (eq == std::string::npos)
            throw_input_error(fmt::format("--threshold '{}'", item), "no '='", "NAME=VALUE");
        const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
        double v = 0.0;
        try {
            std::size_t used = 0;
            v = std::stod(value, &used);
            if (used != value.size()) throw std::invalid_argument("trailing characters");
        } catch (const std::exception&) {
            throw_input_error(fmt::format("--threshold '{}'", item), fmt::format("value '{}'", value), "a number");
        }
        set_threshold(s.thresholds, name, v);
    }
    return s;
}

void write_file(const std::string& path, const std::string& text)
{
    std::ofstream out(path);
    out << text;
    if (!out) throw_input_error(fmt::format("--json {}", path), "a file that cannot be written", "a writable path");
}

} // namespace

CLI::App* add_check_command(CLI::App& app, check_options& o)
{
    CLI::App* c = app.add_subcommand("check", "Audit one solution file (format version 1, docs/solution-format.md).");
    c->add_option("FILE", o.file, "Solution file (HDF5).")->required();
    c->add_option("--json", o.json_out, "Also write the machine-readable report to this file.");
    c->add_option("--case", o.case_file,
                  "Case file (JSON, cases/README.md): adds its event constraints, checked on the solution's "
                  "first and last nodes and on the propagated final state, and a check that the file's model "
                  "and parameters are the case's; its thresholds replace the defaults (--threshold still wins).");
    c->add_option("--interpolant", o.interpolant,
                  fmt::format("Control reconstruction used for the verdict: auto (steering when the file has "
                              "costates, else lagrange) or one of {}.",
                              names_of_interpolants()))
        ->capture_default_str();
    c->add_option("--integrators", o.integrators,
                  fmt::format("Comma-separated integrators, the first being the reference (default: all, "
                              "odeint-rkf78 first). Known: {}.",
                              names_of_integrators()))
        ->delimiter(',');
    c->add_option("--compare", o.compared_interpolants,
                  "Comma-separated interpolants tabulated with the reference integrator (default: all).")
        ->delimiter(',');
    c->add_flag("--full-matrix", o.full_matrix, "Propagate every interpolant with every integrator.");
    c->add_option("--rtol", o.rel_tol, "Relative tolerance of every integrator.")->capture_default_str()->check(CLI::PositiveNumber);
    c->add_option("--atol", o.abs_tol, "Absolute tolerance of every integrator.")->capture_default_str()->check(CLI::PositiveNumber);
    c->add_option("--max-step", o.max_step, "Largest step, TU (0: no limit).")->capture_default_str()->check(CLI::NonNegativeNumber);
    c->add_flag("--step-over-nodes", o.step_over_nodes,
                "Let the integrators step past node times and interpolate (default: stop at every node).");
    c->add_option("--samples", o.samples_per_interval, "Points checked inside each node interval for control bounds.")
        ->capture_default_str()
        ->check(CLI::Range(0, 10000));
    c->add_option("--threshold", o.thresholds, threshold_help());
    c->add_option("--read-timeout", o.read_timeout,
                  "Seconds the sandboxed HDF5 reader may take before the file is refused.")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    c->add_option("--max-nodes", o.max_nodes,
                  "Largest number of nodes per phase; a larger file is refused as an input error (the audit's "
                  "global interpolants cost O(N) per evaluation and O(N^2) to build).")
        ->capture_default_str()
        ->check(CLI::Range(2L, 1'000'000L));
    return c;
}

int run_check(const check_options& o)
{
    report_context ctx;
    ctx.version = version;
    ctx.input_file = o.file;
    ctx.case_file = o.case_file;
    // NOTE: outside the try block, so the error report of the catch below can
    // still print the settings (a local of the try block is gone by then).
    audit_settings settings;
    try {
        std::optional<case_definition> the_case;
        if (!o.case_file.empty()) the_case = load_case(o.case_file);
        settings = make_settings(o, the_case ? the_case->thresholds : std::map<std::string, double>{});
        if (the_case) settings.time_dependent_events = the_case->program->depends_on_time();
        ctx.settings = &settings;
        ctx.input_sha256 = sha256_file(o.file);
        read_limits limits;
        limits.timeout_seconds = o.read_timeout;
        limits.max_nodes = o.max_nodes;
        const solution sol = read_solution(o.file, limits);
        ctx.sol = &sol;
        const auto m = make_model(sol.model, sol.parameters);
        audit_report report = run_audit(sol, *m, settings);
        // Knots, swingbys and the chained propagation: for every multi-phase
        // solution, and for a case that declares mission limits (e.g. launch).
        std::optional<mission_audit> mission;
        if (sol.phases.size() > 1 || (the_case && the_case->has_mission_section)) {
            mission = run_mission_audit(sol, *m, settings.integrators.front(), report.interpolant,
                                        the_case ? the_case->mission : default_mission_settings());
            for (const auto& c : mission->checks) report.checks.push_back(c);
            report.verdict = overall_verdict(report.checks);
            ctx.mission = &*mission;
        }
        if (the_case) {
            // NOTE: the propagated final state of a multi-phase solution is the
            // chained one (one initial state through every knot, the file's jumps):
            // the restart mode's last phase starts from its own first node.
            Eigen::VectorXd final_state = report.propagated_final_state();
            if (mission && !mission->chained.empty() && mission->chained.front().result.success) {
                const Eigen::MatrixXd& last = mission->chained.front().result.phases.back().states;
                final_state = last.row(last.rows() - 1).transpose();
            }
            for (auto& c : check_case(*the_case, sol, final_state)) report.checks.push_back(std::move(c));
            report.verdict = overall_verdict(report.checks);
        }
        write_text_report(std::cout, report, ctx);
        if (!o.json_out.empty()) write_file(o.json_out, json_report(report, ctx));
        return report.verdict == check_status::pass ? 0 : 1;
    } catch (const input_error& e) {
        std::cerr << "ocpaudit: input error: " << e.what() << '\n';
        ctx.sol = nullptr;
        ctx.mission = nullptr;
        if (!o.json_out.empty()) {
            try {
                write_file(o.json_out, json_error_report(e.what(), ctx));
            } catch (const std::exception& w) {
                std::cerr << "ocpaudit: " << w.what() << '\n';
            }
        }
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "ocpaudit: error: " << e.what() << '\n';
        return 2;
    }
}

} // namespace ocpaudit::app
