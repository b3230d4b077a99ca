// ocpaudit_case_runner: runs `ocpaudit check` on one solution of a case and
// asserts its exit status and which checks failed, were inconclusive, passed.
// Exit 0 when everything matches, 1 otherwise (the differences are printed).

#include "expectation.hpp"
#include "spawn.hpp"

#include "ocpaudit/cases/load_case.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

std::set<std::string> non_empty(const std::vector<std::string>& items)
{
    std::set<std::string> out;
    for (const auto& s : items)
        if (!s.empty()) out.insert(s);
    return out;
}

} // namespace

int main(int argc, char** argv)
{
    namespace fs = std::filesystem;
    using namespace ocpaudit::runner;

    CLI::App app{"Runs `ocpaudit check SOLUTION --case CASE --json OUT [-- extra arguments]` and compares the exit\n"
                 "status and the statuses in the JSON report with the expectation. Exit 0 on a match, 1 otherwise.",
                 "ocpaudit_case_runner"};
    std::string exe, case_file, solution_file, json_out;
    int expect_exit = 0;
    std::vector<std::string> failed, inconclusive, passed, extra;
    app.add_option("--ocpaudit", exe, "Path of the ocpaudit program.")->required();
    app.add_option("--case", case_file, "Case file (JSON).")->required();
    app.add_option("--solution", solution_file, "Solution file (default: the case's first solution).");
    app.add_option("--expect-exit", expect_exit, "Exact exit status ocpaudit must return.")->required();
    app.add_option("--expect-failed", failed, "Comma-separated: exactly the checks with status fail.")->delimiter(',');
    app.add_option("--expect-inconclusive", inconclusive,
                   "Comma-separated: exactly the checks with status inconclusive (default: none).")
        ->delimiter(',');
    app.add_option("--expect-passed", passed, "Comma-separated: checks that must pass.")->delimiter(',');
    app.add_option("--json", json_out, "Where ocpaudit writes its JSON report.")->required();
    app.add_option("ocpaudit_args", extra, "Further ocpaudit arguments, after --.");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 1;
    }

    if (solution_file.empty()) {
        try {
            solution_file = ocpaudit::load_case(case_file).solutions.front().file.string();
        } catch (const std::exception& e) {
            std::cerr << "ocpaudit_case_runner: " << e.what() << '\n';
            return 1;
        }
    }
    std::error_code ec;
    fs::remove(json_out, ec); // NOTE: a stale report from an earlier run must never be compared.
    if (fs::path(json_out).has_parent_path()) fs::create_directories(fs::path(json_out).parent_path(), ec);

    std::vector<std::string> command{exe, "check", solution_file, "--case", case_file, "--json", json_out};
    command.insert(command.end(), extra.begin(), extra.end());
    std::cout << "running: " << command_line(command) << std::endl;
    const auto outcome = run_process(command);
    std::cout.flush();

    run_expectation expected;
    expected.exit_code = expect_exit;
    expected.failed = non_empty(failed);
    expected.inconclusive = non_empty(inconclusive);
    expected.passed = non_empty(passed);

    std::vector<std::string> diff;
    if (!outcome.started || !outcome.exited) diff.push_back(fmt::format("ocpaudit did not run to its end: {}", outcome.message));

    std::optional<nlohmann::json> report;
    std::string problem;
    {
        std::ifstream in(json_out);
        if (!in) {
            problem = fmt::format("{} was not written", json_out);
        } else {
            try {
                report = nlohmann::json::parse(in);
            } catch (const nlohmann::json::exception& e) {
                problem = fmt::format("{} is not JSON: {}", json_out, e.what());
            }
        }
    }
    const auto more = compare(expected, outcome.exit_code, report, problem);
    diff.insert(diff.end(), more.begin(), more.end());

    std::cout << "\nexpected: exit " << expected.exit_code << ", failed {" << fmt::format("{}", fmt::join(expected.failed, ","))
              << "}, inconclusive {" << fmt::format("{}", fmt::join(expected.inconclusive, ",")) << "}, passed {"
              << fmt::format("{}", fmt::join(expected.passed, ",")) << "}\n";
    std::cout << "got:      exit " << outcome.exit_code << ", verdict "
              << (report && report->is_object() && report->contains("verdict") ? (*report)["verdict"].dump() : "-")
              << "\n";
    if (report) {
        for (const auto& row : check_table(*report)) std::cout << "  " << row << '\n';
    }
    if (diff.empty()) {
        std::cout << "MATCH\n";
        return 0;
    }
    std::cout << "MISMATCH:\n";
    for (const auto& line : diff) std::cout << "  - " << line << '\n';
    return 1;
}
