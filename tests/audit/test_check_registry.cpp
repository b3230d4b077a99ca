// The check registry is the one list of checks and thresholds: the
// `--threshold` names, the defaults, and README.md's "Checks and thresholds"
// table (parsed here, so the two cannot drift apart).

#include "ocpaudit/audit/check_catalog.hpp"
#include "ocpaudit/checks/audit_settings.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/mission/mission_settings.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace ocpaudit {
namespace {

std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

/// The cells of a markdown table row; `\|` is a pipe inside a cell.
std::vector<std::string> cells_of(const std::string& line)
{
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
            cell += '|';
            ++i;
        } else if (line[i] == '|') {
            cells.push_back(trim(cell));
            cell.clear();
        } else {
            cell += line[i];
        }
    }
    cells.push_back(trim(cell));
    // NOTE: a row starts and ends with '|': drop the empty outer cells.
    if (!cells.empty() && cells.front().empty()) cells.erase(cells.begin());
    if (!cells.empty() && cells.back().empty()) cells.pop_back();
    return cells;
}

/// The `quoted` names of a cell.
std::vector<std::string> code_spans(const std::string& cell)
{
    std::vector<std::string> out;
    for (std::size_t b = cell.find('`'); b != std::string::npos; b = cell.find('`', b)) {
        const std::size_t e = cell.find('`', b + 1);
        if (e == std::string::npos) break;
        out.push_back(cell.substr(b + 1, e - b - 1));
        b = e + 1;
    }
    return out;
}

/// The number a default-threshold cell starts with ("1e-5 (1500 km)" -> 1e-5), or nullopt ("the case's").
std::optional<double> leading_number(const std::string& cell)
{
    const char* begin = cell.c_str();
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) return std::nullopt;
    return v;
}

struct readme_row {
    std::string default_cell;
    std::string reason_cell;
};

/// README.md, or the file the environment's OCPAUDIT_README names (to try a proposed text).
std::string readme_path()
{
    const char* other = std::getenv("OCPAUDIT_README");
    return other && *other ? other : OCPAUDIT_README;
}

/// The rows of README.md's "Checks and thresholds" table, by each name in its first column.
std::map<std::string, readme_row> readme_table()
{
    std::ifstream in(readme_path());
    EXPECT_TRUE(in) << "cannot read " << readme_path();
    std::map<std::string, readme_row> rows;
    std::string line;
    bool in_section = false, in_table = false;
    std::size_t default_column = 0, reason_column = 0;
    while (std::getline(in, line)) {
        if (line.rfind("## ", 0) == 0) {
            in_section = line == "## Checks and thresholds";
            in_table = false;
            continue;
        }
        if (!in_section) continue;
        if (line.rfind('|', 0) != 0) {
            if (in_table) break;
            continue;
        }
        const auto cells = cells_of(line);
        if (!in_table) {
            // the header row: find the columns by name
            for (std::size_t i = 0; i < cells.size(); ++i) {
                if (cells[i] == "default threshold") default_column = i;
                if (cells[i] == "why this default") reason_column = i;
            }
            EXPECT_GT(default_column, 0u) << "no 'default threshold' column: " << line;
            in_table = true;
            continue;
        }
        if (cells.empty() || cells[0].find("---") != std::string::npos) continue;
        for (const auto& name : code_spans(cells[0]))
            rows[name] = {default_column < cells.size() ? cells[default_column] : "",
                          reason_column < cells.size() ? cells[reason_column] : ""};
    }
    return rows;
}

TEST(check_registry, readme_table_lists_every_check_with_its_default)
{
    const auto rows = readme_table();
    ASSERT_FALSE(rows.empty()) << "no table under '## Checks and thresholds' in " << readme_path();
    for (const auto& d : registered_checks()) {
        const auto it = rows.find(d.name);
        if (it == rows.end()) {
            ADD_FAILURE() << "README.md's 'Checks and thresholds' table has no row `" << d.name << "`";
            continue;
        }
        const auto shown = leading_number(it->second.default_cell);
        if (d.default_threshold) {
            ASSERT_TRUE(shown) << d.name << ": the table shows '" << it->second.default_cell << "', the registry "
                               << *d.default_threshold;
            EXPECT_EQ(*shown, *d.default_threshold) << d.name << ": '" << it->second.default_cell << "'";
        } else {
            EXPECT_FALSE(shown) << d.name << " has no default in the registry, the table shows '"
                                << it->second.default_cell << "'";
        }
        for (const auto& t : d.thresholds) {
            const auto row = rows.find(t.name);
            if (row == rows.end()) {
                ADD_FAILURE() << "README.md's table has no row `" << t.name << "` (a threshold of " << d.name << ")";
                continue;
            }
            const auto value = leading_number(row->second.default_cell);
            ASSERT_TRUE(value) << t.name << ": '" << row->second.default_cell << "'";
            EXPECT_EQ(*value, t.default_value) << t.name;
        }
    }
    // and no row the registry does not know (a check removed or renamed)
    for (const auto& [name, row] : rows) {
        bool known = false;
        for (const auto& d : registered_checks()) {
            known = known || d.name == name;
            for (const auto& t : d.thresholds) known = known || t.name == name;
        }
        EXPECT_TRUE(known) << "README.md's table lists `" << name << "`, which no registry has";
    }
}

