#include "ocpaudit/reports/mse_table.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace ocpaudit {

// NOTE: the registration list, one line per format: TABLE_RENDERER(x, description)
// calls `std::string render_table_x(const mse_table&)`, defined in table_x_renderer.cpp.
#define OCPAUDIT_TABLE_RENDERERS(TABLE_RENDERER)                                                                       \
    TABLE_RENDERER(markdown, "Markdown: the verdicts and the Table 8 rows, numbers that read back exactly")            \
    TABLE_RENDERER(csv, "CSV (RFC 4180): one row per file x phase x integrator x interpolant")                        \
    TABLE_RENDERER(html, "one self-contained page: the tables and the MSE of every state across the files")

#define OCPAUDIT_DECLARE_TABLE_RENDERER(x, description) std::string render_table_##x(const mse_table&);
OCPAUDIT_TABLE_RENDERERS(OCPAUDIT_DECLARE_TABLE_RENDERER)
#undef OCPAUDIT_DECLARE_TABLE_RENDERER

const std::vector<table_renderer>& registered_table_renderers()
{
#define OCPAUDIT_MAKE_TABLE_RENDERER(x, description) table_renderer{#x, description, &render_table_##x},
    static const std::vector<table_renderer> all{OCPAUDIT_TABLE_RENDERERS(OCPAUDIT_MAKE_TABLE_RENDERER)};
#undef OCPAUDIT_MAKE_TABLE_RENDERER
    return all;
}

std::string render_table(std::string_view format, const mse_table& table)
{
    std::vector<std::string> known;
    for (const auto& r : registered_table_renderers()) {
        if (r.format == format) return r.render(table);
        known.push_back(r.format);
    }
    throw_input_error(fmt::format("table format '{}'", format), "an unknown format", fmt::format("one of {}", known));
}

} // namespace ocpaudit
