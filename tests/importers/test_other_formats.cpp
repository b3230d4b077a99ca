// The readers of what other optimizers write (importers/src/mat_reader.cpp,
// csv_reader.cpp). Oracle: the committed fixtures hold the very numbers of
// the committed version 1 reference files (tests/importers/fixtures, made by
// make_fixtures.sh: Octave's save -v6 / -v7, matio for v7.3, shortest
// round-trip decimals for CSV), so every number read must equal the
// reference's bit for bit. Bad input must be an input_error naming the file,
// the variable or the line and column, and found versus expected, from the
// in-process and the sandboxed reader alike.

#include "mat_files.hpp"
#include "raw_readers.hpp"
#include "test_files.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <iterator>

namespace ocpaudit::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace fs = std::filesystem;

const fs::path fixtures = OCPAUDIT_FIXTURES_DIR;
const fs::path cases_dir = fs::path(OCPAUDIT_FIXTURES_DIR) / ".." / ".." / ".." / "cases";

problem_statement sail_problem()
{
    problem_statement p;
    p.model = "sail2d-polar";
    p.parameters = {{"beta", 0.17}, {"mu", 1.0}};
    p.cost = cost_kind::minimum_time;
    p.origin = "the test's problem";
    return p;
}

struct fixture {
    std::string file;      ///< in tests/importers/fixtures
    std::string reference; ///< in cases/
    bool costates = true;
    bool hamiltonian = true;
    bool mesh = false; ///< carries the reference's declared mesh (GPOPS-II's output.result.setup.mesh)
};

void PrintTo(const fixture& f, std::ostream* os) { *os << f.file; }

std::vector<fixture> all_fixtures()
{
    std::vector<fixture> out;
    const std::vector<std::pair<std::string, std::string>> refs{
        {"flyby_40", "earth_mars_flyby/flyby_40.h5"},
        {"rendezvous_40", "earth_mars_rendezvous/rendezvous_40.h5"},
        {"ps_rendezvous_mesh_4x20", "earth_mars_rendezvous/ps_rendezvous_mesh_4x20.h5"}};
    for (const auto& [stem, ref] : refs) {
        out.push_back({stem + ".csv", ref});
        if (stem.find("4x20") != std::string::npos) out.push_back({stem + "_phase_column.csv", ref});
        for (const char* v : {"v6", "v7", "v73"}) {
            // GPOPS-II's solution carries no Hamiltonian.
            out.push_back({fmt::format("{}_gpops_{}.mat", stem, v), ref, true, false});
            out.push_back({fmt::format("{}_dido_{}.mat", stem, v), ref});
        }
    }
    // The hp references sampled on a declared LGR mesh (10 intervals of 7 Radau
    // points, 71 nodes): GPOPS-II fixtures only, the mesh as colpoints/fraction.
    for (const auto& [stem, ref] : std::vector<std::pair<std::string, std::string>>{
             {"flyby_hp_10x8_lgr", "earth_mars_flyby/flyby_hp_10x8_lgr.h5"},
             {"rendezvous_hp_10x8_lgr", "earth_mars_rendezvous/rendezvous_hp_10x8_lgr.h5"}})
        for (const char* v : {"v6", "v7", "v73"}) out.push_back({fmt::format("{}_gpops_{}.mat", stem, v), ref, true, false, true});
    return out;
}

class fixture_file : public ::testing::TestWithParam<std::tuple<named_reader, fixture>> {};

