#include "check_command.hpp"
#include "output_file.hpp"

#include "batch_run.hpp"

#include "ocpaudit/audit/audit.hpp"
#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/importers/solution_reader.hpp"
#include "ocpaudit/reports/renderers.hpp"
#include "ocpaudit/reports/sha256.hpp"
#include "ocpaudit/version.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iostream>
#include <optional>
#include <utility>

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
    std::string text = "Sets a check threshold, NAME=VALUE, repeatable. Names and defaults:";
    for (const auto& t : registered_thresholds()) text += fmt::format(" {}={:g}", t.name, t.default_value);
    return text + ". See README.md, 'Checks and thresholds'.";
}

std::string report_help()
{
    std::string text = "Also writes the report in FORMAT to PATH, FORMAT=PATH, repeatable (--json PATH is json=PATH, "
                       "--html PATH html=PATH, --junit PATH junit=PATH). "
                       "Formats:";
    for (const auto& r : registered_renderers()) text += fmt::format(" {} ({});", r.format, r.description);
    text.back() = '.';
    return text;
}

} // namespace

audit_settings make_settings(const check_options& o, audit_settings base)
{
    audit_settings s = std::move(base);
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
    s.reconstruct_costates = o.reconstruct_costates;
    s.samples_per_interval = o.samples_per_interval;
    s.time_budget_seconds = o.time_budget;
    for (const auto& item : o.thresholds) {
        const auto eq = item.find('=');
        if (eq == std::string::npos)
            throw_input_error(fmt::format("--threshold '{}'", item), "no '='", "NAME=VALUE");
        set_threshold(s.thresholds, item.substr(0, eq),
                      option_number(fmt::format("--threshold '{}'", item), item.substr(eq + 1)));
    }
    return s;
}

namespace {

void write_file(const std::string& option, const std::string& path, const std::string& text)
{
    write_output(option, path, text);
}

/// A report file to write: the option that asked for it, its format and path.
struct report_output {
    std::string option;
    std::string format;
    std::string path;
};

/// --json, --html, --junit and every --report FORMAT=PATH. @p strict: a malformed item or an
/// unknown format throws input_error; otherwise it is left out (the error path).
std::vector<report_output> report_outputs(const check_options& o, bool strict)
{
    std::vector<report_output> out;
    if (!o.json_out.empty()) out.push_back({"--json", "json", o.json_out});
    if (!o.html_out.empty()) out.push_back({"--html", "html", o.html_out});
    if (!o.junit_out.empty()) out.push_back({"--junit", "junit", o.junit_out});
    for (const auto& item : o.reports) {
        const auto eq = item.find('=');
        const std::string option = fmt::format("--report '{}'", item);
        if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
            if (strict) throw_input_error(option, "no FORMAT=PATH", "FORMAT=PATH, e.g. json=report.json");
            continue;
        }
        const std::string format = item.substr(0, eq);
        bool known = false;
        for (const auto& r : registered_renderers()) known = known || r.format == format;
        if (!known && !strict) continue;
        (void)find_renderer(format); // NOTE: throws input_error naming the known formats
        out.push_back({"--report", format, item.substr(eq + 1)});
    }
    return out;
}

} // namespace

void add_audit_options(CLI::App& c, check_options& o)
{
    c.add_option("--case", o.case_file,
                 "Case file (JSON, cases/README.md): adds its event constraints, checked on the solution's "
                 "first and last nodes and on the propagated final state, and a check that the file's model "
                 "and parameters are the case's; its thresholds replace the defaults (--threshold still wins).");
    c.add_option("--interpolant", o.interpolant,
                 fmt::format("Control reconstruction used for the verdict: auto (steering when the file has "
                             "costates, else lagrange) or one of {}.",
                             names_of_interpolants()))
        ->capture_default_str();
    c.add_option("--integrators", o.integrators,
                 fmt::format("Comma-separated integrators, the first being the reference (default: all, "
                             "odeint-rkf78 first). Known: {}.",
                             names_of_integrators()))
        ->delimiter(',');
    c.add_option("--compare", o.compared_interpolants,
                 "Comma-separated interpolants tabulated with the reference integrator (default: all).")
        ->delimiter(',');
    c.add_flag("--full-matrix", o.full_matrix, "Propagate every interpolant with every integrator.");
    c.add_flag("--reconstruct-costates", o.reconstruct_costates,
               "For phases without costates: fit the costates of the nearest extremal (lambda' = -dH/dx along the "
               "file's trajectory, dH/du = 0 at the nodes with the controls off their bounds, H = 0 for minimum "
               "time; a Mayer cost: |lambda(t0)| = 1, the sign under which the controls minimise H), report the "
               "fit as costate_reconstruction and run the optimality checks on them. The verdict's interpolant "
               "stays lagrange unless --interpolant says otherwise.");
    c.add_option("--rtol", o.rel_tol, "Relative tolerance of every integrator.")->capture_default_str()->check(CLI::PositiveNumber);
    c.add_option("--atol", o.abs_tol, "Absolute tolerance of every integrator.")->capture_default_str()->check(CLI::PositiveNumber);
    c.add_option("--max-step", o.max_step, "Largest step, TU (0: no limit).")->capture_default_str()->check(CLI::NonNegativeNumber);
    c.add_flag("--step-over-nodes", o.step_over_nodes,
               "Let the integrators step past node times and interpolate (default: stop at every node).");
    c.add_option("--time-budget", o.time_budget,
                 "Seconds of wall clock for one file's audit (default 300); once spent, the propagations stop and the "
                 "audit is inconclusive (check time_budget). 0: no budget.")
        ->check(CLI::NonNegativeNumber);
    c.add_option("--samples", o.samples_per_interval, "Points checked inside each node interval for control bounds.")
        ->capture_default_str()
        ->check(CLI::Range(0, 10000));
    c.add_option("--threshold", o.thresholds, threshold_help());
    c.add_option("--read-timeout", o.read_timeout,
                 "Seconds the sandboxed reader (HDF5, matio, CSV) may take before the file is refused.")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    c.add_option("--max-nodes", o.max_nodes,
                 "Largest number of nodes per phase; a larger file is refused as an input error (the audit's "
                 "global interpolants cost O(N) per evaluation and O(N^2) to build).")
        ->capture_default_str()
        ->check(CLI::Range(2L, 1'000'000L));
    add_problem_options(c, o.problem);
}

