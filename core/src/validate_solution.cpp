#include "ocpaudit/core/validate_solution.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <vector>

namespace ocpaudit {

namespace {

using names = std::vector<std::string>;

/// A member's shape in the layout's notation: (rows) for a vector, (rows,cols) for a matrix.
std::string shape_text(Eigen::Index rows, std::optional<Eigen::Index> cols)
{
    return cols ? fmt::format("({},{})", rows, *cols) : fmt::format("({})", rows);
}

/// A member of a phase or knot: "<where>/<member>", composed only for a message
/// (validate_phase runs on every interpolant's construction).
struct piece {
    const std::string& where;
    const char* member;
    [[nodiscard]] std::string text() const { return where + "/" + member; }
};

/// The first non-finite value in the file's (node, column) order.
void check_finite(const Eigen::Ref<const Eigen::MatrixXd>& values, const piece& at, bool vector)
{
    if (values.allFinite()) return;
    for (Eigen::Index i = 0; i < values.rows(); ++i)
        for (Eigen::Index j = 0; j < values.cols(); ++j)
            if (!std::isfinite(values(i, j)))
                throw_input_error(vector ? fmt::format("{}[{}]", at.text(), i) : fmt::format("{}[{},{}]", at.text(), i, j),
                                  fmt::format("{}", values(i, j)), "a finite number");
}

/// What the names of a matrix must be: the model's, or nothing (a phase built in memory).
struct names_rule {
    const names* wanted = nullptr;  ///< nullptr: names are not checked
    bool required = false;          ///< refused when the file declares none
    const std::string* model_id = nullptr;
};

void check_names(const std::optional<names>& declared, const piece& at, const names_rule& rule)
{
    if (rule.wanted == nullptr) return;
    if (declared && *declared == *rule.wanted) return;
    if (!declared && !rule.required) return;
    const auto where = at.text() + "/@names";
    const auto expected = fmt::format("'{}' (model {}, in this order)", fmt::join(*rule.wanted, ","), *rule.model_id);
    if (!declared) throw_input_error(where, "no such attribute", expected);
    throw_input_error(where, fmt::format("'{}'", fmt::join(*declared, ",")), expected);
}

/// A node matrix of one phase: N rows of @p cols (or a vector of N when @p cols is empty).
void check_member(const Eigen::Ref<const Eigen::MatrixXd>& data, const piece& at, Eigen::Index n,
                  std::optional<Eigen::Index> cols, const char* per_column, const std::string& model_id,
                  const std::optional<names>& declared = std::nullopt, const names_rule& rule = {})
{
    if (data.rows() != n || (cols && data.cols() != *cols)) {
        const std::optional<Eigen::Index> found_cols = cols ? std::optional(data.cols()) : std::nullopt;
        const auto why = cols ? fmt::format("one row per time and one column per {} of {}", per_column, model_id)
                              : std::string("one value per time");
        throw_input_error(at.text(), shape_text(data.rows(), found_cols), fmt::format("{}, {}", shape_text(n, cols), why));
    }
    check_names(declared, at, rule);
    check_finite(data, at, !cols);
}

/// The hp mesh rules (docs/solution-format.md, /phases/k/mesh): K >= 1 interval
/// starts, the first 0, strictly increasing, each below N - 1 (every interval
/// then holds at least two nodes, the last ending at node N - 1).
void check_mesh(const phase_mesh& mesh, Eigen::Index n, const std::string& where)
{
    const auto starts = where + "/mesh/interval_start_nodes";
    const auto& s = mesh.interval_start_nodes;
    if (s.empty()) throw_input_error(starts, "(0)", "at least one interval start (K >= 1), the first 0");
    if (s[0] != 0)
        throw_input_error(starts + "[0]", fmt::format("{}", s[0]), "0: the first interval starts at the first node");
    for (std::size_t j = 1; j < s.size(); ++j) {
        if (s[j] <= s[j - 1])
            throw_input_error(fmt::format("{}[{}]", starts, j), fmt::format("{} after {}", s[j], s[j - 1]),
                              "strictly increasing node indices");
        if (s[j] >= n - 1)
            throw_input_error(fmt::format("{}[{}]", starts, j), fmt::format("{}", s[j]),
                              fmt::format("below {} (N - 1 for {} nodes: the last interval ends at node N - 1)",
                                          n - 1, n));
    }
}

void check_phase(const phase& ph, const model& m, const std::string& where, bool with_names)
{
    const piece time{where, "time"};
    const Eigen::Index n = ph.time.size();
    if (n < 2) throw_input_error(time.text(), fmt::format("{} node(s)", n), "at least 2 nodes");
    check_finite(ph.time, time, true);
    for (Eigen::Index i = 1; i < n; ++i) {
        if (!(ph.time(i) > ph.time(i - 1)))
            throw_input_error(fmt::format("{}[{}]", time.text(), i), fmt::format("{} after {}", ph.time(i), ph.time(i - 1)),
                              "strictly increasing times");
    }
    const auto rule = [&](const names& wanted, bool required) {
        return with_names ? names_rule{&wanted, required, &m.id()} : names_rule{};
    };
    check_member(ph.states, {where, "states"}, n, m.nx(), "state", m.id(), ph.names.states, rule(m.state_names(), true));
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::VectorXd row = ph.states.row(i).transpose();
        if (const auto bad = m.outside_domain(std::span<const double>(row.data(), static_cast<std::size_t>(row.size()))))
            throw_input_error(fmt::format("{}[{}]", piece{where, "states"}.text(), i), bad->found, bad->expected);
    }
    check_member(ph.controls, {where, "controls"}, n, m.nu(), "control", m.id(), ph.names.controls,
                 rule(m.control_names(), true));
    if (ph.costates)
        check_member(*ph.costates, {where, "costates"}, n, m.nx(), "costate", m.id(), ph.names.costates,
                     rule(m.costate_names(), true));
    if (ph.hamiltonian) check_member(*ph.hamiltonian, {where, "hamiltonian"}, n, std::nullopt, "", m.id());
    if (ph.control_multipliers)
        check_member(*ph.control_multipliers, {where, "control_multipliers"}, n, m.nu(), "control", m.id(),
                     ph.names.control_multipliers, rule(m.control_names(), false));
    if (ph.mesh) check_mesh(*ph.mesh, n, where);
}

} // namespace

