// `ocpaudit report` (issue 20, item 2): the MSE report across many files. Oracle:
// each file's JSON report from `check --jsonl`. The CSV and the Markdown must
// read back to the JSON's numbers bit for bit (no tolerance: both print the
// shortest decimal that reads back to the same double); merged reports give the
// table the audits give; one bad input is its own row; a file met twice is
// listed once with its other source; the exit status is the worst file's.

#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ocpaudit::test::slurp;

using table = std::vector<std::vector<std::string>>;

/// RFC 4180 records of @p text.
table parse_csv(const std::string& text)
{
    table rows(1);
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += text[++i];
            else if (c == '"') quoted = false;
            else field += c;
        } else if (c == '"') quoted = true;
        else if (c == ',') {
            rows.back().push_back(field);
            field.clear();
        } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
            rows.back().push_back(field);
            field.clear();
            rows.emplace_back();
            ++i;
        } else field += c;
    }
    if (rows.back().empty()) rows.pop_back();
    return rows;
}

/// The rows of the Markdown table after @p heading, header first (the rule dropped).
table parse_markdown(const std::string& text, const std::string& heading)
{
    table rows;
    const auto at = text.find(heading);
    if (at == std::string::npos) return rows;
    std::istringstream in(text.substr(at));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        if (line.empty() && rows.empty()) continue;
        if (line.empty() || line[0] != '|') break;
        if (line.rfind("| ---", 0) == 0) continue;
        std::vector<std::string> cells;
        std::string cell;
        for (std::size_t i = 1; i < line.size(); ++i) {
            if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') cell += line[++i];
            else if (line[i] == '|') {
                cells.push_back(cell.size() >= 2 ? cell.substr(1, cell.size() - 2) : std::string());
                cell.clear();
            } else cell += line[i];
        }
        rows.push_back(cells);
    }
    return rows;
}

