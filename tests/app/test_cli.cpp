// The command line as a CI sees it: exit status 0 / 1 / 2, the JSON report,
// and a message naming the file on bad input.

#include "cli_support.hpp"

#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/importers/solution_reader.hpp"
#include "ocpaudit/importers/solution_writer.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <vector>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

using ocpaudit::test::run_result;
using ocpaudit::test::slurp;

class cli : public ocpaudit::test::cli_fixture {};

const std::string flyby16 = "cases/earth_mars_flyby/flyby_16.h5";

TEST_F(cli, help_explains_every_option_and_threshold)
{
    const auto r = run("check --help");
    EXPECT_EQ(r.status, 0);
    for (const char* opt : {"--json", "--html", "--junit", "--case", "--interpolant", "--integrators", "--compare",
                            "--full-matrix", "--rtol",
                            "--atol", "--max-step", "--step-over-nodes", "--samples", "--threshold", "--read-timeout", "--max-nodes",
                            "--reconstruct-costates"})
        EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
    for (const char* name : {"feasibility=", "integrator_agreement=", "control_bounds=", "hamiltonian_spread=",
                             "hamiltonian_zero=", "hamiltonian_file=", "second_order=", "steering_law=", "adjoint=",
                             "costate_reconstruction=", "costate_uncertainty="})
        EXPECT_NE(r.out.find(name), std::string::npos) << name;
}

TEST_F(cli, usage_errors_exit_2)
{
    EXPECT_EQ(run("").status, 2);
    EXPECT_EQ(run("check").status, 2) << "FILE is required";
    EXPECT_EQ(run("check '" + source(flyby16) + "' --no-such-option").status, 2);
    EXPECT_EQ(run("frobnicate").status, 2);
    const auto bad_threshold = run("check '" + source(flyby16) + "' --threshold nonsense=1");
    EXPECT_EQ(bad_threshold.status, 2);
    EXPECT_NE(bad_threshold.err.find("nonsense"), std::string::npos) << bad_threshold.err;
    const auto bad_value = run("check '" + source(flyby16) + "' --threshold feasibility=abc");
    EXPECT_EQ(bad_value.status, 2);
    EXPECT_NE(bad_value.err.find("'abc'"), std::string::npos) << bad_value.err;
    const auto bad_integrator = run("check '" + source(flyby16) + "' --integrators odeint-rkf78,euler");
    EXPECT_EQ(bad_integrator.status, 2);
    EXPECT_NE(bad_integrator.err.find("euler"), std::string::npos) << bad_integrator.err;
}

TEST_F(cli, bundled_reference_passes_with_a_complete_json_report)
{
    const auto json_path = m_dir / "report.json";
    const auto r = run("check '" + source(flyby16) + "' --json '" + json_path.string() + "'");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Mean-square error"), std::string::npos);
    const auto j = nlohmann::json::parse(slurp(json_path));
    EXPECT_EQ(j.at("verdict"), "pass");
    EXPECT_EQ(j.at("checks").size(), 9u) << "the node checks, costate_reconstruction skipped";
    for (const auto& c : j.at("checks")) {
        for (const char* key : {"name", "status", "value", "threshold"}) EXPECT_TRUE(c.contains(key)) << key;
        EXPECT_NE(c.at("status"), "fail") << c.at("name");
    }
    const auto& p = j.at("provenance");
    EXPECT_EQ(p.at("input_sha256").get<std::string>().size(), 64u);
    EXPECT_NE(p.at("input_file").get<std::string>().find("flyby_16.h5"), std::string::npos);
    EXPECT_FALSE(p.at("ocpaudit_version").get<std::string>().empty());
    EXPECT_EQ(p.at("settings").at("integrators").size(), 6u);
    for (const auto& prop : j.at("propagations"))
        for (const char* state : {"r", "theta", "u", "v"}) EXPECT_TRUE(prop.at("mean_square_error").contains(state));
}

TEST_F(cli, shared_sample_passes_when_present)
{
    const fs::path sample = fs::path(OCPAUDIT_SHARED_DIR) / "samples" / "flyby_sample.h5";
    if (!fs::exists(sample)) GTEST_SKIP() << "no " << sample << " (the shared material is optional)";
    const auto json_path = m_dir / "report.json";
    const auto r = run("check '" + sample.string() + "' --json '" + json_path.string() + "'");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    const auto j = nlohmann::json::parse(slurp(json_path));
    EXPECT_EQ(j.at("verdict"), "pass");
    EXPECT_NEAR(j.at("solution").at("phases")[0].at("tf").get<double>(), 2.8494, 5e-5)
        << "the sample's final time (solution-format.md), 0.4535 years";
}

