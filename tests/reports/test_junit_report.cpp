// --junit OUT: JUnit XML that validates against the Jenkins/Ant schema subset
// tests/reports/junit.xsd (xmllint), one testcase per check of the JSON report,
// a failure per failed check carrying value, threshold and where, an inconclusive
// check as skipped with its reason, and a run stopped by bad input as one error.

#include "report_files.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace ocpaudit::testing {
namespace {

bool have_xmllint() { return std::string(OCPAUDIT_XMLLINT).size() > 0 && fs::exists(OCPAUDIT_XMLLINT); }

/// xmllint --xpath @p expression on @p file, trimmed.
std::string xpath(const fs::path& file, const std::string& expression, const fs::path& dir)
{
    const auto r = run_shell(std::string("'") + OCPAUDIT_XMLLINT + "' --xpath \"" + expression + "\" '" + file.string() + "'", dir);
    std::string s = r.out;
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

/// Validates @p file against junit.xsd; the failure message is xmllint's.
void expect_valid(const fs::path& file, const fs::path& dir)
{
    const auto r = run_shell(std::string("'") + OCPAUDIT_XMLLINT + "' --noout --schema '" + source("tests/reports/junit.xsd")
                                 + "' '" + file.string() + "'",
                             dir);
    EXPECT_EQ(r.status, 0) << file << " does not validate against tests/reports/junit.xsd:\n" << r.err;
}

/// @p text in single quotes, for the shell.
std::string fmt_quoted(const std::string& text)
{
    std::string out(1, '\'');
    out.append(text).push_back('\'');
    return out;
}

std::size_t count_status(const nlohmann::json& report, const std::string& status)
{
    std::size_t n = 0;
    for (const auto& c : report.at("checks")) n += c.at("status") == status;
    return n;
}

class junit_report : public ::testing::Test {
protected:
    void SetUp() override
    {
        if (!have_xmllint()) GTEST_SKIP() << "xmllint not found (Debian libxml2-utils; .ci/install-deps installs it)";
        m_dir = report_dir();
    }
    /// Runs check with @p args, writing --junit and --json; returns the exit status.
    int check(const std::string& args)
    {
        const auto r = run_ocpaudit("check " + args + " --junit '" + junit().string() + "' --json '" + json().string() + "'", m_dir);
        m_err = r.err;
        return r.status;
    }
    fs::path junit() const { return m_dir / "report.xml"; }
    fs::path json() const { return m_dir / "report.json"; }
    fs::path m_dir;
    std::string m_err;
};

TEST_F(junit_report, a_passing_audit_has_one_testcase_per_check_and_validates)
{
    ASSERT_EQ(check(source("cases/earth_mars_flyby/flyby_16.h5") + " --case " + source("cases/earth_mars_flyby/case.json")), 0) << m_err;
    expect_valid(junit(), m_dir);
    const auto report = nlohmann::json::parse(slurp(json()));
    EXPECT_EQ(xpath(junit(), "count(//testcase)", m_dir), std::to_string(report.at("checks").size()));
    EXPECT_EQ(xpath(junit(), "count(//testcase/failure)", m_dir), "0");
    EXPECT_EQ(xpath(junit(), "string(/testsuites/testsuite/@tests)", m_dir), std::to_string(report.at("checks").size()));
    EXPECT_EQ(xpath(junit(), "count(//testcase/skipped)", m_dir), std::to_string(count_status(report, "skipped")));
    EXPECT_EQ(xpath(junit(), "string(//testcase[1]/@name)", m_dir), report.at("checks")[0].at("name"));
    EXPECT_NE(slurp(junit()).find("verdict: pass"), std::string::npos) << "system-out carries the verdict";
}

TEST_F(junit_report, a_failed_check_carries_value_threshold_and_where)
{
    // NOTE: a feasibility threshold no propagation can meet fails the check on a good file.
    ASSERT_EQ(check(source("cases/earth_mars_flyby/flyby_16.h5") + " --threshold feasibility=1e-30"), 1) << m_err;
    expect_valid(junit(), m_dir);
    const auto report = nlohmann::json::parse(slurp(json()));
    const std::size_t failed = count_status(report, "fail");
    ASSERT_GE(failed, 1u);
    EXPECT_EQ(xpath(junit(), "count(//testcase/failure)", m_dir), std::to_string(failed));
    EXPECT_EQ(xpath(junit(), "string(/testsuites/@failures)", m_dir), std::to_string(failed));
    const std::string message = xpath(junit(), "string(//testcase[@name='feasibility']/failure/@message)", m_dir);
    EXPECT_NE(message.find("value "), std::string::npos) << message;
    EXPECT_NE(message.find("threshold 1e-30"), std::string::npos) << message;
    EXPECT_NE(message.find("at phase 0"), std::string::npos) << message;
}

TEST_F(junit_report, an_inconclusive_check_is_skipped_with_its_reason)
{
    // NOTE: the six integrators cannot agree to 1e-30: feasibility turns inconclusive.
    ASSERT_EQ(check(source("cases/earth_mars_flyby/flyby_16.h5") + " --threshold integrator_agreement=1e-30"), 1) << m_err;
    expect_valid(junit(), m_dir);
    const auto report = nlohmann::json::parse(slurp(json()));
    ASSERT_GE(count_status(report, "inconclusive"), 1u);
    EXPECT_EQ(xpath(junit(), "count(//testcase/skipped[starts-with(@message, 'inconclusive: ')])", m_dir),
              std::to_string(count_status(report, "inconclusive")));
    EXPECT_EQ(xpath(junit(), "count(//testcase/failure)", m_dir), std::to_string(count_status(report, "fail")));
}

TEST_F(junit_report, a_run_stopped_by_bad_input_is_one_error)
{
    const std::string missing = (m_dir / "missing.h5").string();
    ASSERT_EQ(check(fmt_quoted(missing)), 2);
    expect_valid(junit(), m_dir);
    EXPECT_EQ(xpath(junit(), "count(//testcase)", m_dir), "1");
    EXPECT_EQ(xpath(junit(), "count(//testcase[@name='input']/error)", m_dir), "1");
    EXPECT_NE(xpath(junit(), "string(//error/@message)", m_dir).find("missing.h5"), std::string::npos);
}

} // namespace
} // namespace ocpaudit::testing
