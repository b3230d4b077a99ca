// The runner's comparison: exactly the listed checks fail / are inconclusive,
// the listed ones pass, the exit status is exact; and a spawned program's exit
// status comes back unchanged.

#include "expectation.hpp"
#include "spawn.hpp"

#include <gtest/gtest.h>

namespace ocpaudit::runner {
namespace {

using nlohmann::json;

json report_with(const std::vector<std::pair<std::string, std::string>>& checks)
{
    json r{{"verdict", "fail"}, {"checks", json::array()}};
    for (const auto& [name, status] : checks) r["checks"].push_back({{"name", name}, {"status", status}});
    return r;
}

const json report = report_with({{"feasibility", "fail"}, {"steering_law", "fail"}, {"adjoint", "inconclusive"},
                                 {"control_bounds", "pass"}, {"event:r_f", "skipped"}});

TEST(compare, exact_expectation_matches)
{
    run_expectation e{1, {"feasibility", "steering_law"}, {"adjoint"}, {"control_bounds"}};
    EXPECT_TRUE(compare(e, 1, report, "").empty());
}

TEST(compare, a_missing_or_extra_failure_is_a_difference)
{
    run_expectation missing{1, {"feasibility"}, {"adjoint"}, {}};
    const auto d1 = compare(missing, 1, report, "");
    ASSERT_EQ(d1.size(), 1u);
    EXPECT_EQ(d1[0], "steering_law: got fail, not listed as expected fail");
    run_expectation extra{1, {"feasibility", "steering_law", "control_bounds"}, {"adjoint"}, {}};
    const auto d2 = compare(extra, 1, report, "");
    ASSERT_EQ(d2.size(), 1u);
    EXPECT_EQ(d2[0], "control_bounds: expected fail, got pass");
}

TEST(compare, inconclusive_is_not_failed)
{
    run_expectation e{1, {"feasibility", "steering_law", "adjoint"}, {}, {}};
    const auto d = compare(e, 1, report, "");
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0], "adjoint: expected fail, got inconclusive");
    EXPECT_EQ(d[1], "adjoint: got inconclusive, not listed as expected inconclusive");
}

TEST(compare, passed_requires_pass_not_skipped_nor_absent)
{
    run_expectation e{1, {"feasibility", "steering_law"}, {"adjoint"}, {"event:r_f", "hamiltonian_zero"}};
    const auto d = compare(e, 1, report, "");
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0], "event:r_f: expected pass, got skipped");
    EXPECT_EQ(d[1], "hamiltonian_zero: expected pass, got absent");
}

TEST(compare, exit_status_is_exact)
{
    run_expectation e{0, {"feasibility", "steering_law"}, {"adjoint"}, {}};
    const auto d = compare(e, 1, report, "");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0], "exit status: expected 0, got 1");
}

TEST(compare, a_missing_report_is_a_difference)
{
    const auto d = compare(run_expectation{}, 0, std::nullopt, "out.json was not written");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0], "JSON report: out.json was not written");
}

TEST(run_process, returns_the_exit_status_without_a_shell)
{
    const auto ok = run_process({"/bin/true"});
    EXPECT_TRUE(ok.started && ok.exited);
    EXPECT_EQ(ok.exit_code, 0);
    const auto bad = run_process({"/bin/false"});
    EXPECT_EQ(bad.exit_code, 1);
    // An argument with shell syntax reaches the program verbatim: `test` gets one operand.
    const auto literal = run_process({"/usr/bin/test", "$(exit 3); false"});
    EXPECT_EQ(literal.exit_code, 0) << "a non-empty string operand is true";
    const auto none = run_process({"/nonexistent/program"});
    EXPECT_FALSE(none.started);
    EXPECT_NE(none.message.find("/nonexistent/program"), std::string::npos);
}

TEST(command_line, quotes_what_a_shell_would_split)
{
    EXPECT_EQ(command_line({"a", "b c", "it's"}), "a 'b c' 'it'\\''s'");
}

} // namespace
} // namespace ocpaudit::runner
