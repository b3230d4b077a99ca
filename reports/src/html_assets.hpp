#pragma once
// The charting libraries the HTML report inlines (internal to ocpaudit_reports).
// Defined in a file generated at build time (reports/html/embed_scripts.cmake)
// from reports/html/node_modules, which `npm ci` fills as package-lock.json pins.

#include <string_view>
#include <vector>

namespace ocpaudit::detail {

struct html_script {
    std::string_view name;    ///< the npm package, e.g. "vega-lite"
    std::string_view version; ///< its package.json version
    std::string_view code;    ///< the minified UMD build, without its sourceMappingURL comment
};

/// vega, vega-interpreter, vega-lite, vega-embed, in the order the page must load them.
[[nodiscard]] const std::vector<html_script>& html_scripts();

} // namespace ocpaudit::detail
