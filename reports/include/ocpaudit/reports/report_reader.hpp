#pragma once
/// @file
/// The JSON report read back (the inverse of the "json" and "jsonl" formats): what
/// `ocpaudit report` merges without auditing again, e.g. the shards of a cluster
/// batch. A report is recognised by content: its first non-blank byte is '{' (no
/// solution format starts so: HDF5 and MAT files have binary or "MATLAB" headers,
/// a CSV file a row of column names).

#include "ocpaudit/audit/audit_document.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit {

/// Whether @p path holds JSON text (its first non-blank byte is '{').
/// @throws input_error when it cannot be opened.
[[nodiscard]] bool holds_json(const std::string& path);

/// One report, the JSON text @p text of `check --json` (or one line of
/// `--jsonl`), as the document it was rendered from: provenance, verdict or
/// error, checks, propagations (state_names in the model's order), solution
/// summary and settings. Plot data and the mission section are not read back.
/// @throws input_error naming @p where when the text is no JSON or no report.
[[nodiscard]] audit_document parse_report(std::string_view text, const std::string& where);

/// The reports of the file @p path: one JSON document (`check --json`), or JSON
/// Lines (`check --jsonl`: one report a line, blank lines skipped). A defect is
/// named by the file and the line. @throws input_error.
[[nodiscard]] std::vector<audit_document> read_reports(const std::string& path);

} // namespace ocpaudit
