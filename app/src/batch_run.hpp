#pragma once
// `ocpaudit check` over many files: the file list, the parallel audits, the
// JSON Lines and the summary table.

#include "check_command.hpp"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace ocpaudit::app {

/// Whether @p options ask for a batch: more than one FILE, a directory,
/// --files-from, --jsonl or --shard.
[[nodiscard]] bool is_batch(const check_options& options);

/// The files of a batch, in the order given: each FILE (a directory expands to
/// its .h5, .hdf5, .mat and .csv files, recursively, in name order), then the
/// lines of --files-from (blank lines skipped); with --shard K/N only those of
/// them whose position i (from 0) has i mod N = K - 1, so that N shards given
/// the same list split it without overlap or gap, in the order given.
/// @throws input_error for a directory or list that cannot be read, an empty
/// batch (before the split: a shard may be empty), or a malformed --shard.
[[nodiscard]] std::vector<std::string> batch_files(const check_options& options);

/// --shard K/N as {K, N}, 1 <= K <= N. @throws input_error naming the option otherwise.
[[nodiscard]] std::pair<std::size_t, std::size_t> parse_shard(const std::string& text);

/// Audits every file of the batch with -j workers, each through a sandboxed
/// reader process of its own (--reader-process: kept, or one child per file). A bad file is its own error report and
/// never stops or changes the others. Writes the summary table to stdout, the
/// reports to --jsonl, a progress line to stderr when it is a terminal.
/// @return the worst status of the files: 2 if any was bad input, else 1 if any
///         failed or was inconclusive, else 0; 2 for a bad batch (no file, an
///         unreadable list, a report option that writes one file's report).
int run_batch(const check_options& options);

} // namespace ocpaudit::app