TEST_P(fixture_file, holds_exactly_the_numbers_of_its_version_1_reference)
{
    const auto& [r, f] = GetParam();
    read_limits limits;
    problem_statement problem = sail_problem();
    const auto ref = read_solution_in_process((cases_dir / f.reference).string());
    if (ref.knots.size() > 0) problem.knots.assign(ref.knots.size(), knot_kind::continuous);
    const auto path = (fixtures / f.file).string();
    const auto sol = std::string(r.name) == "in_process" ? read_solution_in_process(path, limits, problem)
                                                         : read_solution(path, limits, problem);
    EXPECT_EQ(sol.model, "sail2d-polar");
    EXPECT_EQ(sol.parameters, ref.parameters);
    ASSERT_EQ(sol.phases.size(), ref.phases.size());
    ASSERT_EQ(sol.knots.size(), ref.knots.size());
    for (std::size_t k = 0; k < sol.knots.size(); ++k) {
        EXPECT_EQ(sol.knots[k].kind, ref.knots[k].kind);
    }
    for (std::size_t k = 0; k < sol.phases.size(); ++k) {
        const auto& p = sol.phases[k];
        const auto& q = ref.phases[k];
        ASSERT_EQ(p.nodes(), q.nodes()) << "phase " << k;
        EXPECT_TRUE(p.time == q.time) << "time of phase " << k;
        EXPECT_TRUE(p.states == q.states) << "states of phase " << k;
        EXPECT_TRUE(p.controls == q.controls) << "controls of phase " << k;
        ASSERT_EQ(p.costates.has_value(), f.costates);
        if (f.costates) {
            EXPECT_TRUE(*p.costates == *q.costates) << "costates of phase " << k;
        }
        ASSERT_EQ(p.hamiltonian.has_value(), f.hamiltonian);
        if (f.hamiltonian) {
            EXPECT_TRUE(*p.hamiltonian == *q.hamiltonian) << "hamiltonian of phase " << k;
        }
        if (f.mesh) {
            // The reader's colpoints -> interval starts must be the reference's own mesh.
            ASSERT_TRUE(q.mesh.has_value()) << "phase " << k;
            ASSERT_TRUE(p.mesh.has_value()) << "phase " << k;
            EXPECT_EQ(p.mesh->interval_start_nodes, q.mesh->interval_start_nodes) << "phase " << k;
            EXPECT_EQ(p.mesh->points, q.mesh->points) << "phase " << k;
        } else {
            EXPECT_FALSE(p.mesh.has_value());
        }
    }
}