void check_format_version(long long version, const std::string& where)
{
    if (version != supported_format_version)
        throw_input_error(where, fmt::format("{} (unsupported format version)", version),
                          fmt::format("{}, the version this reader supports", supported_format_version));
}

cost_kind parse_cost_kind(const std::string& text, const std::string& where)
{
    const auto cost = cost_kind_from_string(text);
    if (!cost) throw_input_error(where, fmt::format("'{}'", text), "'minimum-time' or 'mayer'");
    return *cost;
}

knot_kind parse_knot_kind(const std::string& text, const std::string& where)
{
    const auto kind = knot_kind_from_string(text);
    if (!kind) throw_input_error(where, fmt::format("'{}'", text), "'continuous', 'swingby', 'impulse' or 'stay'");
    return *kind;
}

mesh_points parse_mesh_points(const std::string& text, const std::string& where)
{
    const auto points = mesh_points_from_string(text);
    if (!points) throw_input_error(where, fmt::format("'{}'", text), "'lgl', 'lgr', 'lg', 'cgl' or 'other'");
    return *points;
}

void validate_phase(const phase& ph, const model& m, const std::string& where)
{
    check_phase(ph, m, where, false);
}

void validate_solution(const solution& sol)
{
    const auto at = [&](const std::string& piece) { return sol.source + ": " + piece; };
    check_format_version(sol.format_version, at("/@format_version"));
    std::unique_ptr<model> m;
    try {
        m = make_model(sol.model, sol.parameters);
    } catch (const input_error& e) {
        throw input_error(at(e.what()));
    }
    for (const auto& [name, value] : sol.static_parameters) {
        const auto where = at("/static_parameters/@" + name);
        // NOTE: case events name them as variables, so a name must be one.
        const bool identifier = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
                                std::all_of(name.begin(), name.end(), [](char ch) {
                                    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
                                });
        if (!identifier) throw_input_error(where, fmt::format("the name '{}'", name), "a name of letters, digits and _, not starting with a digit");
        if (!std::isfinite(value)) throw_input_error(where, fmt::format("{}", value), "a finite number");
    }
    if (sol.phases.empty()) throw_input_error(at("/phases"), "no phases", "at least one phase group /phases/0");
    for (std::size_t k = 0; k < sol.phases.size(); ++k)
        check_phase(sol.phases[k], *m, at(fmt::format("/phases/{}", k)), true);

    const auto wanted = sol.phases.size() - 1;
    if (sol.knots.size() != wanted)
        throw_input_error(at("/knots"), sol.knots.empty() ? std::string("nothing") : fmt::format("{} member(s)", sol.knots.size()),
                          fmt::format("{} knot group(s), one per junction of {} phase(s)", wanted, sol.phases.size()));
    for (std::size_t k = 0; k < sol.knots.size(); ++k) {
        const auto& dv = sol.knots[k].delta_v;
        if (!dv) continue;
        const auto knot_path = at(fmt::format("/knots/{}", k));
        const piece delta_v{knot_path, "delta_v"};
        if (dv->size() != m->nx())
            throw_input_error(delta_v.text(), shape_text(dv->size(), std::nullopt),
                              fmt::format("{}, one entry per state of {}", shape_text(m->nx(), std::nullopt), m->id()));
        check_finite(*dv, delta_v, true);
    }
}

} // namespace ocpaudit
