#include "ocpaudit/reports/convergence_study.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace ocpaudit {

// NOTE: the registration list, one line per format: CONVERGENCE_RENDERER(x, description)
// calls `std::string render_convergence_x(const convergence_study&)`, in convergence_x_renderer.cpp.
#define OCPAUDIT_CONVERGENCE_RENDERERS(CONVERGENCE_RENDERER)                                                            \
    CONVERGENCE_RENDERER(text, "the table and the rates a person reads")                                              \
    CONVERGENCE_RENDERER(json, "the study as JSON: points, fits with residuals, the limit of tf")                      \
    CONVERGENCE_RENDERER(html, "one self-contained page: the errors and tf against N, the tables")

#define OCPAUDIT_DECLARE_CONVERGENCE_RENDERER(x, description) std::string render_convergence_##x(const convergence_study&);
OCPAUDIT_CONVERGENCE_RENDERERS(OCPAUDIT_DECLARE_CONVERGENCE_RENDERER)
#undef OCPAUDIT_DECLARE_CONVERGENCE_RENDERER

const std::vector<convergence_renderer>& registered_convergence_renderers()
{
#define OCPAUDIT_MAKE_CONVERGENCE_RENDERER(x, description) convergence_renderer{#x, description, &render_convergence_##x},
    static const std::vector<convergence_renderer> all{OCPAUDIT_CONVERGENCE_RENDERERS(OCPAUDIT_MAKE_CONVERGENCE_RENDERER)};
#undef OCPAUDIT_MAKE_CONVERGENCE_RENDERER
    return all;
}

std::string render_convergence(std::string_view format, const convergence_study& study)
{
    std::vector<std::string> known;
    for (const auto& r : registered_convergence_renderers()) {
        if (r.format == format) return r.render(study);
        known.push_back(r.format);
    }
    throw_input_error(fmt::format("convergence format '{}'", format), "an unknown format", fmt::format("one of {}", known));
}

} // namespace ocpaudit
