// `ocpaudit check` over many files (issue 21, item 1): the batch's JSON Lines
// are the single-file reports, in the order given, whatever the workers; one bad
// file is its own error and changes nothing for the others; the exit status is
// the worst of the files. Oracle: each file's own `ocpaudit check FILE --json`.

#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ocpaudit::test::slurp;

class batch : public ocpaudit::test::cli_fixture {
protected:
    static std::string fmt_shard(std::size_t k, std::size_t n)
    {
        return "shard_" + std::to_string(k) + "_of_" + std::to_string(n) + ".jsonl";
    }
    /// The lines of @p path, each parsed.
    static std::vector<json> lines(const fs::path& path)
    {
        std::vector<json> out;
        std::istringstream in(slurp(path));
        for (std::string line; std::getline(in, line);) out.push_back(json::parse(line));
        return out;
    }
    /// The single-file report of @p file (nothing in a report depends on the run
    /// but the file's path as given, so batch and single reports are equal).
    json single(const std::string& file, const std::string& extra = "") const
    {
        const auto path = m_dir / "single.json";
        (void)run("check '" + file + "' --json '" + path.string() + "' " + extra);
        return json::parse(slurp(path));
    }
};

const std::string flyby16 = "cases/earth_mars_flyby/flyby_16.h5";
const std::string rendezvous40 = "cases/earth_mars_rendezvous/rendezvous_40.h5";
const std::string cycler = "cases/synodic_cycler/ps_cycler_primer_bracket.h5";

TEST_F(batch, reports_are_the_single_file_reports_in_the_order_given_and_a_bad_file_is_only_its_own_error)
{
    const auto bad = m_dir / "bad.h5";
    std::ofstream(bad) << "not a solution";
    const std::vector<std::string> files{source(flyby16), bad.string(), source(cycler), source(rendezvous40)};
    std::string args;
    for (const auto& f : files) args += "'" + f + "' ";
    const auto jsonl = m_dir / "out.jsonl";
    for (const char* jobs : {"1", "2", "4"}) {
        const auto r = run("check " + args + "-j " + jobs + " --jsonl '" + jsonl.string() + "'");
        EXPECT_EQ(r.status, 2) << "the worst: one file is bad input\n" << r.out << r.err;
        const auto reports = lines(jsonl);
        ASSERT_EQ(reports.size(), files.size()) << jobs;
        for (std::size_t i = 0; i < files.size(); ++i)
            EXPECT_EQ(reports[i].at("provenance").at("input_file"), files[i]) << "in the order given, -j " << jobs;
        EXPECT_EQ(reports[1].at("verdict"), "error");
        EXPECT_NE(reports[1].at("error").get<std::string>().find(bad.string() + ": "), std::string::npos);
        for (const std::size_t i : {0u, 2u, 3u})
            EXPECT_EQ(reports[i], single(files[i])) << files[i] << " -j " << jobs;
        EXPECT_NE(r.out.find("4 file(s): 2 pass, 1 fail, 0 inconclusive, 1 error"), std::string::npos) << r.out;
    }
}

// The kept reader process (the default) and a fresh child per file give the
// same reports, on a mix of good files, a file that is not HDF5, a malformed
// HDF5 file (the good file truncated) and a file that is missing.
TEST_F(batch, a_kept_reader_process_gives_the_reports_of_a_child_per_file)
{
    const auto not_hdf5 = m_dir / "bad.h5", truncated = m_dir / "truncated.h5", missing = m_dir / "missing.h5";
    std::ofstream(not_hdf5) << "not a solution";
    {
        const std::string bytes = slurp(source(flyby16));
        std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    }
    const std::vector<std::string> files{source(flyby16), not_hdf5.string(), source(flyby16), truncated.string(),
                                         source(rendezvous40), missing.string(), source(flyby16)};
    std::string args;
    for (const auto& f : files) args += "'" + f + "' ";
    const auto kept = m_dir / "kept.jsonl", fresh = m_dir / "fresh.jsonl";
    const auto a = run("check " + args + "-j 1 --jsonl '" + kept.string() + "'");
    const auto b = run("check " + args + "-j 1 --reader-process per-file --jsonl '" + fresh.string() + "'");
    EXPECT_EQ(a.status, 2) << a.err;
    EXPECT_EQ(b.status, 2) << b.err;
    const auto x = lines(kept), y = lines(fresh);
    ASSERT_EQ(x.size(), files.size());
    ASSERT_EQ(y.size(), files.size());
    for (std::size_t i = 0; i < files.size(); ++i) EXPECT_EQ(x[i], y[i]) << files[i];
    for (const std::size_t i : {1u, 3u, 5u}) EXPECT_EQ(x[i].at("verdict"), "error") << files[i];
    for (const std::size_t i : {0u, 2u, 4u, 6u}) EXPECT_EQ(x[i].at("verdict"), "pass") << files[i];
}

