#pragma once
/// @file
/// The report a person reads: the checks table, then the mean-square-error table
/// of propagated versus node states in the form of thesis Table 8.

#include "ocpaudit/reports/report_context.hpp"

#include <ostream>

namespace ocpaudit {

void write_text_report(std::ostream& out, const audit_report& report, const report_context& context);

} // namespace ocpaudit
