// The CSV reader: one header row naming the columns (`time`, the model's state
// and control names, optionally `lambda_<state>` and `hamiltonian`, and a
// `phase` column), then one row per node; a blank line or a change of `phase`
// starts the next phase. The model comes from the problem_statement (the
// parent has checked it); the columns are put in the model's order by name, so
// the solution's @names are the model's. Only what reading needs is checked
// here (the header, the field counts, the numbers, the row limit); the rest is
// validate_solution's, in the parent.

#include "raw_readers.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit::detail {

namespace {

// NOTE: a node row of a few dozen numbers is a few hundred bytes; a longer
// line is not a solution's, and reading it whole would let a hostile file ask
// for any amount of memory.
constexpr std::size_t max_line_bytes = 64 * 1024;
/// Bytes looked at to recognise a CSV file: its header row.
constexpr std::size_t signature_bytes = 4096;

std::string_view trim(std::string_view s)
{
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t");
    return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split(std::string_view line)
{
    std::vector<std::string_view> fields;
    std::size_t begin = 0;
    for (;;) {
        const auto end = line.find(',', begin);
        fields.push_back(trim(line.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin)));
        if (end == std::string_view::npos) return fields;
        begin = end + 1;
    }
}

/// Reads one line (without its '\n' or "\r\n"); false at the end of the file.
class line_reader {
public:
    line_reader(const std::string& path) : m_path(path), m_in(path, std::ios::binary) {}
    [[nodiscard]] bool is_open() const { return m_in.is_open(); }
    [[nodiscard]] long number() const { return m_number; }

    bool next(std::string& line)
    {
        line.clear();
        char c = 0;
        bool any = false;
        while (m_in.get(c)) {
            any = true;
            if (c == '\n') break;
            if (line.size() == max_line_bytes)
                throw_input_error(fmt::format("{}: line {}", m_path, m_number + 1),
                                  fmt::format("a line longer than {} bytes", max_line_bytes), "one node's row");
            line.push_back(c);
        }
        if (!any) return false;
        ++m_number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        // NOTE: a UTF-8 byte order mark, as spreadsheet programs write one.
        if (m_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
        return true;
    }

private:
    std::string m_path;
    std::ifstream m_in;
    long m_number = 0;
};

/// Where each column of the file goes.
struct column {
    enum class kind { time, phase, state, control, costate, hamiltonian } what = kind::time;
    Eigen::Index index = 0; ///< component of states, controls or costates
    std::string name;
};

struct phase_rows {
    std::vector<double> time;
    std::vector<std::vector<double>> states, controls, costates;
    std::vector<double> hamiltonian;
    [[nodiscard]] std::size_t size() const { return time.size(); }
};

class csv_file {
public:
    csv_file(std::string path, const read_limits& limits, const problem_statement& problem)
        : m_path(std::move(path)), m_limits(limits), m_model(make_model(problem.model, problem.parameters))
    {
    }

