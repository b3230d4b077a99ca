// audit() on committed reference solutions with their case files, as the
// library's callers (tests, the case runner's successors) would call it: the
// verdict and the exact failing and inconclusive sets are the ones the case's
// case.json "solutions" lists (the same expectation the ctest `case` label
// asserts through the command line).

#include "ocpaudit/audit/audit.hpp"
#include "ocpaudit/audit/check_catalog.hpp"
#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace ocpaudit {
namespace {

struct case_run {
    std::string case_dir;
    std::string file;
};

void PrintTo(const case_run& r, std::ostream* out) { *out << "cases/" << r.case_dir << "/" << r.file; }

std::string name_of(const ::testing::TestParamInfo<case_run>& info)
{
    std::string n = info.param.case_dir + "_" + info.param.file;
    std::replace_if(n.begin(), n.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
    return n;
}

std::set<std::string> names_with(const audit_document& doc, check_status status)
{
    std::set<std::string> out;
    for (const auto& c : doc.checks)
        if (c.status == status) out.insert(c.name);
    return out;
}

class audit_case : public ::testing::TestWithParam<case_run> {};

TEST_P(audit_case, verdict_and_failing_set_are_the_case_files)
{
    const std::filesystem::path dir = std::filesystem::path(OCPAUDIT_SOURCE_DIR) / "cases" / GetParam().case_dir;
    const case_definition c = load_case(dir / "case.json");
    const auto expected = std::find_if(c.solutions.begin(), c.solutions.end(), [&](const case_solution& s) {
        return s.file.filename() == GetParam().file;
    });
    ASSERT_NE(expected, c.solutions.end()) << GetParam().file << " is not a solution of " << c.source;

    const solution sol = read_solution_in_process(expected->file.string());
    const auto m = make_model(sol.model, sol.parameters);
    const audit_document doc = audit(sol, *m, &c, settings_for_case(c));

    EXPECT_EQ(doc.verdict_name(), expected->expected.verdict);
    const auto listed = [](const std::vector<std::string>& v) { return std::set<std::string>(v.begin(), v.end()); };
    EXPECT_EQ(names_with(doc, check_status::fail), listed(expected->expected.failing_checks));
    EXPECT_EQ(names_with(doc, check_status::inconclusive), listed(expected->expected.inconclusive_checks));
    EXPECT_EQ(doc.verdict, overall_verdict(doc.checks)) << "the verdict is the checks', set once";
    EXPECT_EQ(doc.mission.has_value(), sol.phases.size() > 1 || c.has_mission_section);
    ASSERT_NE(doc.find_check("case_parameters"), nullptr) << "the case's checks are in the document";

    // Every check the audit reports is a registered one, with the registry's unit.
    for (const auto& r : doc.checks) {
        const check_definition* d = find_check_definition(r.name);
        ASSERT_NE(d, nullptr) << r.name << " is in no registry (checks/check_registry.cpp, audit/check_catalog.cpp)";
        EXPECT_EQ(r.unit, d->unit) << r.name << " (registered as " << d->name << ")";
    }
}

/// Every solution of every case file under cases/ (the ones ctest's `case` label
/// runs through the command line), read from the case files themselves.
std::vector<case_run> every_case_solution()
{
    std::vector<case_run> runs;
    const std::filesystem::path root = std::filesystem::path(OCPAUDIT_SOURCE_DIR) / "cases";
    for (const auto& entry : std::filesystem::directory_iterator(root)) {
        const auto file = entry.path() / "case.json";
        if (!std::filesystem::exists(file)) continue;
        for (const auto& s : load_case(file).solutions)
            runs.push_back({entry.path().filename().string(), s.file.filename().string()});
    }
    std::sort(runs.begin(), runs.end(), [](const case_run& a, const case_run& b) {
        return std::tie(a.case_dir, a.file) < std::tie(b.case_dir, b.file);
    });
    return runs;
}

// NOTE: among them single-phase passes and failures (one with an inconclusive
// feasibility), multi-phase failures whose propagated events are judged on the
// chained final state, multi-phase passes, stays and a cycler.
INSTANTIATE_TEST_SUITE_P(reference_files, audit_case, ::testing::ValuesIn(every_case_solution()), name_of);

TEST(audit, the_case_files_list_the_reference_files_this_test_needs)
{
    const auto runs = every_case_solution();
    for (const case_run& want : {case_run{"earth_mars_flyby", "flyby_40.h5"},
                                case_run{"earth_mars_earth_rendezvous", "ps_double_rendezvous_60.h5"}})
        EXPECT_TRUE(std::any_of(runs.begin(), runs.end(), [&](const case_run& r) {
            return r.case_dir == want.case_dir && r.file == want.file;
        })) << want.case_dir << "/" << want.file;
    EXPECT_GE(runs.size(), 20u);
}

TEST(audit, without_a_case_is_the_node_checks_and_one_verdict)
{
    const solution sol =
        read_solution_in_process(std::string(OCPAUDIT_SOURCE_DIR) + "/cases/earth_mars_flyby/flyby_16.h5");
    const auto m = make_model(sol.model, sol.parameters);
    const audit_document doc = audit(sol, *m, nullptr, default_audit_settings());
    ASSERT_EQ(doc.checks.size(), node_checks().size()) << "single phase, no case: no mission and no case checks";
    for (std::size_t i = 0; i < doc.checks.size(); ++i) EXPECT_EQ(doc.checks[i].name, node_checks()[i].name);
    EXPECT_FALSE(doc.mission);
    EXPECT_EQ(doc.verdict_name(), "pass");
    EXPECT_EQ(doc.interpolant, "steering");
    EXPECT_EQ(doc.propagations.size(), 10u) << "six integrators with steering, four interpolants with the reference";
    ASSERT_TRUE(doc.solution);
    EXPECT_EQ(doc.solution->phases.at(0).nodes, 16);
    ASSERT_TRUE(doc.settings);
    EXPECT_EQ(doc.settings->thresholds.size(), threshold_names().size());
}

TEST(settings_for_case, applies_the_case_thresholds_and_its_time_dependence)
{
    case_definition c = load_case(std::filesystem::path(OCPAUDIT_SOURCE_DIR) / "cases/earth_mars_flyby/case.json");
    c.thresholds["feasibility"] = 3e-4;
    const audit_settings s = settings_for_case(c);
    EXPECT_EQ(s.thresholds.feasibility, 3e-4);
    EXPECT_EQ(s.thresholds.adjoint, audit_thresholds{}.adjoint);
    EXPECT_EQ(s.time_dependent_events, c.program->depends_on_time());
}

} // namespace
} // namespace ocpaudit
