#pragma once
/// @file
/// The report a CI reads. Top level: "verdict" ("pass" | "fail" | "inconclusive"
/// | "error"), "checks" [{name, status, value, threshold, unit, where, detail}],
/// "propagations" [{phase, integrator, interpolant, success, message, steps,
/// rhs_calls, mean_square_error {state: value}, max_error {state: {value, node}}}],
/// "solution" (model, cost, parameters, phases), "provenance" (ocpaudit version,
/// input file and SHA-256, case file, every setting and threshold).
/// Non-finite numbers are written as null.

#include "ocpaudit/reports/report_context.hpp"

#include <string>

namespace ocpaudit {

[[nodiscard]] std::string json_report(const audit_report& report, const report_context& context);
/// The report of a run that stopped on bad input: verdict "error" and the message.
[[nodiscard]] std::string json_error_report(const std::string& message, const report_context& context);

} // namespace ocpaudit
