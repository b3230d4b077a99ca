#pragma once
/// @file
/// The rules of docs/solution-format.md about what a solution's data means, in
/// one place. A reader (HDF5 today) produces raw data: what the file holds,
/// checked only as far as reading it safely needs (element types, dataset
/// ranks, sizes against its limits before it allocates); validate_solution
/// checks the rest, with the model the file names. A new importer is a reader
/// of raw data and gets every rule here by calling validate_solution once.
///
/// Every message is "<where>: <piece>: found ..., expected ...", the piece
/// named by its path in the format's layout (docs/solution-format.md), e.g.
/// "sol.h5: /phases/1/states: found (39,4), expected (40,4), one row per time
/// and one column per state of sail2d-polar".

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"

#include <string>

namespace ocpaudit {

/// The one format version this program reads.
inline constexpr int supported_format_version = 1;

/// Checks @p sol as read from the file @p sol.source, in this order (the first
/// broken rule is thrown): the format version; the model, through make_model
/// (a known @model; /parameters exactly the model's, each finite); at least one
/// phase; per phase k: /phases/k/time has N >= 2 finite, strictly increasing
/// entries; states (N, nx), controls (N, nu), optional costates (N, nx),
/// hamiltonian (N), control_multipliers (N, nu), each finite; @names of
/// states, controls and costates present and equal to the model's names (of
/// control_multipliers equal to the control names when present); a mesh, when
/// declared: K >= 1 interval_start_nodes, the first 0, strictly increasing,
/// each below N - 1; then P - 1
/// knots, each delta_v of nx finite entries.
/// @throws input_error "<sol.source>: <piece>: found ..., expected ...".
void validate_solution(const solution& sol);

/// The node-data rules of one phase against @p m, without the names (a phase
/// built in memory declares none): N >= 2 finite strictly increasing times and
/// the shapes and finiteness of every matrix, as validate_solution checks them.
/// @p where prefixes each piece, e.g. "sol.h5: /phases/1" gives
/// "sol.h5: /phases/1/time[3]: found 0.15 after 0.2, expected strictly increasing times".
/// @throws input_error at the first broken rule.
void validate_phase(const phase& ph, const model& m, const std::string& where);

/// @throws input_error "<where>: found 2 (unsupported format version), expected 1, ..."
///         unless @p version is supported_format_version. validate_solution calls it;
///         a reader calls it too, as soon as it has the version, so that a later
///         version's file is refused by its version before anything of its layout.
void check_format_version(long long version, const std::string& where);

/// The format's words for the cost (`minimum-time`, `mayer`) and the knot kinds
/// (`continuous`, `swingby`, `impulse`, `stay`): a reader turns the file's text
/// into the enum with these, so the accepted words and the message live here.
/// @p where names the piece, e.g. "sol.h5: /knots/0/@kind".
/// @throws input_error "<where>: found 'warp', expected 'continuous', 'swingby', 'impulse' or 'stay'".
[[nodiscard]] cost_kind parse_cost_kind(const std::string& text, const std::string& where);
[[nodiscard]] knot_kind parse_knot_kind(const std::string& text, const std::string& where);
/// The words of `/phases/k/mesh/@points`: `lgl`, `lgr`, `lg`, `cgl`, `other`.
[[nodiscard]] mesh_points parse_mesh_points(const std::string& text, const std::string& where);

} // namespace ocpaudit