TEST(check_registry, every_check_has_a_unit_reason_and_every_node_check_runs)
{
    for (const auto& d : registered_checks()) {
        EXPECT_FALSE(d.reason.empty()) << d.name;
        EXPECT_EQ(d.reason.find('\n'), std::string::npos) << d.name << ": one line";
    }
    for (const auto& d : node_checks()) {
        EXPECT_NE(d.run, nullptr) << d.name;
        ASSERT_FALSE(d.thresholds.empty()) << d.name;
        EXPECT_EQ(d.thresholds.front().name, d.name) << "a node check's own threshold comes first, named as it";
        ASSERT_TRUE(d.default_threshold) << d.name;
        EXPECT_EQ(*d.default_threshold, d.thresholds.front().default_value) << d.name;
    }
    for (const auto& d : mission_check_definitions()) EXPECT_EQ(d.run, nullptr) << d.name << " is the mission's";
}

TEST(check_registry, threshold_names_and_defaults_come_from_it)
{
    std::vector<std::string> names;
    for (const auto& t : registered_thresholds()) names.push_back(t.name);
    EXPECT_EQ(threshold_names(), names);
    // NOTE: the names case files and scripts already use, in the --help order.
    EXPECT_EQ(names, (std::vector<std::string>{"feasibility", "integrator_agreement", "control_bounds",
                                               "costate_reconstruction", "costate_uncertainty", "hamiltonian_spread", "hamiltonian_zero", "hamiltonian_file",
                                               "second_order", "steering_law", "adjoint"}));
    const audit_thresholds defaults;
    for (const auto& t : registered_thresholds()) {
        EXPECT_EQ(get_threshold(defaults, t.name), t.default_value) << t.name;
        audit_thresholds changed;
        set_threshold(changed, t.name, 42.0);
        EXPECT_EQ(get_threshold(changed, t.name), 42.0) << t.name;
        for (const auto& other : registered_thresholds()) {
            if (other.name != t.name) {
                EXPECT_EQ(get_threshold(changed, other.name), other.default_value) << other.name;
            }
        }
    }
    EXPECT_EQ(get_threshold(defaults, "steering_law"), defaults.steering_law_deg);
    audit_thresholds t;
    EXPECT_THROW(set_threshold(t, "swingby:0:vinf", 1.0), input_error) << "mission tolerances are the case's";
    EXPECT_THROW((void)get_threshold(t, "nonsense"), input_error);
}

TEST(check_registry, mission_defaults_are_the_mission_settings)
{
    const mission_settings m = default_mission_settings();
    const auto default_of = [](const std::string& name) {
        const auto* d = find_check_definition(name);
        EXPECT_NE(d, nullptr) << name;
        return d && d->default_threshold ? *d->default_threshold : -1.0;
    };
    EXPECT_EQ(default_of("swingby:0:position"), m.position_tolerance);
    EXPECT_EQ(default_of("swingby:3:time"), m.time_tolerance);
    EXPECT_EQ(default_of("swingby:12:vinf"), m.vinf_tolerance);
    EXPECT_EQ(default_of("continuous:1:state"), m.state_tolerance);
    EXPECT_EQ(default_of("stay:0:arrival"), m.position_tolerance);
    EXPECT_EQ(default_of("swingby:0:periapsis"), periapsis_limits{}.rp_min);
}

TEST(check_registry, names_match_their_patterns_only)
{
    EXPECT_TRUE(matches_check_name("swingby:<k>:vinf", "swingby:0:vinf"));
    EXPECT_TRUE(matches_check_name("swingby:<k>:vinf", "swingby:17:vinf"));
    EXPECT_FALSE(matches_check_name("swingby:<k>:vinf", "swingby::vinf"));
    EXPECT_FALSE(matches_check_name("swingby:<k>:vinf", "swingby:x:vinf"));
    EXPECT_FALSE(matches_check_name("swingby:<k>:vinf", "swingby:0:vinf:propagated"));
    EXPECT_TRUE(matches_check_name("event:<name>", "event:r_f"));
    EXPECT_FALSE(matches_check_name("event:<name>", "event:r_f:propagated"));
    EXPECT_TRUE(matches_check_name("event:<name>:propagated", "event:r_f:propagated"));
    EXPECT_TRUE(matches_check_name("<kind>:<k>", "impulse:2"));
    EXPECT_EQ(find_check_definition("feasibility")->name, "feasibility");
    EXPECT_EQ(find_check_definition("stay:1")->name, "<kind>:<k>");
    EXPECT_EQ(find_check_definition("event:earth_phase_cos:propagated")->name, "event:<name>:propagated");
    EXPECT_EQ(find_check_definition("no_such_check"), nullptr);
}

} // namespace
} // namespace ocpaudit
