#pragma once
/// @file
/// The input file's fingerprint for a report's provenance.

#include <string>

namespace ocpaudit {

/// SHA-256 of a file's bytes, lower-case hex (OpenSSL EVP).
/// @throws input_error when the file cannot be read.
[[nodiscard]] std::string sha256_file(const std::string& path);

} // namespace ocpaudit
