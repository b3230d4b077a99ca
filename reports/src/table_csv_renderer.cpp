// The "csv" table format (RFC 4180: a field holding a comma, a quote or a line
// break is quoted, its quotes doubled; lines end in CRLF): one header row, then
// one row per file x phase x integrator x interpolant, or one per file without
// propagations. Every row repeats its file's verdict and failing checks (or
// error), its source, the sources left out as duplicates and the settings it
// ran with, so a spreadsheet can filter on them. Units are in the column names ("MSE r (DU^2)").

#include "table_rows.hpp"

namespace ocpaudit {

namespace {

std::string field(const std::string& text)
{
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string out = "\"";
    for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

void write_row(std::string& out, const std::vector<std::string>& cells)
{
    // NOTE: appended piece by piece: g++ 12 -O3 warns (-Wrestrict, a false positive) on a literal + string.
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i) out += ',';
        out += field(cells[i]);
    }
    out += "\r\n";
}

} // namespace

std::string render_table_csv(const mse_table& t)
{
    std::string out;
    auto header = detail::row_head_columns();
    for (auto& c : detail::state_columns(t)) header.push_back(std::move(c));
    for (const char* c : {"failing checks or error", "source", "duplicates", "settings"}) header.emplace_back(c);
    write_row(out, header);
    for (const auto& f : t.files)
        for (auto row : detail::file_rows(t, f)) {
            row.push_back(f.failing);
            row.push_back(f.source);
            row.push_back(fmt::format("{}", fmt::join(f.duplicates, "; ")));
            row.push_back(f.settings);
            write_row(out, row);
        }
    return out;
}

} // namespace ocpaudit