INSTANTIATE_TEST_SUITE_P(every_fixture, fixture_file,
                         ::testing::Combine(::testing::ValuesIn(both_readers()), ::testing::ValuesIn(all_fixtures())),
                         [](const auto& info) {
                             auto name = std::string(std::get<0>(info.param).name) + "_" + std::get<1>(info.param).file;
                             for (auto& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

TEST(other_formats, recognised_by_signature_not_name)
{
    for (const auto& f : all_fixtures()) {
        const auto format = solution_format((fixtures / f.file).string());
        EXPECT_EQ(format, f.file.ends_with(".csv") ? "csv" : "mat") << f.file;
    }
    // A v7.3 MAT-file is an HDF5 file behind a 512-byte user block: the MAT reader's.
    EXPECT_TRUE(detail::registered_readers().front().recognises((fixtures / "flyby_40_gpops_v73.mat").string()));
    const temp_dir dir;
    const auto renamed = dir.file("flyby.h5");
    fs::copy_file(fixtures / "flyby_40_dido_v7.mat", renamed);
    EXPECT_EQ(solution_format(renamed), "mat");
    EXPECT_EQ(solution_format((cases_dir / "earth_mars_flyby/flyby_40.h5").string()), "hdf5");
}

class other_format_input : public ::testing::TestWithParam<named_reader> {
protected:
    [[nodiscard]] std::string message(const std::string& path, const problem_statement& problem = sail_problem(),
                                      const read_limits& limits = {}) const
    {
        return input_error_message([&] {
            if (std::string(GetParam().name) == "in_process")
                (void)read_solution_in_process(path, limits, problem);
            else
                (void)read_solution(path, limits, problem);
        });
    }
    temp_dir m_dir;
};

void write_text(const std::string& path, const std::string& text)
{
    std::ofstream out(path, std::ios::binary);
    out << text;
}

std::string slurp(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::string csv_header = "time,r,theta,u,v,alpha\n";

TEST_P(other_format_input, a_file_without_a_problem_is_refused_saying_how_to_give_one)
{
    const auto path = (fixtures / "flyby_40_gpops_v7.mat").string();
    const auto m = message(path, problem_statement{});
    EXPECT_THAT(m, StartsWith(path + ": the model: found a mat file"));
    EXPECT_THAT(m, HasSubstr("expected them from --case CASE.json, or --model ID --parameter NAME=VALUE ... --cost minimum-time|mayer"));
    auto no_cost = sail_problem();
    no_cost.cost.reset();
    EXPECT_THAT(message(path, no_cost), HasSubstr(": the cost: found none given"));
    auto unknown = sail_problem();
    unknown.model = "sail9";
    EXPECT_THAT(message(path, unknown), AllOf(StartsWith(path + ": the test's problem: "), HasSubstr("'sail9'")));
    auto missing = sail_problem();
    missing.parameters.erase("beta");
    EXPECT_THAT(message(path, missing), AllOf(HasSubstr("beta"), HasSubstr("--parameter NAME=VALUE")));
}

TEST_P(other_format_input, knot_kinds_must_number_the_junctions)
{
    const auto path = (fixtures / "ps_rendezvous_mesh_4x20.csv").string();
    auto p = sail_problem();
    p.knots = {knot_kind::continuous, knot_kind::swingby};
    EXPECT_THAT(message(path, p), AllOf(StartsWith(path + ": the test's problem: the knot kinds"),
                                        HasSubstr("found 2 kind(s), expected 3, one per junction of the file's 4 phase(s)")));
    p.knots = {knot_kind::continuous, knot_kind::stay, knot_kind::continuous};
    const auto sol = read_solution(path, {}, p);
    EXPECT_EQ(sol.knots[1].kind, knot_kind::stay);
    EXPECT_EQ(sol.knots[0].kind, knot_kind::continuous);
}

TEST_P(other_format_input, a_version_1_file_refuses_a_command_line_model)
{
    const auto path = (cases_dir / "earth_mars_flyby/flyby_40.h5").string();
    auto p = sail_problem();
    p.from_command_line = true;
    EXPECT_THAT(message(path, p), AllOf(StartsWith(path + ": --model/--parameter/--cost"),
                                        HasSubstr("a file that states its own model")));
    p.from_command_line = false; // a case's: the case_parameters check compares it
    EXPECT_NO_THROW((void)read_solution(path, {}, p));
}

TEST_P(other_format_input, mat_with_the_wrong_layout)
{
    const auto path = m_dir.file("other.mat");
    const auto x = mat_double("x", Eigen::MatrixXd::Ones(2, 2));
    const auto y = mat_double("y", Eigen::MatrixXd::Ones(1, 3));
    write_mat(path, MAT_FT_MAT5, {x.get(), y.get()});
    const auto m = message(path);
    EXPECT_THAT(m, StartsWith(path + ": found the variables x, y, expected GPOPS-II's 'output'"));
    EXPECT_THAT(m, HasSubstr("DIDO's 'primal' (primal.nodes, primal.states, primal.controls)"));
}

TEST_P(other_format_input, gpops_struct_missing_state)
{
    const auto path = m_dir.file("no_state.mat");
    auto sol = one_phase_solution();
    auto phases = mat_struct("phase", 1, {"time", "control"});
    mat_set(phases.get(), "time", 0, mat_double("time", sol.phases[0].time));
    mat_set(phases.get(), "control", 0, mat_double("control", sol.phases[0].controls));
    auto solution_var = mat_struct("solution", 1, {"phase"});
    mat_set(solution_var.get(), "phase", 0, std::move(phases));
    auto result = mat_struct("result", 1, {"solution"});
    mat_set(result.get(), "solution", 0, std::move(solution_var));
    auto output = mat_struct("output", 1, {"result"});
    mat_set(output.get(), "result", 0, std::move(result));
    for (const auto version : {MAT_FT_MAT5, MAT_FT_MAT73}) {
        write_mat(path, version, {output.get()});
        EXPECT_THAT(message(path), AllOf(StartsWith(path + ": output.result.solution.phase(1).state: found nothing (the fields: time, control)"),
                                         HasSubstr("expected an N x nx double matrix, one column per state of sail2d-polar (r, theta, u, v)")));
    }
}

TEST_P(other_format_input, gpops_state_of_the_wrong_shape_or_not_finite)
{
    const auto path = m_dir.file("shape.mat");
    auto sol = one_phase_solution();
    sol.phases[0].states = sol.phases[0].states.leftCols(3).eval();
    write_mat(path, MAT_FT_MAT5, {gpops_output(sol).get()});
    EXPECT_THAT(message(path), AllOf(StartsWith(path + ": output.result.solution.phase(1).state: found 16 x 3, expected 16 x 4 (N x nx")));
    sol = one_phase_solution();
    sol.phases[0].controls(4, 0) = std::numeric_limits<double>::quiet_NaN();
    write_mat(path, MAT_FT_MAT73, {gpops_output(sol).get()});
    EXPECT_THAT(message(path), StartsWith(path + ": output.result.solution.phase(1).control(5,1): found nan, expected a finite number"));
}

TEST_P(other_format_input, dido_states_one_column_per_state_is_refused)
{
    const auto path = m_dir.file("dido.mat");
    auto sol = one_phase_solution();
    auto primal = dido_primal(sol);
    mat_set(primal.get(), "states", 0, mat_double("states", sol.phases[0].states)); // N x nx, not DIDO's nx x N
    write_mat(path, MAT_FT_MAT5, {primal.get()});
    EXPECT_THAT(message(path), StartsWith(path + ": primal.states: found 16 x 4, expected 4 x 16 (nx x N, one row per state (r, theta, u, v)"));
}

TEST_P(other_format_input, mat_declaring_1e9_nodes_is_refused_before_reading)
{
    // The Octave -v6 fixture (uncompressed) with primal.nodes declared 1 x 10^9:
    // its dimensions patched, its data left as it was (40 values).
    auto bytes = slurp(fixtures / "flyby_40_dido_v6.mat");
    const std::string dims("\x05\0\0\0\x08\0\0\0\x01\0\0\0\x28\0\0\0", 16);
    const auto at = bytes.find(dims);
    ASSERT_NE(at, std::string::npos) << "the 1 x 40 dimensions of primal.nodes";
    const std::uint32_t huge = 1'000'000'000;
    std::memcpy(bytes.data() + at + 12, &huge, sizeof huge);
    const auto path = m_dir.file("huge.mat");
    write_text(path, bytes);
    EXPECT_THAT(message(path), AllOf(StartsWith(path + ": primal.nodes: found (1,1000000000)"),
                                     HasSubstr("expected at most 1000000 in each dimension (read_limits::max_nodes)")));
}

TEST_P(other_format_input, gpops_mesh_becomes_lgr_intervals)
{
    // GPOPS-II lists each interval's Radau points and the phase's final point
    // once: colpoints (4, 6, 5) over 16 nodes start intervals at 0, 4, 10.
    const auto path = m_dir.file("mesh.mat");
    const auto sol = one_phase_solution();
    for (const auto version : {MAT_FT_MAT5, MAT_FT_MAT73}) {
        write_mat(path, version, {gpops_output(sol, {true, {{4, 6, 5}}}).get()});
        const auto back = read_solution(path, {}, sail_problem());
        ASSERT_TRUE(back.phases[0].mesh.has_value());
        EXPECT_EQ(back.phases[0].mesh->interval_start_nodes, (std::vector<Eigen::Index>{0, 4, 10}));
        EXPECT_EQ(back.phases[0].mesh->points, mesh_points::lgr);
    }
    write_mat(path, MAT_FT_MAT5, {gpops_output(sol, {true, {{4, 6, 6}}}).get()});
    EXPECT_THAT(message(path), AllOf(StartsWith(path + ": output.result.setup.mesh.phase(1).colpoints: found 16 collocation points in all"),
                                     HasSubstr("expected 15 (N - 1 for the 16 times")));
    write_mat(path, MAT_FT_MAT5, {gpops_output(sol, {true, {{4, 0.5, 10.5}}}).get()});
    EXPECT_THAT(message(path), StartsWith(path + ": output.result.setup.mesh.phase(1).colpoints(2): found 0.5, expected a whole number"));
}

TEST_P(other_format_input, gpops_static_parameters_are_read_by_their_index)
{
    // GPOPS-II's output.result.solution.parameter is an unnamed 1 x np vector.
    const auto path = m_dir.file("parameters.mat");
    auto sol = one_phase_solution();
    sol.static_parameters = {{"parameter_1", 0.25}, {"parameter_2", -1.5}};
    for (const auto version : {MAT_FT_MAT5, MAT_FT_MAT73}) {
        write_mat(path, version, {gpops_output(sol).get()});
        EXPECT_EQ(read_solution(path, {}, sail_problem()).static_parameters, sol.static_parameters);
    }
    // Named in order by the case's "static_parameters" or --static-names.
    auto named = sail_problem();
    named.static_names = {"nu_earth", "nu_mars"};
    write_mat(path, MAT_FT_MAT5, {gpops_output(sol).get()});
    const auto back = read_solution(path, {}, named);
    EXPECT_EQ(back.static_parameters, (std::map<std::string, double>{{"nu_earth", 0.25}, {"nu_mars", -1.5}}));
    named.static_names = {"nu_earth"};
    EXPECT_THAT(message(path, named),
                AllOf(StartsWith(path + ": "), HasSubstr("the static parameter names: found 1 name(s) (nu_earth), expected 2, "
                                                          "one per entry of the file's static parameter vector")));
    sol.static_parameters = {{"parameter_1", std::numeric_limits<double>::quiet_NaN()}};
    write_mat(path, MAT_FT_MAT5, {gpops_output(sol).get()});
    EXPECT_THAT(message(path), StartsWith(path + ": output.result.solution.parameter(1,1): found nan, expected a finite number"));
}

TEST_P(other_format_input, gpops_mesh_from_the_last_mesh_history_entry)
{
    // Without output.result.setup.mesh, the mesh of output.meshhistory(end).
    const auto path = m_dir.file("history.mat");
    const auto sol = one_phase_solution();
    auto output = gpops_output(sol);
    const auto history_entry = [](const std::vector<double>& colpoints) {
        Eigen::RowVectorXd points(static_cast<Eigen::Index>(colpoints.size()));
        for (std::size_t j = 0; j < colpoints.size(); ++j) points(static_cast<Eigen::Index>(j)) = colpoints[j];
        auto phase = mat_struct("phase", 1, {"colpoints", "fraction"});
        mat_set(phase.get(), "colpoints", 0, mat_double("colpoints", points));
        mat_set(phase.get(), "fraction", 0,
                mat_double("fraction", Eigen::RowVectorXd::Constant(points.size(), 1.0 / static_cast<double>(points.size()))));
        auto mesh = mat_struct("mesh", 1, {"phase"});
        mat_set(mesh.get(), "phase", 0, std::move(phase));
        return mesh;
    };
    auto history = mat_struct("meshhistory", 2, {"mesh"});
    mat_set(history.get(), "mesh", 0, history_entry({15}));
    mat_set(history.get(), "mesh", 1, history_entry({5, 5, 5}));
    // output gets a second field: rebuild it with both.
    auto with_history = mat_struct("output", 1, {"result", "meshhistory"});
    mat_set(with_history.get(), "result", 0,
            mat_var(Mat_VarDuplicate(Mat_VarGetStructFieldByName(output.get(), "result", 0), 1)));
    mat_set(with_history.get(), "meshhistory", 0, std::move(history));
    for (const auto version : {MAT_FT_MAT5, MAT_FT_MAT73}) {
        write_mat(path, version, {with_history.get()});
        const auto back = read_solution(path, {}, sail_problem());
        ASSERT_TRUE(back.phases[0].mesh.has_value());
        EXPECT_EQ(back.phases[0].mesh->interval_start_nodes, (std::vector<Eigen::Index>{0, 5, 10}))
            << "the last entry's mesh, not the first's";
    }
}

TEST_P(other_format_input, csv_ragged_row)
{
    const auto path = m_dir.file("ragged.csv");
    write_text(path, csv_header + "0,1,0,0,1,0.5\n0.1,1,0.1,0,1\n");
    EXPECT_THAT(message(path), StartsWith(path + ": line 3: found 5 field(s), expected 6, one per column of the header (time,r,theta,u,v,alpha)"));
}

TEST_P(other_format_input, csv_header_naming_an_unknown_column)
{
    const auto path = m_dir.file("unknown.csv");
    write_text(path, "time,r,speed,u,v,alpha\n0,1,0,0,1,0.5\n");
    EXPECT_THAT(message(path), AllOf(StartsWith(path + ": line 1, column 3: found 'speed', expected a column of sail2d-polar: time, phase, r, theta"),
                                     HasSubstr("lambda_v, hamiltonian")));
    write_text(path, "time,r,theta,u,alpha\n0,1,0,0,0.5\n");
    EXPECT_THAT(message(path), StartsWith(path + ": line 1: found no column 'v', expected a column for each of time, r, theta, u, v, alpha"));
    write_text(path, "time,r,theta,u,v,alpha,lambda_r\n0,1,0,0,1,0.5,1\n");
    EXPECT_THAT(message(path), AllOf(StartsWith(path + ": line 1: found no column 'lambda_theta'"), HasSubstr("(the costates all or none)")));
    write_text(path, "time,r,theta,r,u,v,alpha\n");
    EXPECT_THAT(message(path), StartsWith(path + ": line 1, column 4: found 'r' again (first in column 2)"));
}

TEST_P(other_format_input, csv_text_in_a_number_field)
{
    const auto path = m_dir.file("text.csv");
    write_text(path, csv_header + "0,1,0,0,1,0.5\n0.1,1,abc,0,1,0.5\n");
    EXPECT_THAT(message(path), StartsWith(path + ": line 3, column 3 (theta): found 'abc', expected a number"));
    write_text(path, csv_header + "0,1,0,0,1,0.5\n0.1,1,0.1x,0,1,0.5\n");
    EXPECT_THAT(message(path), StartsWith(path + ": line 3, column 3 (theta): found '0.1x', expected a number"));
    write_text(path, csv_header + "0,1,0,0,1,\n");
    EXPECT_THAT(message(path), StartsWith(path + ": line 2, column 6 (alpha): found '', expected a number"));
}

TEST_P(other_format_input, csv_rows_beyond_the_limit_are_refused_while_reading)
{
    const auto path = m_dir.file("long.csv");
    std::string text = csv_header;
    for (int i = 0; i < 12; ++i) text += fmt::format("{},1,{},0,1,0.5\n", 0.1 * i, 0.1 * i);
    write_text(path, text);
    read_limits limits;
    limits.max_nodes = 10;
    EXPECT_THAT(message(path, sail_problem(), limits),
                StartsWith(path + ": line 12: found more than 10 rows in phase 0, expected at most 10 nodes (read_limits::max_nodes)"));
}

TEST_P(other_format_input, csv_phases_out_of_order_and_values_the_audit_refuses)
{
    const auto path = m_dir.file("phases.csv");
    write_text(path, "time,phase,r,theta,u,v,alpha\n0,0,1,0,0,1,0.5\n1,0,1,1,0,1,0.5\n1,1,1,1,0,1,0.5\n2,1,1,2,0,1,0.5\n2,0,1,2,0,1,0.5\n");
    EXPECT_THAT(message(path), StartsWith(path + ": line 6, column 2 (phase): found 0 after 1, expected each phase's rows together"));
    write_text(path, "time,phase,r,theta,u,v,alpha\n0,0.5,1,0,0,1,0.5\n");
    EXPECT_THAT(message(path), StartsWith(path + ": line 2, column 2 (phase): found '0.5', expected a whole phase number"));
    // What reading needs is the reader's; what the numbers mean is validate_solution's.
    write_text(path, csv_header + "0,1,0,0,1,0.5\n0,1,0.1,0,1,0.5\n");
    EXPECT_THAT(message(path), StartsWith(path + ": /phases/0/time[1]: found 0 after 0, expected strictly increasing times"));
    write_text(path, csv_header);
    EXPECT_THAT(message(path), StartsWith(path + ": line 2: found no node rows after the header"));
}

TEST_P(other_format_input, csv_columns_in_any_order_blank_lines_and_crlf)
{
    const auto path = m_dir.file("order.csv");
    write_text(path, "\xEF\xBB\xBF" "alpha, v ,u,theta,r,time\r\n0.5,1,0,0,1,0\r\n0.5,1,0,0.5,1,0.5\r\n\r\n\r\n0.25,1,0,0.5,1,0.5\r\n0.25,1,0,1,1,1\r\n\r\n");
    auto p = sail_problem();
    const auto sol = read_solution(path, {}, p);
    ASSERT_EQ(sol.phases.size(), 2U);
    EXPECT_EQ(sol.phases[1].states(1, 1), 1.0) << "theta, in its model column";
    EXPECT_EQ(sol.phases[1].controls(0, 0), 0.25);
    EXPECT_EQ(sol.knots.size(), 1U);
    EXPECT_EQ(sol.knots[0].kind, knot_kind::continuous) << "knots default to continuous";
}

INSTANTIATE_TEST_SUITE_P(both_readers, other_format_input, ::testing::ValuesIn(both_readers()),
                         [](const auto& info) { return std::string(info.param.name); });

} // namespace
} // namespace ocpaudit::test

namespace ocpaudit::test {
namespace {

std::string bytes_of(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(other_formats_hostile, damaged_mat_files_are_input_errors_of_the_sandboxed_reader)
{
    // matio, like HDF5, may crash or hang on a damaged file; read_solution runs
    // it in the sandboxed child, so every damage ends as an input_error naming
    // the file (a clean refusal, a crash or a timeout), never a crash here.
    const temp_dir dir;
    read_limits limits;
    limits.timeout_seconds = 5;
    for (const char* name : {"flyby_40_gpops_v6.mat", "flyby_40_dido_v7.mat", "flyby_40_gpops_v73.mat"}) {
        const auto original = bytes_of(fixtures / name);
        // Truncated anywhere: always refused (matio alone reads a cut element short).
        for (std::size_t cut = 128; cut < original.size(); cut += original.size() / 7) {
            const auto path = dir.file(fmt::format("cut_{}_{}", cut, name));
            write_text(path, original.substr(0, cut));
            EXPECT_THAT(input_error_message([&] { (void)read_solution(path, limits, sail_problem()); }), StartsWith(path + ": "));
        }
        std::vector<std::string> damaged;
        for (std::size_t at = 136; at < original.size(); at += original.size() / 11) {
            auto flipped = original;
            for (std::size_t i = at; i < std::min(at + 8, flipped.size()); ++i) flipped[i] = static_cast<char>(~flipped[i]);
            damaged.push_back(std::move(flipped));
        }
        for (std::size_t i = 0; i < damaged.size(); ++i) {
            const auto path = dir.file(fmt::format("damaged_{}_{}", i, name));
            write_text(path, damaged[i]);
            // NOTE: a compressed (-v7) element carries zlib's Adler-32 checksum,
            // so any damage is found; in an uncompressed one a flipped byte
            // inside a number's data reads as another number.
            if (std::string(name).find("_v7.") != std::string::npos) {
                EXPECT_THAT(input_error_message([&] { (void)read_solution(path, limits, sail_problem()); }),
                            AllOf(StartsWith(path + ": found compressed element "), HasSubstr("whose zlib stream is damaged")));
                continue;
            }
            try {
                const auto sol = read_solution(path, limits, sail_problem());
                EXPECT_EQ(sol.phases.size(), 1U) << path;
            } catch (const input_error& e) {
                EXPECT_THAT(std::string(e.what()), StartsWith(path + ": ")) << e.what();
            }
        }
    }
}

TEST(other_formats_hostile, a_v73_mat_file_declaring_1e9_nodes_is_refused_before_reading)
{
    // matio's v7.3 file is HDF5: replace primal.nodes by a chunked dataset of
    // MATLAB size 1 x 10^9 (HDF5 (10^9, 1)) that is declared but never written.
    const temp_dir dir;
    const auto path = dir.file("huge73.mat");
    fs::copy_file(fixtures / "flyby_40_dido_v73.mat", path);
    {
        h5_edit e(path);
        e.remove("/primal/nodes");
        const hsize_t dims[2] = {1'000'000'000, 1};
        const hsize_t chunk[2] = {1024, 1};
        const detail::hdf5_handle space(H5Screate_simple(2, dims, nullptr), H5Sclose);
        const detail::hdf5_handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        ASSERT_GE(H5Pset_chunk(dcpl.get(), 2, chunk), 0);
        const detail::hdf5_handle d(H5Dcreate2(e.file(), "/primal/nodes", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                               dcpl.get(), H5P_DEFAULT), H5Dclose);
        ASSERT_TRUE(d.valid());
        const detail::hdf5_handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type.get(), 6);
        const detail::hdf5_handle scalar(H5Screate(H5S_SCALAR), H5Sclose);
        const detail::hdf5_handle a(H5Acreate2(d.get(), "MATLAB_class", type.get(), scalar.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        ASSERT_GE(H5Awrite(a.get(), type.get(), "double"), 0);
    }
    const auto message = input_error_message([&] { (void)read_solution(path, {}, sail_problem()); });
    EXPECT_THAT(message, AllOf(StartsWith(path + ": primal.nodes: found (1,1000000000)"),
                               HasSubstr("expected at most 1000000 in each dimension (read_limits::max_nodes)")));
}

} // namespace
} // namespace ocpaudit::test
