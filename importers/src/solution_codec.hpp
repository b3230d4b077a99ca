#pragma once
/// @file
/// Byte form of a solution, for the trip from the sandboxed reader child to
/// the parent (CBOR via nlohmann_json; node data as raw float64 byte strings,
/// so the trip is exact). Internal to ocpaudit_importers.

#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <string>

namespace ocpaudit::detail {

[[nodiscard]] std::string encode_solution(const solution& sol);

/// Rebuilds a solution, trusting nothing: every count and size is checked
/// against @p limits, and each byte string against its declared size, before
/// anything is allocated. The result is raw, as the reader sent it: sizes are
/// not compared with one another (validate_solution does that, in the parent).
/// @throws std::invalid_argument saying what is wrong with @p bytes.
[[nodiscard]] solution decode_solution(const std::string& bytes, const read_limits& limits);

} // namespace ocpaudit::detail
