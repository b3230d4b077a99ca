#include "expectation.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <map>

namespace ocpaudit::runner {

namespace {

using nlohmann::json;

std::string text_of(const json& j, const char* key)
{
    if (!j.contains(key)) return "-";
    const auto& v = j[key];
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number()) return fmt::format("{:.4e}", v.get<double>());
    return v.dump();
}

} // namespace

std::vector<std::string> compare(const run_expectation& expected, int exit_code,
                                 const std::optional<json>& report, const std::string& report_problem)
{
    std::vector<std::string> diff;
    if (exit_code != expected.exit_code)
        diff.push_back(fmt::format("exit status: expected {}, got {}", expected.exit_code, exit_code));
    if (!report) {
        diff.push_back(fmt::format("JSON report: {}", report_problem));
        return diff;
    }
    if (!report->is_object() || !report->contains("checks") || !(*report)["checks"].is_array()) {
        if (expected.exit_code != 2 || !expected.failed.empty() || !expected.passed.empty())
            diff.push_back("JSON report: no \"checks\" array");
        return diff;
    }
    std::map<std::string, std::string> status;
    for (const auto& c : (*report)["checks"]) {
        if (!c.is_object() || !c.contains("name") || !c["name"].is_string() || !c.contains("status") ||
            !c["status"].is_string()) {
            diff.push_back(fmt::format("JSON report: a check without string name and status: {}", c.dump()));
            continue;
        }
        status[c["name"].get<std::string>()] = c["status"].get<std::string>();
    }
    const auto got = [&](const std::string& name) {
        const auto it = status.find(name);
        return it == status.end() ? std::string("absent") : it->second;
    };
    const auto exact = [&](const std::set<std::string>& want, const std::string& kind) {
        for (const auto& name : want)
            if (got(name) != kind) diff.push_back(fmt::format("{}: expected {}, got {}", name, kind, got(name)));
        for (const auto& [name, s] : status)
            if (s == kind && !want.contains(name))
                diff.push_back(fmt::format("{}: got {}, not listed as expected {}", name, kind, kind));
    };
    exact(expected.failed, "fail");
    exact(expected.inconclusive, "inconclusive");
    for (const auto& name : expected.passed)
        if (got(name) != "pass") diff.push_back(fmt::format("{}: expected pass, got {}", name, got(name)));
    return diff;
}

std::vector<std::string> check_table(const json& report)
{
    std::vector<std::string> rows;
    if (!report.is_object() || !report.contains("checks") || !report["checks"].is_array()) return rows;
    for (const auto& c : report["checks"]) {
        if (!c.is_object()) continue;
        rows.push_back(fmt::format("{:<28} {:<13} {:>12} {:>12} {}", text_of(c, "name"), text_of(c, "status"),
                                   text_of(c, "value"), text_of(c, "threshold"), text_of(c, "unit")));
    }
    return rows;
}

} // namespace ocpaudit::runner
