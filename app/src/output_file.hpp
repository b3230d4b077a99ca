#pragma once
// Writing what the command line asked for (reports, JSON Lines, converted
// files) so that a path holds either the whole output or what it held before:
// never a half-written report.

#include <functional>
#include <string>

namespace ocpaudit::app {

/// Writes @p text to @p path through a temporary file in the same directory,
/// renamed over @p path once complete; a path that exists and is not a regular
/// file (a terminal, /dev/stdout, a pipe) is written directly.
/// @throws input_error "OPTION PATH: found a file that cannot be written,
///         expected a writable path" (the temporary file removed).
void write_output(const std::string& option, const std::string& path, const std::string& text);

/// Whether write_output could write @p path now (a temporary file made and
/// removed beside it), for a long run to refuse a bad path before it starts.
/// @throws input_error as write_output.
void check_writable(const std::string& option, const std::string& path);

/// The same for a writer that needs a path of its own (the HDF5 writer):
/// @p write is called with the temporary path, which is then renamed.
/// @throws input_error as above, or what @p write throws (the temporary removed).
void write_output_with(const std::string& option, const std::string& path,
                       const std::function<void(const std::string& temporary)>& write);

} // namespace ocpaudit::app