TEST_F(cli, corrupted_solution_exits_1_naming_the_failed_check)
{
    ocpaudit::solution sol = ocpaudit::read_solution_in_process(source(flyby16));
    sol.phases[0].states(6, 0) += 1e-3;
    const auto file = m_dir / "corrupt.h5", json_path = m_dir / "report.json";
    ocpaudit::write_solution(file.string(), sol);
    const auto r = run("check '" + file.string() + "' --json '" + json_path.string() + "'");
    EXPECT_EQ(r.status, 1);
    const auto j = nlohmann::json::parse(slurp(json_path));
    EXPECT_EQ(j.at("verdict"), "fail");
    bool feasibility_failed = false;
    for (const auto& c : j.at("checks"))
        if (c.at("name") == "feasibility") feasibility_failed = c.at("status") == "fail";
    EXPECT_TRUE(feasibility_failed);
}

TEST_F(cli, a_threshold_set_on_the_command_line_decides)
{
    const auto r = run("check '" + source(flyby16) + "' --threshold feasibility=1e-15");
    EXPECT_EQ(r.status, 1) << "re-propagation at rtol 1e-11 cannot land within 1e-15";
    EXPECT_NE(r.out.find("1.000e-15"), std::string::npos) << "the report shows the threshold used";
}

TEST_F(cli, bad_input_exits_2_naming_the_file_and_writes_an_error_report)
{
    const auto missing = run("check '" + (m_dir / "nope.h5").string() + "'");
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("nope.h5"), std::string::npos) << missing.err;

    const auto text = m_dir / "not_hdf5.h5", json_path = m_dir / "report.json";
    std::ofstream(text) << "this is not an HDF5 file\n";
    const auto r = run("check '" + text.string() + "' --json '" + json_path.string() + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("not_hdf5.h5"), std::string::npos) << r.err;
    const auto j = nlohmann::json::parse(slurp(json_path));
    EXPECT_EQ(j.at("verdict"), "error");
    EXPECT_NE(j.at("error").get<std::string>().find("not_hdf5.h5"), std::string::npos);

    EXPECT_EQ(run("check '" + source(flyby16) + "' --json '" + (m_dir / "no/such/dir/r.json").string() + "'").status, 2);
}

TEST_F(cli, report_option_writes_any_registered_format_from_one_document)
{
    const auto json_path = m_dir / "a.json", copy = m_dir / "b.json", text = m_dir / "report.txt";
    const auto r = run("check '" + source(flyby16) + "' --json '" + json_path.string() + "' --report 'json=" +
                       copy.string() + "' --report 'text=" + text.string() + "'");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(slurp(json_path), slurp(copy)) << "--json PATH is --report json=PATH";
    EXPECT_EQ(slurp(text), r.out) << "the text on stdout is the text format";

    const auto unknown = run("check '" + source(flyby16) + "' --report 'pdf=" + (m_dir / "r.pdf").string() + "'");
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("pdf"), std::string::npos) << unknown.err;
    EXPECT_NE(unknown.err.find("json"), std::string::npos) << "names the known formats: " << unknown.err;
    EXPECT_EQ(run("check '" + source(flyby16) + "' --report nonsense").status, 2);

    // an input error writes the error report in every format asked for
    const auto bad = m_dir / "not_hdf5.h5", error_json = m_dir / "error.json";
    std::ofstream(bad) << "this is not an HDF5 file\n";
    EXPECT_EQ(run("check '" + bad.string() + "' --report 'json=" + error_json.string() + "'").status, 2);
    const auto j = nlohmann::json::parse(slurp(error_json));
    EXPECT_EQ(j.at("verdict"), "error");
    EXPECT_TRUE(j.at("provenance").contains("settings")) << "made before the file was read";
}