    solution read()
    {
        line_reader lines(m_path);
        if (!lines.is_open()) throw_input_error(m_path, "a file that cannot be opened", "a readable CSV file");
        std::string line;
        if (!lines.next(line)) throw_input_error(m_path + ": line 1", "an empty file", "a header row naming the columns");
        read_header(line);

        solution sol;
        sol.source = m_path;
        sol.producer = "CSV file";
        phase_rows rows;
        std::optional<long long> phase_value;
        const auto close_phase = [&] {
            if (rows.size() == 0) return;
            if (static_cast<long>(sol.phases.size()) == m_limits.max_phases)
                throw_input_error(fmt::format("{}: line {}", m_path, lines.number()),
                                  fmt::format("more than {} phases", m_limits.max_phases),
                                  "at most read_limits::max_phases");
            sol.phases.push_back(to_phase(rows));
            rows = phase_rows{};
        };
        while (lines.next(line)) {
            if (trim(line).empty()) {
                close_phase();
                continue;
            }
            const auto fields = split(line);
            const auto where = fmt::format("{}: line {}", m_path, lines.number());
            if (fields.size() != m_columns.size())
                throw_input_error(where, fmt::format("{} field(s)", fields.size()),
                                  fmt::format("{}, one per column of the header ({})", m_columns.size(),
                                              fmt::join(header_names(), ",")));
            std::vector<double> values(fields.size());
            for (std::size_t c = 0; c < fields.size(); ++c) values[c] = number(fields[c], where, c);
            if (m_phase_column) {
                const double v = values[*m_phase_column];
                const auto at = fmt::format("{}, column {} (phase)", where, *m_phase_column + 1);
                if (!(v >= 0 && v < 1e15 && v == static_cast<double>(static_cast<long long>(v))))
                    throw_input_error(at, fmt::format("'{}'", fields[*m_phase_column]), "a whole phase number");
                const auto p = static_cast<long long>(v);
                if (phase_value && p < *phase_value)
                    throw_input_error(at, fmt::format("{} after {}", p, *phase_value),
                                      "each phase's rows together, the phases in order");
                if (phase_value && p != *phase_value) close_phase();
                phase_value = p;
            }
            if (static_cast<long>(rows.size()) == m_limits.max_nodes)
                throw_input_error(where, fmt::format("more than {} rows in phase {}", m_limits.max_nodes, sol.phases.size()),
                                  fmt::format("at most {} nodes (read_limits::max_nodes)", m_limits.max_nodes));
            add_row(rows, values);
        }
        close_phase();
        if (sol.phases.empty())
            throw_input_error(m_path + ": line 2", "no node rows after the header", "one row per node");
        return sol;
    }

private:
    std::string m_path;
    read_limits m_limits;
    std::unique_ptr<model> m_model;
    std::vector<column> m_columns;
    std::optional<std::size_t> m_phase_column;
    bool m_costates = false;
    bool m_hamiltonian = false;

    [[nodiscard]] std::vector<std::string> header_names() const
    {
        std::vector<std::string> names;
        for (const auto& c : m_columns) names.push_back(c.name);
        return names;
    }

    [[nodiscard]] std::vector<std::string> known_columns() const
    {
        std::vector<std::string> known{"time", "phase"};
        for (const auto& n : m_model->state_names()) known.push_back(n);
        for (const auto& n : m_model->control_names()) known.push_back(n);
        for (const auto& n : m_model->state_names()) known.push_back("lambda_" + n);
        known.emplace_back("hamiltonian");
        return known;
    }

    void read_header(const std::string& line)
    {
        const auto fields = split(line);
        const auto& xs = m_model->state_names();
        const auto& us = m_model->control_names();
        std::map<std::string, std::size_t> seen;
        for (std::size_t c = 0; c < fields.size(); ++c) {
            const std::string name(fields[c]);
            const auto where = fmt::format("{}: line 1, column {}", m_path, c + 1);
            if (!seen.emplace(name, c).second)
                throw_input_error(where, fmt::format("'{}' again (first in column {})", name, seen[name] + 1),
                                  "each column named once");
            column col;
            col.name = name;
            const auto in = [&](const std::vector<std::string>& list, const std::string& n) {
                return std::find(list.begin(), list.end(), n) - list.begin();
            };
            if (name == "time") {
                col.what = column::kind::time;
            } else if (name == "phase") {
                col.what = column::kind::phase;
                m_phase_column = c;
            } else if (name == "hamiltonian") {
                col.what = column::kind::hamiltonian;
                m_hamiltonian = true;
            } else if (const auto i = in(xs, name); i < static_cast<long>(xs.size())) {
                col.what = column::kind::state;
                col.index = i;
            } else if (const auto j = in(us, name); j < static_cast<long>(us.size())) {
                col.what = column::kind::control;
                col.index = j;
            } else if (const auto l = name.rfind("lambda_", 0) == 0 ? in(xs, name.substr(7)) : static_cast<long>(xs.size());
                       l < static_cast<long>(xs.size())) {
                col.what = column::kind::costate;
                col.index = l;
                m_costates = true;
            } else {
                throw_input_error(where, fmt::format("'{}'", name),
                                  fmt::format("a column of {}: {}", m_model->id(), fmt::join(known_columns(), ", ")));
            }
            m_columns.push_back(std::move(col));
        }
        std::vector<std::string> required{"time"};
        for (const auto& n : xs) required.push_back(n);
        for (const auto& n : us) required.push_back(n);
        if (m_costates)
            for (const auto& n : xs) required.push_back("lambda_" + n);
        for (const auto& n : required) {
            if (seen.count(n) == 0)
                throw_input_error(fmt::format("{}: line 1", m_path), fmt::format("no column '{}'", n),
                                  fmt::format("a column for each of {}{}", fmt::join(required, ", "),
                                              m_costates ? " (the costates all or none)" : ""));
        }
    }