TEST_F(batch, the_exit_status_is_the_worst_verdict)
{
    EXPECT_EQ(run("check '" + source(flyby16) + "' '" + source(rendezvous40) + "'").status, 0);
    const auto r = run("check '" + source(flyby16) + "' '" + source(cycler) + "'");
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("fail"), std::string::npos);
}

TEST_F(batch, a_directory_and_a_list_give_their_files_in_name_and_list_order)
{
    const auto dir = m_dir / "sweep";
    fs::create_directories(dir / "deeper");
    fs::copy_file(source(rendezvous40), dir / "b.h5");
    fs::copy_file(source(flyby16), dir / "deeper" / "a.h5");
    std::ofstream(dir / "notes.txt") << "not a solution name: left out";
    const auto jsonl = m_dir / "dir.jsonl";
    const auto r = run("check '" + dir.string() + "' --jsonl '" + jsonl.string() + "'");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    auto reports = lines(jsonl);
    ASSERT_EQ(reports.size(), 2u);
    EXPECT_EQ(reports[0].at("provenance").at("input_file"), (dir / "b.h5").string()) << "name order: b.h5 < deeper/a.h5";
    EXPECT_EQ(reports[1].at("provenance").at("input_file"), (dir / "deeper" / "a.h5").string());

    const auto list = m_dir / "list.txt";
    std::ofstream(list) << source(rendezvous40) << "\n\n" << source(flyby16) << "\r\n";
    const auto from_list = run("check --files-from '" + list.string() + "' --jsonl '" + jsonl.string() + "'");
    EXPECT_EQ(from_list.status, 0) << from_list.err;
    reports = lines(jsonl);
    ASSERT_EQ(reports.size(), 2u) << "blank lines skipped, CRLF accepted";
    EXPECT_EQ(reports[0].at("provenance").at("input_file"), source(rendezvous40));
    const auto from_stdin = run("check --files-from - --jsonl '" + jsonl.string() + "' < '" + list.string() + "'");
    EXPECT_EQ(from_stdin.status, 0);
    EXPECT_EQ(lines(jsonl).size(), 2u);
}