TEST_F(cli, phases_beyond_the_node_limit_are_refused_before_the_audit)
{
    ocpaudit::solution sol = ocpaudit::read_solution_in_process(source(flyby16));
    ocpaudit::phase& ph = sol.phases[0];
    const Eigen::Index n = 5001;
    ph.time = Eigen::VectorXd::LinSpaced(n, 0.0, 1.0);
    ph.states = Eigen::MatrixXd::Ones(n, 4);
    ph.controls = Eigen::MatrixXd::Zero(n, 1);
    ph.costates.reset();
    ph.hamiltonian.reset();
    const auto file = m_dir / "big.h5";
    ocpaudit::write_solution(file.string(), sol);
    const auto r = run("check '" + file.string() + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("at most 5000 nodes"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("big.h5"), std::string::npos) << r.err;
    // NOTE: linear controls: the read and one 5001-node propagation, without
    // 5001-node Lagrange evaluations too (with them 34-58 s on a loaded machine,
    // which exceeded the 120 s timeout under ctest -j2; linear: 18-30 s).
    EXPECT_EQ(run("check '" + file.string() +
                  "' --max-nodes 5001 --integrators odeint-rkf78 --interpolant linear --compare linear")
                  .status,
              1)
        << "read when allowed; the constant states are not a trajectory, so feasibility fails";
}

TEST_F(cli, steering_without_costates_is_an_input_error)
{
    ocpaudit::solution sol = ocpaudit::read_solution_in_process(source(flyby16));
    sol.phases[0].costates.reset();
    sol.phases[0].hamiltonian.reset();
    const auto file = m_dir / "no_costates.h5";
    ocpaudit::write_solution(file.string(), sol);
    const auto r = run("check '" + file.string() + "' --interpolant steering");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("costates"), std::string::npos) << r.err;
    const auto ok = run("check '" + file.string() + "'");
    EXPECT_EQ(ok.status, 0) << "without costates the Lagrange interpolant is used and costate checks skip\n" << ok.out;
    EXPECT_NE(ok.out.find("skipped"), std::string::npos);
}

TEST_F(cli, reconstruct_costates_fits_them_for_a_primal_only_file_and_says_so)
{
    ocpaudit::solution sol = ocpaudit::read_solution_in_process(source(flyby16));
    sol.phases[0].costates.reset();
    sol.phases[0].hamiltonian.reset();
    const auto file = m_dir / "primal_only.h5";
    ocpaudit::write_solution(file.string(), sol);
    const auto json_path = m_dir / "report.json";
    const auto r = run("check '" + file.string() + "' --reconstruct-costates --json '" + json_path.string() + "'");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("costates: reconstructed"), std::string::npos) << r.out;
    const auto j = nlohmann::json::parse(slurp(json_path));
    EXPECT_EQ(j.at("interpolant"), "lagrange") << "the verdict's interpolant stays a primal-only file's";
    EXPECT_EQ(j.at("solution").at("costates"), "reconstructed");
    EXPECT_EQ(j.at("solution").at("phases").at(0).at("costates_source"), "reconstructed");
    EXPECT_EQ(j.at("solution").at("phases").at(0).at("costates"), false) << "the file has none";
    bool found = false;
    for (const auto& c : j.at("checks")) {
        if (c.at("name") == "costate_reconstruction") {
            found = true;
            EXPECT_EQ(c.at("status"), "pass") << c.dump();
        }
        if (c.at("name") == "steering_law") {
            EXPECT_EQ(c.at("status"), "pass") << c.dump();
            EXPECT_NE(c.at("detail").get<std::string>().find("costates reconstructed"), std::string::npos) << c.dump();
        }
    }
    EXPECT_TRUE(found);
}

TEST_F(cli, case_adds_event_constraints_and_parameter_check)
{
    const auto json_path = m_dir / "report.json";
    const auto r = run("check '" + source(flyby16) + "' --case '" + source("cases/earth_mars_flyby/case.json")
                       + "' --json '" + json_path.string() + "'");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    const auto j = nlohmann::json::parse(slurp(json_path));
    int events = 0;
    bool parameters = false;
    for (const auto& c : j.at("checks")) {
        const auto name = c.at("name").get<std::string>();
        if (name.rfind("event:", 0) == 0) ++events;
        if (name == "case_parameters") parameters = c.at("status") == "pass";
    }
    EXPECT_GE(events, 5) << "r, theta, u, v at t0 and r at tf";
    EXPECT_TRUE(parameters);
}

} // namespace

