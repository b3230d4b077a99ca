// The "markdown" table format: a heading with the counts and the units, the
// verdicts table (file, verdict, failing checks or error, source, duplicates,
// the number of its settings), the settings the files ran with (numbered),
// then the thesis Table 8 rows (file x phase x integrator x interpolant: success,
// steps, right-hand side calls, MSE and max error per state). A cell's '|' is
// written '\|' and a line break a space, so every row stays one line of the
// table; numbers are exact_figure's (they read back to the same double), a
// non-finite one an empty cell.

#include "table_rows.hpp"

namespace ocpaudit {

namespace {

std::string cell(const std::string& text)
{
    std::string out;
    for (const char c : text) {
        if (c == '|') out += "\\|";
        else if (c == '\n' || c == '\r') out += ' ';
        else out += c;
    }
    return out;
}

void write_row(std::string& out, const std::vector<std::string>& cells)
{
    out += "|";
    // NOTE: appended piece by piece: g++ 12 -O3 warns (-Wrestrict, a false positive) on a literal + string.
    for (const auto& c : cells) {
        out += ' ';
        out += cell(c);
        out += " |";
    }
    out += "\n";
}

void write_rule(std::string& out, std::size_t columns)
{
    out += "|";
    for (std::size_t i = 0; i < columns; ++i) out += " --- |";
    out += "\n";
}

} // namespace

std::string render_table_markdown(const mse_table& t)
{
    std::string out;
    auto to = std::back_inserter(out);
    fmt::format_to(to, "# ocpaudit report: {} file(s)\n\n{} pass, {} fail, {} inconclusive, {} error.\n\n",
                   t.files.size(), t.count("pass"), t.count("fail"), t.count("inconclusive"), t.count("error"));
    fmt::format_to(to, "States in canonical units ({}); each MSE in its state's unit squared.\n\n", detail::units_sentence(t));
    const auto settings = t.distinct_settings();
    if (settings.size() > 1)
        fmt::format_to(to, "**The files ran with {} different settings** (column `settings` of the verdicts): their rows "
                           "are not comparable.\n\n",
                       settings.size());
    out += "## Verdicts\n\n";
    write_row(out, {"file", "verdict", "failing checks or error", "source", "duplicates", "settings"});
    write_rule(out, 6);
    for (const auto& f : t.files) {
        const std::size_t n = t.settings_number(f);
        write_row(out, {f.input_file, f.verdict, f.failing, f.source, fmt::format("{}", fmt::join(f.duplicates, "; ")),
                        n ? fmt::format("{}", n) : ""});
    }
    out += "\n## Settings\n\n";
    for (std::size_t i = 0; i < settings.size(); ++i) fmt::format_to(to, "{}. {}\n", i + 1, cell(settings[i]));
    out += "\n## Mean-square error, propagated versus node states (thesis Table 8 form)\n\n";
    auto header = detail::row_head_columns();
    for (auto& c : detail::state_columns(t)) header.push_back(std::move(c));
    write_row(out, header);
    write_rule(out, header.size());
    for (const auto& f : t.files)
        for (const auto& row : detail::file_rows(t, f)) write_row(out, row);
    return out;
}

} // namespace ocpaudit
