// The "junit" format: JUnit XML (the Jenkins/Ant schema, tests/reports/junit.xsd
// holds the subset written here), from the document alone, so a CI shows an
// audit among its test results:
//   <testsuites> with one <testsuite name="ocpaudit <input>">, one <testcase>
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

std::string render_junit(const audit_document& doc)
{
    const std::string suite = "ocpaudit " + doc.provenance.input_file;
    std::size_t failures = 0, skipped = 0;
    for (const auto& c : doc.checks) {
        if (c.status == check_status::fail) ++failures;
        if (c.status == check_status::inconclusive || c.status == check_status::skipped) ++skipped;
    }
    const std::size_t errors = doc.error ? 1 : 0;
    const std::size_t tests = doc.checks.size() + errors;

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
    return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                       "<testsuites name=\"ocpaudit\" tests=\"{0}\" failures=\"{1}\" errors=\"{2}\" skipped=\"{3}\" "
                       "time=\"0\">\n"
                       "  <testsuite name=\"{4}\" tests=\"{0}\" failures=\"{1}\" errors=\"{2}\" skipped=\"{3}\" "
                       "time=\"0\">\n"
                       "{5}"
                       "    <system-out>{6}</system-out>\n"
                       "  </testsuite>\n"
                       "</testsuites>\n",
                       tests, failures, errors, skipped, xml_escaped(suite), cases, xml_escaped(out_text));
}

} // namespace ocpaudit