namespace {

// A report is written whole or not at all (app/src/output_file.hpp): through a
// temporary file beside it, renamed over the path, none left behind; a write
// that fails (a full device) is an input error naming the option and the path.
TEST_F(cli, reports_are_written_whole_through_a_temporary_file_left_nowhere)
{
    const auto dir = m_dir / "out";
    fs::create_directories(dir);
    const auto report = dir / "report.json";
    std::ofstream(report) << std::string(100000, 'x'); // longer than the report: no tail may survive
    const auto r = run("check '" + source(flyby16) + "' --json '" + report.string() + "' --junit '" + (dir / "j.xml").string() + "'");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(slurp(report)).at("verdict"), "pass");
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"j.xml", "report.json"})) << "no temporary file left";

    if (fs::exists("/dev/full")) {
        const auto full = run("check '" + source(flyby16) + "' --json /dev/full");
        EXPECT_EQ(full.status, 2);
        EXPECT_NE(full.err.find("--json /dev/full: found a file that cannot be written"), std::string::npos) << full.err;
    }
    const auto converted = dir / "c.h5";
    EXPECT_EQ(run("convert '" + source(flyby16) + "' '" + converted.string() + "'").status, 0);
    EXPECT_EQ(run("convert '" + source(flyby16) + "' '" + (dir / "no" / "c.h5").string() + "'").status, 2);
    names.clear();
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    EXPECT_EQ(names.size(), 3u) << "the converted file and the two reports, no temporary";
}

} // namespace

namespace {

// Issue 22, item 4: a valid file whose dynamics make every integrator grind (an
// eccentric orbit of radius 1e-3 DU: 14 000 revolutions in the phase, each
// integrator up to its step caps, seconds of work) stops at --time-budget, and
// the audit says so: every check inconclusive, the check time_budget first.
TEST_F(cli, a_file_that_grinds_the_integrators_stops_at_the_time_budget_as_inconclusive)
{
    ocpaudit::solution sol;
    sol.model = "sail2d-polar";
    sol.cost = ocpaudit::cost_kind::mayer;
    sol.parameters = {{"beta", 0.0}, {"mu", 1.0}};
    ocpaudit::phase ph;
    constexpr int n = 16;
    constexpr double a = 1e-3;
    ph.time = ocpaudit::lgl_times(n, 0.0, 2.85);
    ph.states.resize(n, 4);
    const double v = 1.0 / std::sqrt(a);
    for (int i = 0; i < n; ++i) ph.states.row(i) << a, ph.time(i) * v / a, 0.3 * v, v;
    ph.controls = Eigen::MatrixXd::Constant(n, 1, 0.3);
    sol.phases.push_back(ph);
    const auto file = m_dir / "grind.h5";
    ocpaudit::write_solution(file.string(), sol);

    const auto json = m_dir / "grind.json";
    const auto start = std::chrono::steady_clock::now();
    const auto r = run("check '" + file.string() + "' --time-budget 0.3 --json '" + json.string() + "'");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 1) << r.err;
    const auto j = nlohmann::json::parse(slurp(json));
    EXPECT_EQ(j.at("verdict"), "inconclusive");
    const auto& checks = j.at("checks");
    ASSERT_FALSE(checks.empty());
    EXPECT_EQ(checks.front().at("name"), "time_budget");
    EXPECT_EQ(checks.front().at("threshold"), 0.3);
    for (const auto& c : checks) {
        const auto status = c.at("status").get<std::string>();
        EXPECT_TRUE(status == "inconclusive" || status == "skipped") << c.at("name") << ": " << status;
    }
    // NOTE: the integrators look at the clock every 1024 steps and at every
    // output; SUNDIALS's worst interval is its 100 000-step cap (about 0.2 s
    // here). 10 s leaves room for process start, the read and a loaded machine,
    // and is far below the unbounded audit this file would otherwise get.
    EXPECT_LT(seconds, 10.0);
    bool stopped = false;
    for (const auto& p : j.at("propagations"))
        stopped = stopped || p.at("message").get<std::string>().find("time budget of 0.3 s ran out") != std::string::npos;
    EXPECT_TRUE(stopped);
}

TEST_F(cli, a_negative_time_budget_is_a_usage_error)
{
    EXPECT_EQ(run("check '" + source(flyby16) + "' --time-budget -1").status, 2);
}

} // namespace
