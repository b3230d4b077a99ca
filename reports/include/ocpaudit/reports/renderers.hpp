#pragma once
/// @file
/// Report formats by name: each renders an audit_document (audit/audit_document.hpp)
/// to text, and reads nothing else. Built in: "text" (the table a person reads:
/// checks, thesis Table 8 errors, Table 5 encounters, chained propagation,
/// Table 6, attribution), "json" (the report a CI reads, README "JSON report"),
/// "jsonl" (the same on one line, JSON Lines; beside json in json_renderer.cpp),
/// "html" (one self-contained page with the plots, html_renderer.cpp) and "junit"
/// (JUnit XML, one testcase per check, junit_renderer.cpp).
///
/// Adding a format: one new file src/<format>_renderer.cpp defining
/// `std::string render_<format>(const audit_document&)`, one line
/// `RENDERER(<format>, <draws plots>, "<what it is>")` in renderer_registry.cpp
/// (plus the file in reports/CMakeLists.txt). The command line's
/// `--report FORMAT=PATH` then offers it. A format that draws plots reads
/// audit_document::plots, which the audit fills only when asked
/// (audit_settings::collect_plot_data); without them it must still render.

#include "ocpaudit/audit/audit_document.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit {

using renderer_function = std::string (*)(const audit_document&);

struct renderer {
    std::string format;      ///< e.g. "json"
    std::string description; ///< one line, for --help
    renderer_function render = nullptr;
    /// Reads audit_document::plots: the audit must run with audit_settings::collect_plot_data.
    bool draws_plots = false;
};

/// Every registered format, in registration order.
[[nodiscard]] const std::vector<renderer>& registered_renderers();

/// The renderer of @p format. @throws input_error naming the known formats.
[[nodiscard]] const renderer& find_renderer(std::string_view format);

/// find_renderer(@p format).render(@p document).
[[nodiscard]] std::string render(std::string_view format, const audit_document& document);

/// JUnit XML of several audits, one <testsuite> each in the order given, under
/// one <testsuites> with the totals (the "junit" format of one document is the
/// same with one suite): a batch's --junit.
[[nodiscard]] std::string render_junit_suites(const std::vector<const audit_document*>& documents);

} // namespace ocpaudit
