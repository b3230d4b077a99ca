#include "ocpaudit/reports/report_reader.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace ocpaudit {

namespace {

using nlohmann::json;

/// A number the json renderer wrote; null stands for a non-finite one (NaN here).
double number(const json& j)
{
    return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

check_status status_from(const std::string& where, const std::string& name)
{
    for (const auto s : {check_status::pass, check_status::fail, check_status::inconclusive, check_status::skipped})
        if (name == to_string(s)) return s;
    throw_input_error(where, fmt::format("status '{}'", name), "pass, fail, inconclusive or skipped");
}

/// The state names in the model's order (JSON objects keep no order); the
/// names of @p sample in their stored order for a model this build lacks.
std::vector<std::string> state_names_of(const solution_summary* sol, const json& sample)
{
    if (sol) {
        try {
            return make_model(sol->model, sol->parameters)->state_names();
        } catch (const std::exception&) {
        }
    }
    std::vector<std::string> out;
    for (const auto& [k, v] : sample.items()) out.push_back(k);
    return out;
}

audit_document from_json(const json& j, const std::string& where)
{
    if (!j.is_object() || !j.contains("verdict") || !j.contains("provenance"))
        throw_input_error(where, "JSON without 'verdict' and 'provenance'",
                          "a report of `ocpaudit check --json` or one line of `--jsonl`");
    audit_document doc;
    const json& p = j.at("provenance");
    doc.provenance.ocpaudit_version = p.value("ocpaudit_version", "");
    doc.provenance.input_file = p.value("input_file", "");
    doc.provenance.input_sha256 = p.value("input_sha256", "");
    doc.provenance.case_file = p.value("case_file", "");
    if (p.contains("settings")) {
        const json& s = p.at("settings");
        settings_summary ss;
        for (const auto& i : s.value("integrators", json::array()))
            ss.integrators.push_back({i.value("kind", ""), number(i.value("rel_tol", json())),
                                      number(i.value("abs_tol", json())), number(i.value("max_step", json())),
                                      i.value("node_to_node", true)});
        ss.interpolant = s.value("interpolant", "");
        ss.compared_interpolants = s.value("compared_interpolants", std::vector<std::string>{});
        ss.full_matrix = s.value("full_matrix", false);
        ss.samples_per_interval = s.value("samples_per_interval", 0);
        // NOTE: absent from reports written before it was recorded: not known, not "none".
        ss.time_budget_seconds = s.contains("time_budget_s") ? number(s.at("time_budget_s"))
                                                             : std::numeric_limits<double>::quiet_NaN();
        const json thresholds = s.value("thresholds", json::object());
        for (const auto& [name, value] : thresholds.items())
            ss.thresholds.emplace_back(name, number(value));
        doc.settings = std::move(ss);
    }
    const std::string verdict = j.at("verdict").get<std::string>();
    if (verdict == "error") {
        doc.error = j.value("error", "");
        return doc;
    }
    doc.verdict = status_from(where + ": verdict", verdict);
    doc.interpolant = j.value("interpolant", "");
    for (const auto& c : j.value("checks", json::array()))
        doc.checks.push_back({c.value("name", ""), status_from(where + ": checks", c.value("status", "")),
                              number(c.value("value", json())), number(c.value("threshold", json())),
                              c.value("unit", ""), c.value("where", ""), c.value("detail", "")});
    if (j.contains("solution")) {
        const json& s = j.at("solution");
        solution_summary sol;
        sol.model = s.value("model", "");
        sol.cost = s.value("cost", "");
        sol.producer = s.value("producer", "");
        sol.costates = s.value("costates", "none");
        // NOTE: items() refers to its object, so each one is held for the loop.
        const json parameters = s.value("parameters", json::object());
        const json statics = s.value("static_parameters", json::object());
        for (const auto& [k, v] : parameters.items()) sol.parameters[k] = number(v);
        for (const auto& [k, v] : statics.items())
            sol.static_parameters[k] = number(v);
        for (const auto& ph : s.value("phases", json::array()))
            sol.phases.push_back({ph.value("name", ""), ph.value("nodes", 0L), number(ph.value("t0", json())),
                                  number(ph.value("tf", json())), ph.value("costates", false),
                                  ph.value("hamiltonian", false), ph.value("costates_source", "none"),
                                  ph.value("representation", "")});
        doc.solution = std::move(sol);
    }
    const json props = j.value("propagations", json::array());
    if (!props.empty())
        doc.state_names = state_names_of(doc.solution ? &*doc.solution : nullptr,
                                         props.front().value("mean_square_error", json::object()));
    for (const auto& r : props) {
        propagation_entry e;
        e.phase = r.value("phase", 0);
        e.integrator = r.value("integrator", "");
        e.interpolant = r.value("interpolant", "");
        e.success = r.value("success", false);
        e.message = r.value("message", "");
        e.steps = r.value("steps", 0L);
        e.rhs_calls = r.value("rhs_calls", 0L);
        const json mse = r.value("mean_square_error", json::object()), max = r.value("max_error", json::object());
        for (const auto& n : doc.state_names) {
            if (!mse.contains(n))
                throw_input_error(where + ": propagations", fmt::format("no mean_square_error.{}", n),
                                  "one entry per state of the model");
            e.mean_square_error.push_back(number(mse.at(n)));
            const json m = max.value(n, json::object());
            e.max_error.push_back(number(m.value("value", json())));
            e.max_error_node.push_back(m.value("node", -1));
        }
        doc.propagations.push_back(std::move(e));
    }
    return doc;
}

} // namespace

bool holds_json(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw_input_error(path, "a file that cannot be opened", "a readable solution file or JSON report");
    for (char c; in.get(c);)
        if (c != ' ' && c != '\t' && c != '\n' && c != '\r') return c == '{';
    return false;
}

audit_document parse_report(std::string_view text, const std::string& where)
{
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded())
        throw_input_error(where, "text that is not JSON", "a report of `ocpaudit check --json` or one line of `--jsonl`");
    try {
        return from_json(j, where);
    } catch (const json::exception& e) {
        throw_input_error(where, fmt::format("a report with a member of the wrong type ({})", e.what()),
                          "the members `ocpaudit check --json` writes (README.md, JSON report)");
    }
}

std::vector<audit_document> read_reports(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw_input_error(path, "a file that cannot be opened", "a readable JSON report");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    // NOTE: one indented document (--json) parses whole; JSON Lines (--jsonl) of
    // two reports or more do not, and are read a line at a time.
    if (const json whole = json::parse(text, nullptr, false); !whole.is_discarded()) return {parse_report(text, path)};
    std::vector<audit_document> out;
    std::istringstream lines(text);
    std::size_t number_of_line = 0;
    for (std::string line; std::getline(lines, line);) {
        ++number_of_line;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        out.push_back(parse_report(line, fmt::format("{}: line {}", path, number_of_line)));
    }
    if (out.empty()) throw_input_error(path, "no report", "a JSON report, or JSON Lines of reports");
    return out;
}

} // namespace ocpaudit
