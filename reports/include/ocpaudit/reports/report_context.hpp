#pragma once
/// @file
/// What a report says besides the audit itself: provenance and extra checks
/// (a case's event constraints) computed outside run_audit.

#include "ocpaudit/checks/audit.hpp"
#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/mission/mission_audit.hpp"

#include <string>
#include <vector>

namespace ocpaudit {

struct report_context {
    std::string version;            ///< ocpaudit version
    std::string input_file;
    std::string input_sha256;       ///< hex
    std::string case_file;          ///< empty without --case
    const solution* sol = nullptr;
    const audit_settings* settings = nullptr;
    const mission_audit* mission = nullptr; ///< knots, encounters, chained propagation
};

/// SHA-256 of a file's bytes, lower-case hex (OpenSSL EVP).
/// @throws input_error when the file cannot be read.
[[nodiscard]] std::string sha256_file(const std::string& path);

} // namespace ocpaudit