    [[nodiscard]] double number(std::string_view field, const std::string& where, std::size_t c) const
    {
        double value = 0;
        const auto* end = field.data() + field.size();
        // NOTE: std::from_chars reads the shortest round-trip decimal (or any
        // decimal) to the nearest double, as the C++ standard requires, so a
        // file written with 17 significant digits gives back the same bits.
        auto begin = field.data();
        if (begin != end && *begin == '+') ++begin;
        const auto [ptr, ec] = std::from_chars(begin, end, value);
        if (field.empty() || ec != std::errc() || ptr != end)
            throw_input_error(fmt::format("{}, column {} ({})", where, c + 1, m_columns[c].name),
                              fmt::format("'{}'", field), "a number");
        return value;
    }

    void add_row(phase_rows& rows, const std::vector<double>& values) const
    {
        const auto nx = static_cast<std::size_t>(m_model->nx());
        const auto nu = static_cast<std::size_t>(m_model->nu());
        rows.states.emplace_back(nx);
        rows.controls.emplace_back(nu);
        if (m_costates) rows.costates.emplace_back(nx);
        rows.time.push_back(0);
        if (m_hamiltonian) rows.hamiltonian.push_back(0);
        for (std::size_t c = 0; c < values.size(); ++c) {
            const auto& col = m_columns[c];
            const auto i = static_cast<std::size_t>(col.index);
            switch (col.what) {
            case column::kind::time: rows.time.back() = values[c]; break;
            case column::kind::phase: break;
            case column::kind::state: rows.states.back()[i] = values[c]; break;
            case column::kind::control: rows.controls.back()[i] = values[c]; break;
            case column::kind::costate: rows.costates.back()[i] = values[c]; break;
            case column::kind::hamiltonian: rows.hamiltonian.back() = values[c]; break;
            }
        }
    }

    [[nodiscard]] phase to_phase(const phase_rows& rows) const
    {
        const auto n = static_cast<Eigen::Index>(rows.size());
        const auto matrix = [n](const std::vector<std::vector<double>>& r, Eigen::Index cols) {
            Eigen::MatrixXd m(n, cols);
            for (Eigen::Index i = 0; i < n; ++i)
                for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = r[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
            return m;
        };
        phase p;
        p.time = Eigen::Map<const Eigen::VectorXd>(rows.time.data(), n);
        p.states = matrix(rows.states, m_model->nx());
        p.controls = matrix(rows.controls, m_model->nu());
        p.names.states = m_model->state_names();
        p.names.controls = m_model->control_names();
        if (m_costates) {
            p.costates = matrix(rows.costates, m_model->nx());
            p.names.costates = m_model->costate_names();
        }
        if (m_hamiltonian) p.hamiltonian = Eigen::Map<const Eigen::VectorXd>(rows.hamiltonian.data(), n);
        return p;
    }
};

} // namespace

bool recognises_csv(const std::string& path)
{
    // NOTE: the signature is the header row: printable text whose
    // comma-separated fields include `time`. Read with plain I/O, like every
    // signature, before any reader runs.
    std::string head = file_head(path, signature_bytes);
    if (head.rfind("\xEF\xBB\xBF", 0) == 0) head.erase(0, 3);
    const auto end = head.find('\n');
    if (end == std::string::npos && head.size() == signature_bytes) return false;
    std::string_view line(head.data(), end == std::string::npos ? head.size() : end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (std::any_of(line.begin(), line.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 && c != '\t'; }))
        return false;
    const auto fields = split(line);
    return std::find(fields.begin(), fields.end(), std::string_view("time")) != fields.end();
}

solution read_csv(const std::string& path, const read_limits& limits, const problem_statement& problem)
{
    return csv_file(path, limits, problem).read();
}

} // namespace ocpaudit::detail
