// The "junit" format: JUnit XML (the Jenkins/Ant schema, tests/reports/junit.xsd
// holds the subset written here), from the document alone, so a CI shows an
// audit among its test results:
//   <testsuites> with one <testsuite name="ocpaudit <input>"> per audited file (a batch has several), one <testcase>
//   per check (classname "ocpaudit.<check family>", the name before the first ':'),
//   in the document's order;
//   fail: <failure message="value V, threshold T UNIT, at WHERE" type="fail"> with
//     the detail as its text;
//   inconclusive: <skipped message="inconclusive: DETAIL">. NOTE: JUnit has no
//     third outcome; a CI that counts an inconclusive check as passed would hide
//     it, one that counts it failed would claim more than the audit does, so it
//     is skipped and its message starts with "inconclusive"; the suite's
//     <system-out> carries the verdict, which is "inconclusive", and ocpaudit's
//     exit status is 1;
//   skipped: <skipped message="skipped: DETAIL">;
//   the run stopped by bad input (audit_document::error): no check ran, one
//     testcase "input" carrying <error type="input_error" message="...">.
// Times are 0: the document holds none. Non-finite numbers print as nan/inf.

#include "markup_escape.hpp"
#include "ocpaudit/reports/renderers.hpp"

#include <fmt/format.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit {

namespace {

std::string family_of(const std::string& name)
{
    const auto colon = name.find(':');
    return colon == std::string::npos ? name : name.substr(0, colon);
}

std::string failure_message(const check_result& c)
{
    std::string text = fmt::format("value {:.6g}, threshold {:.6g}", c.value, c.threshold);
    if (!c.unit.empty()) text += " " + c.unit;
    if (!c.where.empty()) text += ", at " + c.where;
    return text;
}

} // namespace

namespace {

/// One <testsuite> element of @p doc and its counts.
struct junit_suite {
    std::string xml;
    std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
};

junit_suite suite_of(const audit_document& doc)
{
    junit_suite out;
    const std::string suite = "ocpaudit " + doc.provenance.input_file;
    for (const auto& c : doc.checks) {
        if (c.status == check_status::fail) ++out.failures;
        if (c.status == check_status::inconclusive || c.status == check_status::skipped) ++out.skipped;
    }
    out.errors = doc.error ? 1 : 0;
    out.tests = doc.checks.size() + out.errors;

    std::string cases;
    if (doc.error)
        cases += fmt::format("    <testcase name=\"input\" classname=\"ocpaudit.input\" time=\"0\">\n"
                             "      <error type=\"input_error\" message=\"{}\"/>\n    </testcase>\n",
                             xml_escaped(*doc.error));
    for (const auto& c : doc.checks) {
        cases += fmt::format("    <testcase name=\"{}\" classname=\"ocpaudit.{}\" time=\"0\">", xml_escaped(c.name),
                             xml_escaped(family_of(c.name)));
        switch (c.status) {
        case check_status::pass: break;
        case check_status::fail:
            cases += fmt::format("\n      <failure type=\"fail\" message=\"{}\">{}</failure>\n    ",
                                 xml_escaped(failure_message(c)), xml_escaped(c.detail));
            break;
        case check_status::inconclusive:
            cases += fmt::format("\n      <skipped message=\"{}\"/>\n    ",
                                 xml_escaped(fmt::format("inconclusive: {} ({})", c.detail, failure_message(c))));
            break;
        case check_status::skipped:
            cases += fmt::format("\n      <skipped message=\"{}\"/>\n    ", xml_escaped("skipped: " + c.detail));
            break;
        }
        cases += "</testcase>\n";
    }
    const std::string out_text = fmt::format(
        "verdict: {}\ninterpolant: {}\nocpaudit {}\ninput: {} (sha256 {})\ncase: {}\n", doc.verdict_name(),
        doc.interpolant, doc.provenance.ocpaudit_version, doc.provenance.input_file,
        doc.provenance.input_sha256.empty() ? "not read" : doc.provenance.input_sha256,
        doc.provenance.case_file.empty() ? "none" : doc.provenance.case_file);
    out.xml = fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\" "
                          "time=\"0\">\n"
                          "{}"
                          "    <system-out>{}</system-out>\n"
                          "  </testsuite>\n",
                          xml_escaped(suite), out.tests, out.failures, out.errors, out.skipped, cases,
                          xml_escaped(out_text));
    return out;
}

} // namespace

std::string render_junit(const audit_document& doc)
{
    return render_junit_suites({&doc});
}

std::string render_junit_suites(const std::vector<const audit_document*>& docs)
{
    std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
    std::string suites;
    for (const audit_document* doc : docs) {
        const junit_suite s = suite_of(*doc);
        tests += s.tests;
        failures += s.failures;
        errors += s.errors;
        skipped += s.skipped;
        suites += s.xml;
    }
    return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                       "<testsuites name=\"ocpaudit\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\" "
                       "time=\"0\">\n"
                       "{}"
                       "</testsuites>\n",
                       tests, failures, errors, skipped, suites);
}

} // namespace ocpaudit
