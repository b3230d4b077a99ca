#include "batch_run.hpp"
#include "output_file.hpp"
#include "progress_meter.hpp"
#include "worker_readers.hpp"

#include "ocpaudit/audit/audit.hpp"
#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/reports/mse_table.hpp"
#include "ocpaudit/reports/renderers.hpp"
#include "ocpaudit/version.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

namespace ocpaudit::app {

namespace {

namespace fs = std::filesystem;

bool is_solution_name(const fs::path& p)
{
    const auto ext = p.extension().string();
    return ext == ".h5" || ext == ".hdf5" || ext == ".mat" || ext == ".csv";
}

void add_directory(const std::string& dir, std::vector<std::string>& out)
{
    std::vector<std::string> found;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
         !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && is_solution_name(it->path())) found.push_back(it->path().string());
    }
    if (ec) throw_input_error(dir, fmt::format("a directory that cannot be listed ({})", ec.message()), "a readable directory");
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
}

void add_list(const std::string& list, std::vector<std::string>& out)
{
    std::ifstream file;
    std::istream* in = &std::cin;
    if (list != "-") {
        file.open(list);
        if (!file) throw_input_error(fmt::format("--files-from {}", list), "a file that cannot be opened", "a readable list of files");
        in = &file;
    }
    std::string line;
    while (std::getline(*in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        out.push_back(line);
    }
}

/// The result of one file: its report as a compact JSON line and its summary.
struct file_result {
    std::string jsonl; ///< ends in a newline
    std::string verdict = "error";
    std::string detail; ///< the failing / inconclusive checks, or the error
    double seconds = 0.0;
    int status = 2;
    std::optional<audit_document> doc; ///< kept when the batch writes --html or --junit
};

file_result audit_one(const check_options& o, const std::string& file, const case_definition* the_case,
                      const audit_settings& settings, const settings_summary& ran_with, solution_reader_process* reader,
                      bool keep_document)
{
    file_result r;
    const auto start = std::chrono::steady_clock::now();
    audit_document doc;
    try {
        doc = audit_file(o, file, the_case, settings, reader);
        r.status = doc.verdict == check_status::pass ? 0 : 1;
        std::vector<std::string> named;
        for (const auto& c : doc.checks)
            if (c.status == check_status::fail || c.status == check_status::inconclusive)
                named.push_back(fmt::format("{}{}", c.name, c.status == check_status::inconclusive ? " (?)" : ""));
        r.detail = fmt::format("{}", fmt::join(named, ", "));
    } catch (const input_error& e) {
        doc = error_document(e.what(), {std::string(version), file, "", o.case_file}, ran_with);
        r.detail = e.what();
        r.status = 2;
    } catch (const std::exception& e) {
        // NOTE: not bad input but a failure of the harness on this file: reported
        // as this file's error, never stopping the others.
        doc = error_document(fmt::format("internal error: {}", e.what()), {std::string(version), file, "", o.case_file},
                             ran_with);
        r.detail = doc.error.value_or("");
        r.status = 2;
    }
    r.verdict = doc.verdict_name();
    r.jsonl = render("jsonl", doc);
    if (keep_document) r.doc = std::move(doc);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

std::string clipped(const std::string& text, std::size_t width)
{
    return text.size() <= width ? text : text.substr(0, width - 3) + "...";
}

} // namespace

bool is_batch(const check_options& o)
{
    if (o.files.size() > 1 || !o.files_from.empty() || !o.jsonl_out.empty() || !o.shard.empty()) return true;
    std::error_code ec;
    return o.files.size() == 1 && fs::is_directory(o.files.front(), ec);
}

std::vector<std::string> batch_files(const check_options& o)
{
    std::vector<std::string> out;
    for (const auto& f : o.files) {
        std::error_code ec;
        if (fs::is_directory(f, ec)) add_directory(f, out);
        else out.push_back(f);
    }
    if (!o.files_from.empty()) add_list(o.files_from, out);
    if (out.empty()) throw_input_error("the batch", "no solution file", "FILE..., a directory holding solution files, or --files-from LIST");
    if (o.shard.empty()) return out;
    const auto [k, n] = parse_shard(o.shard);
    std::vector<std::string> part;
    for (std::size_t i = k - 1; i < out.size(); i += n) part.push_back(out[i]);
    return part;
}

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text)
{
    const auto expected = "K/N with whole numbers 1 <= K <= N, e.g. 3/8";
    const auto slash = text.find('/');
    const auto number = [&](const std::string& part) -> std::size_t {
        if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos)
            throw_input_error("--shard", fmt::format("'{}'", text), expected);
        return std::stoul(part);
    };
    if (slash == std::string::npos) throw_input_error("--shard", fmt::format("'{}'", text), expected);
    const std::size_t k = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
    if (k < 1 || n < 1 || k > n) throw_input_error("--shard", fmt::format("'{}'", text), expected);
    return {k, n};
}

