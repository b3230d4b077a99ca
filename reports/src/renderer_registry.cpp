#include "ocpaudit/reports/renderers.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace ocpaudit {

// NOTE: the registration list, one line per format: RENDERER(x, draws_plots, description)
// calls `std::string render_x(const audit_document&)`, defined in x_renderer.cpp;
// draws_plots: it reads audit_document::plots (renderer::draws_plots).
#define OCPAUDIT_RENDERERS(RENDERER)                                                                                   \
    RENDERER(text, false, "the table a person reads (checks, errors per state, encounters, chained propagation)")     \
    RENDERER(json, false, "the machine-readable report a CI gates on (README.md, JSON report)")                       \
    RENDERER(jsonl, false, "the json report on one line (JSON Lines; a batch's --jsonl writes one per file)")        \
    RENDERER(html, true, "one self-contained page: checks, the plots of every phase, the tables, provenance")          \
    RENDERER(junit, false, "JUnit XML, one testcase per check, for a CI's test results")

#define OCPAUDIT_DECLARE_RENDERER(x, plots, description) std::string render_##x(const audit_document&);
OCPAUDIT_RENDERERS(OCPAUDIT_DECLARE_RENDERER)
#undef OCPAUDIT_DECLARE_RENDERER

const std::vector<renderer>& registered_renderers()
{
#define OCPAUDIT_MAKE_RENDERER(x, plots, description) renderer{#x, description, &render_##x, plots},
    static const std::vector<renderer> all{OCPAUDIT_RENDERERS(OCPAUDIT_MAKE_RENDERER)};
#undef OCPAUDIT_MAKE_RENDERER
    return all;
}

const renderer& find_renderer(std::string_view format)
{
    for (const auto& r : registered_renderers())
        if (r.format == format) return r;
    std::vector<std::string> known;
    for (const auto& r : registered_renderers()) known.push_back(r.format);
    throw_input_error(fmt::format("report format '{}'", format), "an unknown format", fmt::format("one of {}", known));
}

std::string render(std::string_view format, const audit_document& document)
{
    return find_renderer(format).render(document);
}

} // namespace ocpaudit