CLI::App* add_check_command(CLI::App& app, check_options& o)
{
    CLI::App* c = app.add_subcommand(
        "check", "Audit a solution file (format version 1, docs/solution-format.md), or a batch of them.");
    c->add_option("FILE", o.files,
                  "Solution file: HDF5 format version 1, a MAT-file of GPOPS-II or DIDO, or CSV (recognised by its "
                  "signature, not its name; MAT and CSV take the model, parameters and cost from --case or "
                  "--model/--parameter/--cost). Several files, or a directory (its .h5, .hdf5, .mat and .csv files, "
                  "recursively, in name order), audit a batch: a summary table on stdout, --jsonl for the reports.");
    c->add_option("--files-from", o.files_from, "A batch: the files listed in LIST, one per line ('-': stdin).");
    c->add_option("--jsonl", o.jsonl_out,
                  "A batch's reports as JSON Lines, one line per file in the order given (each line the --json "
                  "report of that file, an error report for a bad file).");
    c->add_option("-j,--jobs", o.jobs, "A batch's parallel workers (default: the cores).")->check(CLI::Range(1, 1024));
    c->add_option("--shard", o.shard,
                  "K/N: audit only the K-th of N parts of the batch (the files at positions K-1, K-1+N, ... of the "
                  "list, counted from 0), so N runs on the same list, e.g. a Slurm job array, split it without "
                  "overlap; `ocpaudit report` merges their --jsonl.");
    c->add_option("--reader-process", o.reader_process,
                  "A batch's file readers: 'reused' (default: one sandboxed reader process per worker, replaced after "
                  "any file it did not read cleanly; a file that fails in a used one is read again in a fresh one) or "
                  "'per-file' (a fresh sandboxed child for every file).")
        ->check(CLI::IsMember({"reused", "per-file"}));
    c->add_option("--json", o.json_out, "Also write the machine-readable report to this file.");
    c->add_option("--html", o.html_out,
                  "Also write the HTML report to this file (--report html=PATH): one self-contained page with the "
                  "checks, the plots of every phase and the tables, opened offline.");
    c->add_option("--junit", o.junit_out,
                  "Also write the report as JUnit XML to this file (--report junit=PATH): one testcase per check.");
    c->add_option("--report", o.reports, report_help());
    add_audit_options(*c, o);
    return c;
}

read_limits read_limits_of(const check_options& o)
{
    read_limits limits;
    limits.timeout_seconds = o.read_timeout;
    limits.max_nodes = o.max_nodes;
    return limits;
}

solution read_input(const check_options& o, const std::string& file, const case_definition* the_case)
{
    return read_solution(file, read_limits_of(o), make_problem(o.problem, the_case, o.case_file));
}

audit_document audit_file(const check_options& o, const std::string& file, const case_definition* the_case,
                          const audit_settings& settings, solution_reader_process* reader)
{
    report_provenance provenance{std::string(version), file, sha256_file(file), o.case_file};
    const solution sol = reader != nullptr ? reader->read(file) : read_input(o, file, the_case);
    const auto m = make_model(sol.model, sol.parameters);
    audit_document doc = audit(sol, *m, the_case, settings);
    doc.provenance = std::move(provenance);
    return doc;
}

int run_check(const check_options& o)
{
    if (is_batch(o)) return run_batch(o);
    const std::string file = o.files.empty() ? std::string() : o.files.front();
    report_provenance provenance{std::string(version), file, "", o.case_file};
    // NOTE: outside the try block, so the error report of the catch below can
    // still print the settings once they were made.
    std::optional<settings_summary> ran_with;
    try {
        const auto outputs = report_outputs(o, true);
        std::optional<case_definition> the_case;
        if (!o.case_file.empty()) the_case = load_case(o.case_file);
        audit_settings settings = make_settings(o, the_case ? settings_for_case(*the_case) : default_audit_settings());
        // NOTE: the plot data costs a sampled propagation per interpolant and
        // phase: collected only when a format that draws asks for it.
        for (const auto& r : outputs)
            settings.collect_plot_data = settings.collect_plot_data || find_renderer(r.format).draws_plots;
        ran_with = summarize(settings);
        if (file.empty()) throw_input_error("FILE", "no solution file", "a file, several, a directory or --files-from LIST");
        const audit_document doc = audit_file(o, file, the_case ? &*the_case : nullptr, settings);
        std::cout << render("text", doc);
        for (const auto& r : outputs) write_file(r.option, r.path, render(r.format, doc));
        return doc.verdict == check_status::pass ? 0 : 1;
    } catch (const input_error& e) {
        std::cerr << "ocpaudit: input error: " << e.what() << '\n';
        const audit_document doc = error_document(e.what(), provenance, ran_with);
        for (const auto& r : report_outputs(o, false)) {
            try {
                write_file(r.option, r.path, render(r.format, doc));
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