int run_batch(const check_options& o)
{
    std::vector<std::string> files;
    std::optional<case_definition> the_case;
    audit_settings settings;
    problem_statement problem;
    try {
        if (!o.json_out.empty() || !o.reports.empty())
            throw_input_error(!o.json_out.empty() ? "--json" : "--report", "a report of one file asked for a batch",
                              "--jsonl PATH for a batch's reports (one JSON line per file)");
        files = batch_files(o);
        if (!o.case_file.empty()) the_case = load_case(o.case_file);
        settings = make_settings(o, the_case ? settings_for_case(*the_case) : default_audit_settings());
        problem = make_problem(o.problem, the_case ? &*the_case : nullptr, o.case_file);
        if (!o.jsonl_out.empty()) check_writable("--jsonl", o.jsonl_out);
        if (!o.html_out.empty()) check_writable("--html", o.html_out);
        if (!o.junit_out.empty()) check_writable("--junit", o.junit_out);
    } catch (const input_error& e) {
        std::cerr << "ocpaudit: input error: " << e.what() << '\n';
        return 2;
    }
    const settings_summary ran_with = summarize(settings);

    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t workers = std::min<std::size_t>(std::max<std::size_t>(files.size(), 1), o.jobs > 0 ? static_cast<std::size_t>(o.jobs) : cores);
    std::vector<file_result> results(files.size());
    const bool keep_documents = !o.html_out.empty() || !o.junit_out.empty();
    const bool reused = o.reader_process == "reused";
    worker_readers readers(workers, o, problem, reused ? reader_reuse::kept : reader_reuse::fresh_per_file);
    for_each_with_progress(files.size(), workers, "files audited", [&](std::size_t i, std::size_t worker) {
        results[i] = audit_one(o, files[i], the_case ? &*the_case : nullptr, settings, ran_with,
                               &readers.of(worker), keep_documents);
    });

    int worst = 0;
    std::size_t counts[4] = {0, 0, 0, 0}; // pass, fail, inconclusive, error
    std::size_t longest = 0;
    for (const auto& f : files) longest = std::max(longest, f.size());
    const std::size_t width = std::clamp<std::size_t>(longest, 4, 60);
    std::cout << fmt::format("{:<{}}  {:<12}  {:>8}  {}\n", "file", width, "verdict", "seconds", "failing (?: inconclusive) or error");
    for (std::size_t i = 0; i < files.size(); ++i) {
        const auto& r = results[i];
        worst = std::max(worst, r.status);
        const std::size_t slot = r.verdict == "pass" ? 0 : r.verdict == "fail" ? 1 : r.verdict == "inconclusive" ? 2 : 3;
        ++counts[slot];
        std::cout << fmt::format("{:<{}}  {:<12}  {:>8.3f}  {}\n", clipped(files[i], width), width, r.verdict, r.seconds,
                                 clipped(r.detail, 200));
    }
    std::cout << fmt::format("{} file(s): {} pass, {} fail, {} inconclusive, {} error; {} worker(s)\n", files.size(),
                             counts[0], counts[1], counts[2], counts[3], workers);
    try {
        if (!o.html_out.empty()) {
            mse_table table;
            for (const auto& r : results) table.add(*r.doc, "audited");
            write_output("--html", o.html_out, render_table("html", table));
        }
        if (!o.junit_out.empty()) {
            std::vector<const audit_document*> docs;
            for (const auto& r : results) docs.push_back(&*r.doc);
            write_output("--junit", o.junit_out, render_junit_suites(docs));
        }
    } catch (const input_error& e) {
        std::cerr << "ocpaudit: input error: " << e.what() << '\n';
        return 2;
    }
    if (!o.jsonl_out.empty()) {
        // NOTE: written whole through a temporary file once every file is done:
        // the path holds the batch's lines or what it held before.
        try {
            write_output_with("--jsonl", o.jsonl_out, [&](const std::string& temporary) {
                std::ofstream jsonl(temporary);
                for (const auto& r : results) jsonl << r.jsonl;
                if (!jsonl.flush()) throw_input_error(fmt::format("--jsonl {}", o.jsonl_out), "a file that cannot be written", "a writable path");
            });
        } catch (const input_error& e) {
            std::cerr << "ocpaudit: input error: " << e.what() << '\n';
            return 2;
        }
    }
    return worst;
}

} // namespace ocpaudit::app
