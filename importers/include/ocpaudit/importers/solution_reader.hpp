#pragma once
/// @file
/// Reading solution files (format version 1, docs/solution-format.md).
///
/// HDF5 1.10.8 can crash or hang on malformed files before any check of ours runs,
/// so read_solution() does the HDF5 work in a forked child process under resource
/// limits and a timeout; a crash, hang or exhausted limit there becomes an
/// input_error naming the file. read_solution_in_process() is the unguarded
/// reader (also used by tests on files the tests wrote).
///
/// The HDF5 reader produces raw data: what the file holds, checked as far as
/// reading it safely needs (element types, dataset ranks, the sizes it would
/// allocate against read_limits, links and storage). Both functions then call
/// validate_solution (ocpaudit/core/validate_solution.hpp) once on the result,
/// for every rule about the data's meaning (shapes against the model, names,
/// times, finite values, knot count); read_solution does so in the parent, on
/// the solution it decoded from the child. So a caller of either gets a
/// solution that satisfies docs/solution-format.md, or an input_error.

#include "ocpaudit/core/solution.hpp"

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ocpaudit {

/// Bounds on what a file may declare; sizes beyond them are refused from the
/// dataspace before anything is allocated.
struct read_limits {
    long max_nodes = 1'000'000;      ///< per phase; a larger declared size is refused before reading
    long max_components = 64;        ///< columns of states / controls / costates
    long max_phases = 10'000;
    double timeout_seconds = 20.0;   ///< wall clock for the child
    std::size_t memory_bytes = std::size_t{2} << 30; ///< RLIMIT_AS of the child, above its address space at fork
};

/// What a file that does not state its problem (MAT-files of GPOPS-II and DIDO,
/// CSV) is read and audited against: the model, its parameters and the cost,
/// from a case file (--case) or the command line (--model, --parameter, --cost),
/// and the knot kinds between its phases (continuous where not given). A format
/// version 1 file states all of it itself and is read without it.
struct problem_statement {
    std::string model;                          ///< empty: not given
    std::map<std::string, double> parameters;
    std::optional<cost_kind> cost;
    std::vector<knot_kind> knots;               ///< empty: every knot continuous
    /// Names for a file's unnamed static parameters (GPOPS-II's parameter vector,
    /// read as parameter_1 .. parameter_n), in order: a case's "static_parameters"
    /// or --static-names. Empty: they keep their index names.
    std::vector<std::string> static_names;
    /// Where it came from, for messages, e.g. "--case earth_mars_flyby/case.json".
    std::string origin;
    /// Given by --model / --parameter / --cost: then refused for a file that
    /// states its own problem, rather than silently not used.
    bool from_command_line = false;
};

/// Sandboxed read, then validate_solution: the result, or input_error
/// "<file>: <piece>: found ..., expected ...",
/// e.g. "sol.h5: /phases/0/time[3]: found 1.2 after 1.5, expected strictly increasing times".
/// A crash, hang or exhausted limit of the child is an input_error too:
/// "sol.h5: HDF5 crashed: signal 11 (SIGSEGV) while reading the file; ...",
/// "sol.h5: HDF5 did not finish within 20 s while reading the file; ...".
/// Safe to call from several threads. The child is forked from this process, so
/// a thread inside HDF5 at that instant can leave the child deadlocked: that
/// ends as the timeout error, never as a hang of the caller.
/// @throws input_error for every defect of the file (docs/solution-format.md lists them);
///         std::system_error when no pipe or child process can be made.
[[nodiscard]] solution read_solution(const std::string& path, const read_limits& limits = {});
/// The same for any registered format (HDF5 version 1, MAT, CSV: recognised by
/// its signature, never its name); a file that does not state its problem gets
/// @p problem's model, parameters, cost and knot kinds.
/// @throws input_error as above, and naming what is missing when such a file is
///         read without a model or cost ("... expected --case CASE.json, or
///         --model ID --parameter NAME=VALUE ... --cost minimum-time|mayer").
[[nodiscard]] solution read_solution(const std::string& path, const read_limits& limits,
                                     const problem_statement& problem);

/// Whether a solution_reader_process keeps its child from file to file.
enum class reader_reuse {
    kept,          ///< until a file it does not read cleanly (the default)
    fresh_per_file ///< a fresh child for every file, as read_solution forks one
};

/// Reads many files against one problem statement and one set of limits, with
/// read_solution's checks, results and messages, through one sandboxed reader
/// process kept between files instead of a child per file (a batch's reader:
/// a fork costs more than reading a small file). The process is kept only
/// after a file it read cleanly; after any input error, crash, hang or
/// exhausted limit it is replaced, and a file that fails in a process that had
/// read others is read again in a fresh one, whose answer stands. So a file's
/// result never depends on the files read before it. With
/// reader_reuse::fresh_per_file no process reads two files.
///
/// Every reader process is forked by a supervisor process of this object's,
/// itself forked by start_process() (or the first read), so call that while
/// this process runs one thread: then no reader is ever forked by a process
/// with other threads, whichever thread reads. (A child forked while other
/// threads run inherits any lock one of them held: under GCC 12's
/// AddressSanitizer, whose allocator has no fork handler, it then hangs until
/// the timeout.) Not thread-safe: one per thread.
class solution_reader_process {
public:
    solution_reader_process(const read_limits& limits, const problem_statement& problem,
                            reader_reuse reuse = reader_reuse::kept);
    solution_reader_process(const solution_reader_process&) = delete;
    solution_reader_process& operator=(const solution_reader_process&) = delete;
    ~solution_reader_process();
    /// @throws input_error as read_solution; std::system_error when no socket
    ///         or process can be made.
    [[nodiscard]] solution read(const std::string& path);
    /// Reader processes forked so far (supervisors not counted).
    [[nodiscard]] std::size_t processes_started() const;
    /// Forks the supervisor process now rather than at the first read.
    /// @pre this process runs one thread (before a batch starts its workers).
    /// @throws std::system_error when no socket or process can be made.
    void start_process();

private:
    struct impl;
    std::unique_ptr<impl> m_impl;
};

/// Unguarded read in this process, then validate_solution: same checks and
/// messages as read_solution,
/// but a file that crashes or hangs HDF5 crashes or hangs the caller. On some
/// malformed files (e.g. cve-2020-10812) HDF5 1.10.8 refuses the file cleanly
/// yet crashes later, in its teardown at exit(). Use it only on files this
/// program wrote itself; read_solution for everything else.
/// timeout_seconds and memory_bytes of @p limits are not used here.
[[nodiscard]] solution read_solution_in_process(const std::string& path, const read_limits& limits = {});
[[nodiscard]] solution read_solution_in_process(const std::string& path, const read_limits& limits,
                                                const problem_statement& problem);

/// The registered format of the file at @p path by its signature ("hdf5",
/// "mat", "csv"); "hdf5" (the default, whose reader names the defect) when no
/// reader recognises it.
[[nodiscard]] std::string solution_format(const std::string& path);

} // namespace ocpaudit