// --shard K/N (issue 21, item 4): N runs on one list audit each file exactly
// once, and their lines, put back in list order, are the whole batch's.
TEST_F(batch, shards_split_a_list_without_overlap_or_gap)
{
    const std::vector<std::string> files{source(flyby16), source(rendezvous40), source(cycler), source(flyby16),
                                         source(rendezvous40)};
    std::string args;
    for (const auto& f : files) args += "'" + f + "' ";
    const auto whole = m_dir / "whole.jsonl";
    ASSERT_EQ(run("check " + args + "--jsonl '" + whole.string() + "'").status, 1);
    const auto all = lines(whole);
    constexpr std::size_t n = 3;
    std::vector<json> merged(files.size());
    for (std::size_t k = 1; k <= n; ++k) {
        const auto part = m_dir / fmt_shard(k, n);
        const auto r = run("check " + args + "--shard " + std::to_string(k) + "/" + std::to_string(n) + " --jsonl '" +
                           part.string() + "'");
        EXPECT_LE(r.status, 1) << r.err;
        const auto got = lines(part);
        // NOTE: shard k holds the files at positions k-1, k-1+n, ...
        ASSERT_EQ(got.size(), (files.size() - (k - 1) + n - 1) / n) << k;
        for (std::size_t j = 0; j < got.size(); ++j) merged[k - 1 + j * n] = got[j];
    }
    for (std::size_t i = 0; i < files.size(); ++i) EXPECT_EQ(merged[i], all[i]) << i;

    // NOTE: more shards than files: the extra shard is empty, not an error.
    const auto empty = m_dir / "empty.jsonl";
    const auto r = run("check '" + source(flyby16) + "' --shard 2/2 --jsonl '" + empty.string() + "'");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(lines(empty).empty());
    EXPECT_NE(r.out.find("0 file(s)"), std::string::npos) << r.out;
    for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/3", "1/3/4"}) {
        const auto e = run("check '" + source(flyby16) + "' --shard '" + std::string(bad) + "'");
        EXPECT_EQ(e.status, 2) << bad;
        EXPECT_NE(e.err.find("--shard: found '" + std::string(bad) + "', expected K/N"), std::string::npos) << e.err;
    }
}

// A batch's --html is the page `ocpaudit report` makes of the same files, and
// its --junit one <testsuite> per file under one <testsuites>, valid against the
// JUnit schema (tests/reports/junit.xsd), the bad file's suite an <error>.
TEST_F(batch, html_and_junit_of_the_whole_batch)
{
    const auto bad = m_dir / "bad.h5";
    std::ofstream(bad) << "not a solution";
    const std::vector<std::string> files{source(flyby16), bad.string(), source(cycler)};
    std::string args;
    for (const auto& f : files) args += "'" + f + "' ";
    const auto html = m_dir / "batch.html", junit = m_dir / "batch.xml", report_html = m_dir / "report.html";
    const auto r = run("check " + args + "--html '" + html.string() + "' --junit '" + junit.string() + "'");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_LE(run("report " + args + "--html '" + report_html.string() + "'").status, 2);
    EXPECT_EQ(slurp(html), slurp(report_html)) << "the batch page is the report page of the same files";

    const std::string xml = slurp(junit);
    std::size_t suites = 0;
    for (auto at = xml.find("<testsuite "); at != std::string::npos; at = xml.find("<testsuite ", at + 1)) ++suites;
    EXPECT_EQ(suites, files.size());
    for (const auto& f : files) EXPECT_NE(xml.find("name=\"ocpaudit " + f + "\""), std::string::npos) << f;
    EXPECT_NE(xml.find("<error type=\"input_error\""), std::string::npos);
    EXPECT_NE(xml.find("<failure type=\"fail\""), std::string::npos) << "the cycler reference fails its audit";
    const std::string xmllint = OCPAUDIT_XMLLINT;
    if (xmllint.empty()) GTEST_SKIP() << "no xmllint (Debian libxml2-utils): the schema check is skipped";
    const std::string validate = "'" + xmllint + "' --noout --schema '" + source("tests/reports/junit.xsd") + "' '" +
                                 junit.string() + "' 2>'" + (m_dir / "xmllint.txt").string() + "'";
    const int raw = std::system(validate.c_str());
    EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << slurp(m_dir / "xmllint.txt");
}

TEST_F(batch, a_bad_batch_is_an_input_error_that_says_what_to_give)
{
    const auto empty = m_dir / "empty";
    fs::create_directories(empty);
    auto r = run("check '" + empty.string() + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("the batch: found no solution file"), std::string::npos) << r.err;
    r = run("check --files-from '" + (m_dir / "missing.txt").string() + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("missing.txt: found a file that cannot be opened"), std::string::npos) << r.err;
    r = run("check '" + source(flyby16) + "' '" + source(rendezvous40) + "' --json '" + (m_dir / "x.json").string() + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--json: found a report of one file asked for a batch, expected --jsonl PATH"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(m_dir / "x.json")) << "nothing written";
}

} // namespace
