#pragma once
/// @file
/// The mean-square-error report across many files (`ocpaudit report`): thesis
/// Table 8 over a sweep, one row per file x phase x integrator x interpolant, with
/// each file's verdict and failing checks, built from audit documents whether they
/// were audited in this run or read back from JSON reports (report_reader.hpp).
/// A file seen twice (the same SHA-256, or the same path when it could not be
/// read) is kept once and the other sources are listed with it.
///
/// Formats by name, as for the audit document (renderers.hpp): "markdown",
/// "csv", "html"; a new one is one file src/table_<format>_renderer.cpp defining
/// `std::string render_table_<format>(const mse_table&)` and one line in
/// src/table_renderer_registry.cpp.

#include "ocpaudit/audit/audit_document.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit {

/// One file of the table.
struct mse_table_file {
    std::string input_file;
    std::string input_sha256; ///< empty when the file could not be read
    std::string source;       ///< "audited", or the report it was read from, e.g. "a.jsonl: line 3"
    std::string verdict;      ///< "pass", "fail", "inconclusive", "error"
    /// The failing checks, inconclusive ones marked " (?)", comma-separated; or the input error.
    std::string failing;
    std::string model;                        ///< empty on an error
    std::vector<std::string> state_names;     ///< this file's, in the model's order
    std::vector<propagation_entry> propagations;
    std::vector<std::string> duplicates;      ///< the sources of the same file left out
    /// What the audit ran with (integrators and tolerances, interpolants,
    /// samples, thresholds) in words; empty when the report does not say.
    std::string settings;
};

struct mse_table {
    /// Every file's states, first seen first, with their units (model_capabilities).
    std::vector<std::string> state_names;
    std::vector<std::string> state_units;
    std::vector<mse_table_file> files;

    /// Adds @p doc, read from @p source; a file already in the table is not added
    /// again but its source is listed in that file's duplicates.
    /// @return false for a duplicate.
    bool add(const audit_document& doc, std::string source);

    /// The exit status of the files: 2 if any is an error, else 1 if any failed or
    /// was inconclusive, else 0.
    [[nodiscard]] int worst_status() const;
    /// How many files have @p verdict.
    [[nodiscard]] std::size_t count(std::string_view verdict) const;
    /// The distinct settings of the files, first seen first: rows of reports
    /// merged from runs with other settings are not comparable, so every
    /// format says when there is more than one.
    [[nodiscard]] std::vector<std::string> distinct_settings() const;
    /// 1 + the index of @p file's settings in distinct_settings() (0: none given).
    [[nodiscard]] std::size_t settings_number(const mse_table_file& file) const;
};

using table_renderer_function = std::string (*)(const mse_table&);

struct table_renderer {
    std::string format;
    std::string description;
    table_renderer_function render = nullptr;
};

[[nodiscard]] const std::vector<table_renderer>& registered_table_renderers();

/// @throws input_error naming the known formats.
[[nodiscard]] std::string render_table(std::string_view format, const mse_table& table);

/// A number as the csv and markdown formats print it: the shortest decimal that
/// reads back to the same double; empty for a non-finite one (a JSON report's null).
[[nodiscard]] std::string exact_figure(double v);

} // namespace ocpaudit