std::size_t column(const table& t, const std::string& name)
{
    for (std::size_t i = 0; i < t.front().size(); ++i)
        if (t.front()[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
}

/// Every row of @p t (header first) against the reports @p reports: one row per
/// propagation, in order, each number bit for bit (an empty cell is the JSON's null).
void expect_table_is_the_reports(const table& t, const std::vector<json>& reports, const std::string& what)
{
    std::size_t row = 1;
    for (const auto& r : reports) {
        const auto& props = r.at("propagations");
        for (const auto& p : props) {
            ASSERT_LT(row, t.size()) << what;
            const auto& cells = t[row++];
            EXPECT_EQ(cells.at(column(t, "file")), r.at("provenance").at("input_file").get<std::string>()) << what;
            EXPECT_EQ(cells.at(column(t, "verdict")), r.at("verdict").get<std::string>()) << what;
            EXPECT_EQ(cells.at(column(t, "integrator")), p.at("integrator").get<std::string>()) << what;
            EXPECT_EQ(cells.at(column(t, "interpolant")), p.at("interpolant").get<std::string>()) << what;
            EXPECT_EQ(std::stol(cells.at(column(t, "steps"))), p.at("steps").get<long>()) << what;
            EXPECT_EQ(std::stol(cells.at(column(t, "rhs calls"))), p.at("rhs_calls").get<long>()) << what;
            for (const auto& [state, unit] : std::map<std::string, std::string>{{"r", "DU"}, {"theta", "rad"}, {"u", "VU"}, {"v", "VU"}}) {
                const auto& mse = p.at("mean_square_error").at(state);
                const auto& max = p.at("max_error").at(state).at("value");
                const std::string m = cells.at(column(t, "MSE " + state + " (" + unit + "^2)"));
                const std::string x = cells.at(column(t, "max " + state + " (" + unit + ")"));
                if (mse.is_null()) EXPECT_EQ(m, "") << what;
                else EXPECT_EQ(std::strtod(m.c_str(), nullptr), mse.get<double>()) << what << " MSE " << state << ": " << m;
                if (max.is_null()) EXPECT_EQ(x, "") << what;
                else EXPECT_EQ(std::strtod(x.c_str(), nullptr), max.get<double>()) << what << " max " << state << ": " << x;
            }
        }
    }
    EXPECT_EQ(row, t.size()) << what << ": one row per propagation, no more";
}

class report : public ocpaudit::test::cli_fixture {
protected:
    static std::vector<json> lines(const fs::path& path)
    {
        std::vector<json> out;
        std::istringstream in(slurp(path));
        for (std::string line; std::getline(in, line);) out.push_back(json::parse(line));
        return out;
    }
    [[nodiscard]] std::string quoted(const std::vector<std::string>& files) const
    {
        std::string args;
        for (const auto& f : files) args += "'" + f + "' ";
        return args;
    }
};

const std::string flyby16 = "cases/earth_mars_flyby/flyby_16.h5";
const std::string flyby40 = "cases/earth_mars_flyby/flyby_40.h5";
const std::string rendezvous40 = "cases/earth_mars_rendezvous/rendezvous_40.h5";

TEST_F(report, csv_and_markdown_read_back_to_the_json_reports_numbers)
{
    const std::vector<std::string> files{source(flyby16), source(flyby40), source(rendezvous40)};
    const auto jsonl = m_dir / "reports.jsonl";
    ASSERT_EQ(run("check " + quoted(files) + "--jsonl '" + jsonl.string() + "'").status, 0);
    const auto reports = lines(jsonl);
    const auto csv = m_dir / "r.csv", md = m_dir / "r.md";
    const auto r = run("report " + quoted(files) + "--csv '" + csv.string() + "' --markdown '" + md.string() + "'");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(r.err, "") << "no progress line when stderr is not a terminal";
    expect_table_is_the_reports(parse_csv(slurp(csv)), reports, "csv");
    expect_table_is_the_reports(parse_markdown(slurp(md), "## Mean-square error"), reports, "markdown");
    EXPECT_NE(slurp(md).find("r in DU, theta in rad, u in VU, v in VU"), std::string::npos) << "the units are stated";
}

TEST_F(report, merged_reports_give_the_table_the_audits_give_and_a_file_met_twice_is_counted_once)
{
    const auto shard1 = m_dir / "shard1.jsonl", shard2 = m_dir / "shard2.jsonl", single = m_dir / "one.json";
    ASSERT_EQ(run("check '" + source(flyby16) + "' '" + source(flyby40) + "' --jsonl '" + shard1.string() + "'").status, 0);
    ASSERT_EQ(run("check '" + source(rendezvous40) + "' '" + source(flyby40) + "' --jsonl '" + shard2.string() + "'").status, 0);
    ASSERT_EQ(run("check '" + source(rendezvous40) + "' --json '" + single.string() + "'").status, 0);
    const auto merged = m_dir / "merged.csv", audited = m_dir / "audited.csv";
    const auto r = run("report '" + shard1.string() + "' '" + shard2.string() + "' '" + single.string() + "' --csv '" +
                       merged.string() + "'");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("3 file(s): 3 pass, 0 fail, 0 inconclusive, 0 error; 2 duplicate(s) left out"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("duplicate, left out: " + shard2.string() + ": line 2"), std::string::npos) << r.out;
    ASSERT_EQ(run("report '" + source(flyby16) + "' '" + source(flyby40) + "' '" + source(rendezvous40) + "' --csv '" +
                  audited.string() + "'")
                  .status,
              0);
    auto a = parse_csv(slurp(merged)), b = parse_csv(slurp(audited));
    ASSERT_EQ(a.size(), b.size());
    const std::size_t source_column = column(a, "source"), duplicates_column = column(a, "duplicates");
    for (std::size_t i = 0; i < a.size(); ++i) {
        // NOTE: the provenance columns differ by construction (audited here, read there).
        a[i][source_column] = b[i][source_column] = a[i][duplicates_column] = b[i][duplicates_column] = "";
        EXPECT_EQ(a[i], b[i]) << "row " << i;
    }
}

TEST_F(report, one_bad_input_is_its_own_row_and_the_status_is_the_worst)
{
    const auto bad = m_dir / "bad.h5", not_report = m_dir / "not_a_report.json", named_h5 = m_dir / "report_named.h5";
    std::ofstream(bad) << "not a solution";
    std::ofstream(not_report) << "{\"hello\": 1}\n";
    // NOTE: a report under a solution's name: recognised by its content.
    ASSERT_EQ(run("check '" + source(flyby16) + "' --json '" + named_h5.string() + "'").status, 0);
    const auto csv = m_dir / "r.csv", html = m_dir / "r.html";
    const auto r = run("report '" + bad.string() + "' '" + not_report.string() + "' '" + named_h5.string() + "' '" +
                       source(flyby40) + "' --csv '" + csv.string() + "' --html '" + html.string() + "'");
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    const auto t = parse_csv(slurp(csv));
    ASSERT_GE(t.size(), 3u);
    const std::size_t verdict = column(t, "verdict"), error = column(t, "failing checks or error");
    EXPECT_EQ(t[1][verdict], "error");
    EXPECT_NE(t[1][error].find(bad.string() + ": found"), std::string::npos) << t[1][error];
    EXPECT_EQ(t[2][verdict], "error");
    EXPECT_NE(t[2][error].find("without 'verdict' and 'provenance'"), std::string::npos) << t[2][error];
    EXPECT_EQ(t[3][column(t, "file")], source(flyby16)) << "the report named .h5 was merged";
    EXPECT_EQ(t[3][column(t, "source")], named_h5.string());
    EXPECT_EQ(t.back()[verdict], "pass") << "the good file after the bad ones is audited";
    EXPECT_TRUE(fs::file_size(html) > 0);
}

TEST_F(report, reports_of_runs_with_other_settings_are_flagged_as_not_comparable)
{
    const auto shard = m_dir / "shard.jsonl", md = m_dir / "r.md";
    // NOTE: --samples changes what control_bounds samples, not these files' verdicts.
    ASSERT_EQ(run("check '" + source(flyby16) + "' '" + source(rendezvous40) + "' --samples 8 --jsonl '" + shard.string() + "'")
                  .status,
              0);
    const auto r = run("report '" + shard.string() + "' '" + source(flyby40) + "' --markdown '" + md.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("warning: the files ran with 2 different settings"), std::string::npos) << r.out;
    const std::string text = slurp(md);
    EXPECT_NE(text.find("**The files ran with 2 different settings**"), std::string::npos);
    const auto verdicts = parse_markdown(text, "## Verdicts");
    ASSERT_EQ(verdicts.size(), 4u);
    EXPECT_EQ(verdicts[1][column(verdicts, "settings")], "1");
    EXPECT_EQ(verdicts[3][column(verdicts, "settings")], "2") << "the audited file, the default samples";
    EXPECT_NE(text.find("samples 8;"), std::string::npos);
    EXPECT_EQ(run("report '" + shard.string() + "' --markdown '" + md.string() + "'").out.find("warning"), std::string::npos)
        << "one run's shards: one settings";
}

TEST_F(report, the_time_budget_is_part_of_the_settings_and_an_old_report_has_it_not_recorded)
{
    const auto a = m_dir / "a.json", b = m_dir / "b.json", old = m_dir / "old.json", md = m_dir / "r.md";
    ASSERT_EQ(run("check '" + source(flyby16) + "' --json '" + a.string() + "'").status, 0);
    ASSERT_EQ(run("check '" + source(flyby40) + "' --time-budget 120 --json '" + b.string() + "'").status, 0);
    EXPECT_EQ(json::parse(slurp(a)).at("provenance").at("settings").at("time_budget_s"), 300.0);
    EXPECT_EQ(json::parse(slurp(b)).at("provenance").at("settings").at("time_budget_s"), 120.0);
    // A report of a third file as written before the budget was recorded: the member absent.
    ASSERT_EQ(run("check '" + source(rendezvous40) + "' --json '" + old.string() + "'").status, 0);
    json j = json::parse(slurp(old));
    j["provenance"]["settings"].erase("time_budget_s");
    std::ofstream(old) << j.dump();
    const auto r = run("report '" + a.string() + "' '" + b.string() + "' '" + old.string() + "' --markdown '" +
                       md.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("warning: the files ran with 3 different settings"), std::string::npos) << r.out;
    const std::string text = slurp(md);
    EXPECT_NE(text.find("time budget 300 s;"), std::string::npos) << text;
    EXPECT_NE(text.find("time budget 120 s;"), std::string::npos) << text;
    EXPECT_NE(text.find("time budget not recorded;"), std::string::npos) << text;
}

TEST_F(report, a_failing_file_names_its_checks_and_sets_status_1)
{
    const auto md = m_dir / "r.md";
    const auto r = run("report '" + source("cases/synodic_cycler/ps_cycler_primer_bracket.h5") + "' '" + source(flyby16) +
                       "' --markdown '" + md.string() + "'");
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    const auto verdicts = parse_markdown(slurp(md), "## Verdicts");
    ASSERT_EQ(verdicts.size(), 3u);
    EXPECT_EQ(verdicts[1][1], "fail");
    EXPECT_NE(verdicts[1][2].find("hamiltonian_spread"), std::string::npos) << verdicts[1][2];
}

TEST_F(report, without_an_output_or_with_a_bad_option_it_is_a_usage_error)
{
    auto r = run("report '" + source(flyby16) + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--markdown OUT, --csv OUT or --html OUT"), std::string::npos) << r.err;
    r = run("report '" + source(flyby16) + "' --csv '" + (m_dir / "x.csv").string() + "' --integrators nope");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--integrators 'nope'"), std::string::npos) << r.err;
}

} // namespace
