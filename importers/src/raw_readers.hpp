#pragma once
// Internal: the raw readers, one per file format, chosen by reader_registry.cpp.
// A raw reader turns a file into a core `solution` holding what the file holds,
// checked only as far as reading it safely needs (types, ranks, read_limits); it
// never judges the data's meaning: read_solution calls validate_solution on
// whatever it returns. It may run in the sandboxed child (read_solution).

#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit::detail {

struct raw_reader {
    std::string format;      ///< e.g. "hdf5"
    std::string description; ///< one line, for messages and --help
    /// The file states its model, parameters and cost (format version 1);
    /// otherwise read_solution takes them, and the knot kinds, from the
    /// problem_statement, after checking in the parent that it has them.
    bool states_problem = true;
    /// Whether the file at the path is of this format (its signature), read
    /// without the format's library, so the parent can choose safely.
    bool (*recognises)(const std::string& path) = nullptr;
    /// @p problem: checked complete (a known model with its parameters, a cost)
    /// for a reader that does not state its problem; empty for one that does.
    solution (*read)(const std::string& path, const read_limits& limits, const problem_statement& problem) = nullptr;
};

/// Every reader, in registration order; the first is the default for a file no
/// reader recognises (its own message then says what the file lacks).
[[nodiscard]] const std::vector<raw_reader>& registered_readers();

/// The reader for the file at @p path: the first after the default that
/// recognises it, else the default (whose own check then names the defect).
/// NOTE: the default is asked last because its signature is the most general:
/// a MAT-file version 7.3 is an HDF5 file behind a 512-byte user block.
[[nodiscard]] const raw_reader& reader_for(const std::string& path);

/// Up to the first @p n bytes of the file at @p path (fewer when it is shorter),
/// read with plain POSIX calls (a signature is read before any format's library
/// runs); "" when it cannot be opened or read.
[[nodiscard]] std::string file_head(const std::string& path, std::size_t n);

/// The HDF5 (format version 1) raw reader on an in-memory file image instead of
/// a file, with read_hdf5's checks and messages, @p name standing for the file;
/// for the fuzz target (fuzz/fuzz_hdf5_reader.cpp), which reads no disk.
[[nodiscard]] solution read_hdf5_image(std::string_view image, const std::string& name, const read_limits& limits);

} // namespace ocpaudit::detail
