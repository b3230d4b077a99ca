#include "report_command.hpp"
#include "output_file.hpp"

#include "progress_meter.hpp"
#include "worker_readers.hpp"

#include "ocpaudit/audit/audit.hpp"
#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/reports/mse_table.hpp"
#include "ocpaudit/reports/report_reader.hpp"
#include "ocpaudit/version.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <thread>

namespace ocpaudit::app {

namespace {

/// One document of the report with where it came from.
struct sourced_document {
    audit_document doc;
    std::string source;
};

/// What one INPUT gives: its reports, or (a solution file) one audit to run.
struct input_item {
    std::string path;
    bool audit = false;
    std::vector<sourced_document> documents;
};

audit_document input_error_document(const std::string& message, const std::string& file, const std::string& case_file,
                                    const std::optional<settings_summary>& ran_with)
{
    return error_document(message, {std::string(version), file, "", case_file}, ran_with);
}

input_item classify(const std::string& path, const std::string& case_file, const settings_summary& ran_with)
{
    input_item item;
    item.path = path;
    try {
        if (!holds_json(path)) {
            item.audit = true;
            return item;
        }
        const auto docs = read_reports(path);
        for (std::size_t i = 0; i < docs.size(); ++i)
            item.documents.push_back({docs[i], docs.size() == 1 ? path : fmt::format("{}: line {}", path, i + 1)});
    } catch (const input_error& e) {
        item.documents.push_back({input_error_document(e.what(), path, case_file, ran_with), path});
    }
    return item;
}


} // namespace

CLI::App* add_report_command(CLI::App& app, report_options& o)
{
    CLI::App* c = app.add_subcommand(
        "report", "The mean-square-error report across many files (thesis Table 8 form): Markdown, CSV or HTML.");
    c->add_option("INPUT", o.inputs,
                  "Solution files (audited as `check` audits them, read in a sandboxed reader process kept per worker as check's batch keeps it) and JSON reports "
                  "of `check --json` or `check ... --jsonl` (merged as they are, e.g. a cluster batch's shards), "
                  "told apart by content; a file met twice (same SHA-256) is kept once and its other sources listed.")
        ->required();
    c->add_option("--markdown", o.markdown_out, "Write the report as Markdown to this file.");
    c->add_option("--csv", o.csv_out, "Write the report as CSV to this file (one row per file x phase x integrator x interpolant).");
    c->add_option("--html", o.html_out, "Write the report as one self-contained HTML page (tables, MSE per state across the files).");
    c->add_option("-j,--jobs", o.jobs, "Parallel audits of the solution files (default: the cores).")->check(CLI::Range(1, 1024));
    add_audit_options(*c, o.audit);
    return c;
}

int run_report(const report_options& o)
{
    std::vector<std::pair<std::string, std::string>> outputs; // format, path
    std::optional<case_definition> the_case;
    audit_settings settings;
    problem_statement problem;
    try {
        if (o.markdown_out.empty() && o.csv_out.empty() && o.html_out.empty())
            throw_input_error("report", "no output", "--markdown OUT, --csv OUT or --html OUT (any of them)");
        if (!o.markdown_out.empty()) outputs.emplace_back("markdown", o.markdown_out);
        if (!o.csv_out.empty()) outputs.emplace_back("csv", o.csv_out);
        if (!o.html_out.empty()) outputs.emplace_back("html", o.html_out);
        if (!o.audit.case_file.empty()) the_case = load_case(o.audit.case_file);
        settings = make_settings(o.audit, the_case ? settings_for_case(*the_case) : default_audit_settings());
        problem = make_problem(o.audit.problem, the_case ? &*the_case : nullptr, o.audit.case_file);
    } catch (const input_error& e) {
        std::cerr << "ocpaudit: input error: " << e.what() << '\n';
        return 2;
    }
    const settings_summary ran_with = summarize(settings);

    std::vector<input_item> items;
    std::vector<std::size_t> audits; // indices into items
    for (const auto& path : o.inputs) {
        items.push_back(classify(path, o.audit.case_file, ran_with));
        if (items.back().audit) audits.push_back(items.size() - 1);
    }
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t workers = o.jobs > 0 ? static_cast<std::size_t>(o.jobs) : cores;
    worker_readers readers(workers, o.audit, problem);
    for_each_with_progress(audits.size(), workers, "files audited", [&](std::size_t k, std::size_t worker) {
        input_item& item = items[audits[k]];
        audit_document doc;
        try {
            doc = audit_file(o.audit, item.path, the_case ? &*the_case : nullptr, settings, &readers.of(worker));
        } catch (const input_error& e) {
            doc = input_error_document(e.what(), item.path, o.audit.case_file, ran_with);
        } catch (const std::exception& e) {
            // NOTE: a failure of the harness on this file, not bad input: this file's error, never the others'.
            doc = input_error_document(fmt::format("internal error: {}", e.what()), item.path, o.audit.case_file, ran_with);
        }
        item.documents.push_back({std::move(doc), "audited"});
    });

    mse_table table;
    for (const auto& item : items)
        for (const auto& d : item.documents) table.add(d.doc, d.source);

    std::cout << fmt::format("{:<12}  {:<40}  {}\n", "verdict", "file", "failing (?: inconclusive) or error");
    for (const auto& f : table.files) {
        std::cout << fmt::format("{:<12}  {:<40}  {}{}\n", f.verdict, f.input_file, f.failing,
                                 f.source == "audited" ? "" : " [from " + f.source + "]");
        for (const auto& d : f.duplicates) std::cout << fmt::format("{:<12}  {:<40}  duplicate, left out: {}\n", "", "", d);
    }
    std::size_t duplicates = 0;
    for (const auto& f : table.files) duplicates += f.duplicates.size();
    std::cout << fmt::format("{} file(s): {} pass, {} fail, {} inconclusive, {} error; {} duplicate(s) left out\n",
                             table.files.size(), table.count("pass"), table.count("fail"), table.count("inconclusive"),
                             table.count("error"), duplicates);
    if (const auto settings = table.distinct_settings(); settings.size() > 1)
        std::cout << fmt::format("warning: the files ran with {} different settings; their rows are not comparable "
                                 "(the outputs list them)\n",
                                 settings.size());
    try {
        for (const auto& [format, path] : outputs) write_output("--" + format, path, render_table(format, table));
    } catch (const input_error& e) {
        std::cerr << "ocpaudit: input error: " << e.what() << '\n';
        return 2;
    }
    return table.worst_status();
}

} // namespace ocpaudit::app
