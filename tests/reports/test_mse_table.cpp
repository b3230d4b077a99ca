// The MSE table of many files (reports/mse_table.hpp) as data: the csv and
// markdown formats read back to the documents' numbers bit for bit (exact_figure
// prints the shortest decimal that reads back to the same double), whatever
// the file names hold (commas, quotes, '|'); a file seen twice is kept once.

#include "ocpaudit/reports/mse_table.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace ocpaudit {
namespace {

audit_document document(const std::string& file, const std::string& sha, double scale)
{
    audit_document doc;
    doc.provenance = {"test", file, sha, ""};
    solution_summary sol;
    sol.model = "sail2d-polar";
    sol.cost = "minimum-time";
    sol.parameters = {{"beta", 0.17}, {"mu", 1.0}};
    doc.solution = sol;
    doc.state_names = {"r", "theta", "u", "v"};
    for (int k = 0; k < 2; ++k) {
        propagation_entry e;
        e.phase = 0;
        e.integrator = k ? "cvode-bdf" : "odeint-rkf78";
        e.interpolant = "lagrange";
        e.success = true;
        e.steps = 27 + k;
        e.rhs_calls = 364 + k;
        // NOTE: values with 17 significant digits and an exact one, a subnormal-free
        // spread of magnitudes; the NaN stands for a JSON null.
        e.mean_square_error = {scale * 5.158859119537826e-26, scale / 3.0, 0.1 + 0.2, k ? std::nan("") : 1e-300};
        e.max_error = {std::sqrt(scale) * 1e-13, 1.0 / 7.0, 2.0, 123456789.0123456789};
        e.max_error_node = {1, 2, 3, 4};
        doc.propagations.push_back(e);
    }
    return doc;
}

/// RFC 4180 fields of @p text, one vector per record.
std::vector<std::vector<std::string>> parse_csv(const std::string& text)
{
    std::vector<std::vector<std::string>> rows(1);
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += text[++i];
            else if (c == '"') quoted = false;
            else field += c;
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            rows.back().push_back(field);
            field.clear();
        } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
            rows.back().push_back(field);
            field.clear();
            rows.emplace_back();
            ++i;
        } else {
            field += c;
        }
    }
    if (rows.back().empty()) rows.pop_back();
    return rows;
}

/// The cells of the markdown table rows after the heading @p heading.
std::vector<std::vector<std::string>> parse_markdown(const std::string& text, const std::string& heading)
{
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text.substr(text.find(heading)));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        if (line.empty() && rows.empty()) continue;
        if (line.empty() || line[0] != '|') break;
        if (line.rfind("| ---", 0) == 0) continue; // the rule under the header
        std::vector<std::string> cells;
        std::string cell;
        for (std::size_t i = 1; i < line.size(); ++i) {
            if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') cell += line[++i];
            else if (line[i] == '|') {
                cells.push_back(cell.substr(1, cell.size() - 2)); // one space either side
                cell.clear();
            } else cell += line[i];
        }
        rows.push_back(cells);
    }
    return rows;
}

double read_number(const std::string& s) { return s.empty() ? std::nan("") : std::strtod(s.c_str(), nullptr); }

/// Bit for bit, NaN equal to NaN (an empty cell is the JSON report's null).
void expect_same(double read, double written, const std::string& what)
{
    if (std::isnan(written)) EXPECT_TRUE(std::isnan(read)) << what;
    else EXPECT_EQ(read, written) << what << ": read back " << fmt::format("{:.17g}", read);
}

class mse_table_formats : public ::testing::Test {
protected:
    void SetUp() override
    {
        m_docs = {document("sweep/a,\"odd\"|name.h5", "aa", 1.0), document("sweep/b.h5", "bb", 7.0)};
        for (const auto& d : m_docs) m_table.add(d, "audited");
        audit_document bad;
        bad.provenance = {"test", "bad.h5", "", ""};
        bad.error = "bad.h5: found a file without an HDF5 signature, expected an HDF5 solution file";
        m_table.add(bad, "audited");
    }
    /// Every numeric cell of @p rows (a header row, then data; the file in
    /// column 0) against the documents.
    void expect_numbers(const std::vector<std::vector<std::string>>& rows)
    {
        ASSERT_EQ(rows.size(), 1u + 2 + 2 + 1) << "header, 2 + 2 propagations, 1 error row";
        const auto& header = rows.front();
        for (std::size_t d = 0; d < m_docs.size(); ++d)
            for (std::size_t k = 0; k < 2; ++k) {
                const auto& row = rows.at(1 + 2 * d + k);
                const auto& e = m_docs[d].propagations[k];
                EXPECT_EQ(row.at(0), m_docs[d].provenance.input_file);
                EXPECT_EQ(row.at(3), e.integrator);
                EXPECT_EQ(std::stol(row.at(6)), e.steps);
                EXPECT_EQ(std::stol(row.at(7)), e.rhs_calls);
                for (std::size_t s = 0; s < 4; ++s) {
                    expect_same(read_number(row.at(8 + s)), e.mean_square_error[s], header.at(8 + s));
                    expect_same(read_number(row.at(12 + s)), e.max_error[s], header.at(12 + s));
                }
            }
        EXPECT_EQ(rows.back().at(0), "bad.h5");
        EXPECT_EQ(rows.back().at(1), "error");
    }

    std::vector<audit_document> m_docs;
    mse_table m_table;
};

TEST_F(mse_table_formats, the_csv_reads_back_to_the_same_numbers)
{
    const auto rows = parse_csv(render_table("csv", m_table));
    expect_numbers(rows);
    EXPECT_EQ(rows.front().at(8), "MSE r (DU^2)") << "units in the header";
    EXPECT_EQ(rows.front().at(13), "max theta (rad)");
    EXPECT_NE(rows.back().at(16).find("HDF5 signature"), std::string::npos) << "the error in its row";
}

TEST_F(mse_table_formats, the_markdown_reads_back_to_the_same_numbers)
{
    const std::string md = render_table("markdown", m_table);
    expect_numbers(parse_markdown(md, "## Mean-square error"));
    const auto verdicts = parse_markdown(md, "## Verdicts");
    ASSERT_EQ(verdicts.size(), 1u + 3);
    EXPECT_EQ(verdicts[3].at(1), "error");
    EXPECT_NE(md.find("r in DU, theta in rad, u in VU, v in VU"), std::string::npos);
}

TEST_F(mse_table_formats, a_file_seen_twice_is_kept_once_with_its_other_source)
{
    EXPECT_FALSE(m_table.add(document("elsewhere/b.h5", "bb", 7.0), "shard.jsonl: line 4"));
    ASSERT_EQ(m_table.files.size(), 3u);
    ASSERT_EQ(m_table.files[1].duplicates.size(), 1u);
    EXPECT_EQ(m_table.files[1].duplicates[0], "shard.jsonl: line 4 (elsewhere/b.h5)");
    EXPECT_EQ(parse_csv(render_table("csv", m_table)).size(), 1u + 2 + 2 + 1) << "not double-counted";
    EXPECT_EQ(m_table.worst_status(), 2);
}

TEST(mse_table, an_unknown_format_names_the_known_ones)
{
    try {
        (void)render_table("pdf", mse_table{});
        FAIL();
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("markdown"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace ocpaudit
