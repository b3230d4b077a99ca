// The command line on what other optimizers write (issue 18): a GPOPS-II, DIDO
// or CSV file of a reference solution gets exactly the verdict, checks and
// figures of a version 1 file holding the same numbers. Oracle: that version 1
// file, made here from the committed reference by leaving out what the layout
// cannot carry (GPOPS-II: the Hamiltonian; all three: phase names); the two
// JSON reports' "checks" and "propagations" must be equal byte for byte.

#include "cli_support.hpp"

#include "ocpaudit/importers/solution_reader.hpp"
#include "ocpaudit/importers/solution_writer.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using ocpaudit::solution;

/// @p text with every @p path replaced by "<file>".
std::string without(std::string text, const std::string& path)
{
    for (auto at = text.find(path); at != std::string::npos; at = text.find(path, at)) text.replace(at, path.size(), "<file>");
    return text;
}

using ocpaudit::test::run_result;
using ocpaudit::test::slurp;

class formats : public ocpaudit::test::cli_fixture {
protected:
    /// The reference's numbers as a version 1 file, without what @p layout lacks.
    std::string same_numbers(const std::string& reference, bool hamiltonian) const
    {
        solution sol = ocpaudit::read_solution(source(reference));
        for (auto& p : sol.phases) {
            p.name.clear();
            p.control_multipliers.reset();
            if (!hamiltonian) p.hamiltonian.reset();
        }
        const auto path = (m_dir / "same_numbers.h5").string();
        ocpaudit::write_solution(path, sol);
        return path;
    }

    /// Runs check on both files with @p options; expects equal verdicts, checks and propagations
    /// (and, for @p declared_mesh, every phase interpolated per interval of the declared mesh in both).
    void expect_same_report(const std::string& file, const std::string& v1, const std::string& options,
                            bool declared_mesh = false) const
    {
        const auto a = m_dir / "a.json", b = m_dir / "b.json";
        const auto ra = run("check '" + file + "' " + options + " --json '" + a.string() + "'");
        const auto rb = run("check '" + v1 + "' " + options + " --json '" + b.string() + "'");
        ASSERT_TRUE(ra.status == 0 || ra.status == 1) << ra.err;
        EXPECT_EQ(ra.status, rb.status) << ra.err << rb.err;
        const auto ja = nlohmann::json::parse(slurp(a));
        const auto jb = nlohmann::json::parse(slurp(b));
        EXPECT_EQ(ja.at("verdict"), jb.at("verdict"));
        // NOTE: case_parameters names the file it judged; nothing else may differ.
        EXPECT_EQ(without(ja.at("checks").dump(), file), without(jb.at("checks").dump(), v1)) << file;
        EXPECT_EQ(ja.at("propagations").dump(), jb.at("propagations").dump()) << file;
        EXPECT_GE(ja.at("checks").size(), 8U);
        if (declared_mesh) {
            for (const auto* j : {&ja, &jb}) {
                const auto& phases = j->at("solution").at("phases");
                ASSERT_FALSE(phases.empty());
                for (const auto& p : phases) {
                    const auto representation = p.at("representation").get<std::string>();
                    EXPECT_NE(representation.find("declared mesh"), std::string::npos) << file << ": " << representation;
                    EXPECT_NE(representation.find("10 intervals of LGR nodes"), std::string::npos) << file << ": " << representation;
                }
            }
            EXPECT_EQ(ja.at("solution").at("phases").dump(), jb.at("solution").at("phases").dump()) << file;
        }
    }
};

struct fixture {
    std::string file;
    std::string reference;
    std::string case_file;
    bool hamiltonian = true;
    bool declared_mesh = false; ///< the phases are interpolated per interval of the file's declared mesh
};

std::vector<fixture> all_fixtures()
{
    std::vector<fixture> out;
    const std::vector<std::tuple<std::string, std::string, std::string>> refs{
        {"flyby_40", "cases/earth_mars_flyby/flyby_40.h5", "cases/earth_mars_flyby/case.json"},
        {"rendezvous_40", "cases/earth_mars_rendezvous/rendezvous_40.h5", "cases/earth_mars_rendezvous/case.json"},
        {"ps_rendezvous_mesh_4x20", "cases/earth_mars_rendezvous/ps_rendezvous_mesh_4x20.h5",
         "cases/earth_mars_rendezvous/case.json"}};
    for (const auto& [stem, ref, case_file] : refs) {
        const std::string dir = "tests/importers/fixtures/";
        out.push_back({dir + stem + ".csv", ref, case_file});
        if (stem.find("4x20") != std::string::npos) out.push_back({dir + stem + "_phase_column.csv", ref, case_file});
        for (const std::string v : {"v6", "v7", "v73"}) {
            out.push_back({dir + stem + "_gpops_" + v + ".mat", ref, case_file, false});
            out.push_back({dir + stem + "_dido_" + v + ".mat", ref, case_file});
        }
    }
    // GPOPS-II files of the hp references on a declared LGR mesh, the mesh in
    // output.result.setup.mesh: the version 1 file keeps the reference's /phases/0/mesh.
    const std::vector<std::tuple<std::string, std::string, std::string>> hp{
        {"flyby_hp_10x8_lgr", "cases/earth_mars_flyby/flyby_hp_10x8_lgr.h5", "cases/earth_mars_flyby/case.json"},
        {"rendezvous_hp_10x8_lgr", "cases/earth_mars_rendezvous/rendezvous_hp_10x8_lgr.h5",
         "cases/earth_mars_rendezvous/case.json"}};
    for (const auto& [stem, ref, case_file] : hp)
        for (const std::string v : {"v6", "v7", "v73"})
            out.push_back({"tests/importers/fixtures/" + stem + "_gpops_" + v + ".mat", ref, case_file, false, true});
    return out;
}

class fixture_report : public formats, public ::testing::WithParamInterface<fixture> {
protected:
    void SetUp() override { formats::SetUp(); }
    void TearDown() override { formats::TearDown(); }
};

TEST_P(fixture_report, equals_the_version_1_file_of_the_same_numbers)
{
    const auto& f = GetParam();
    expect_same_report(source(f.file), same_numbers(f.reference, f.hamiltonian), "--case '" + source(f.case_file) + "'",
                       f.declared_mesh);
}

INSTANTIATE_TEST_SUITE_P(every_fixture, fixture_report, ::testing::ValuesIn(all_fixtures()), [](const auto& info) {
    auto name = fs::path(info.param.file).filename().string();
    for (auto& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
});

TEST_F(formats, model_options_audit_a_csv_file_like_its_version_1_file)
{
    const auto csv = source("tests/importers/fixtures/flyby_40.csv");
    const auto v1 = same_numbers("cases/earth_mars_flyby/flyby_40.h5", true);
    const auto a = m_dir / "a.json", b = m_dir / "b.json";
    const auto ra = run("check '" + csv + "' --model sail2d-polar --parameter beta=0.17 --parameter mu=1 --cost minimum-time --json '" + a.string() + "'");
    const auto rb = run("check '" + v1 + "' --json '" + b.string() + "'");
    EXPECT_EQ(ra.status, 0) << ra.err;
    EXPECT_EQ(rb.status, 0) << rb.err;
    EXPECT_EQ(nlohmann::json::parse(slurp(a)).at("checks").dump(), nlohmann::json::parse(slurp(b)).at("checks").dump());
    EXPECT_EQ(nlohmann::json::parse(slurp(a)).at("propagations").dump(), nlohmann::json::parse(slurp(b)).at("propagations").dump());
}

TEST_F(formats, a_file_without_its_problem_exits_2_saying_how_to_give_it)
{
    const auto mat = source("tests/importers/fixtures/flyby_40_dido_v7.mat");
    const auto json = m_dir / "error.json";
    const auto r = run("check '" + mat + "' --json '" + json.string() + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(mat + ": the model: found a mat file"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--model ID --parameter NAME=VALUE ... --cost minimum-time|mayer"), std::string::npos) << r.err;
    EXPECT_EQ(nlohmann::json::parse(slurp(json)).at("verdict"), "error");
    const auto p = run("check '" + mat + "' --model sail2d-polar --parameter beta --cost minimum-time");
    EXPECT_EQ(p.status, 2);
    EXPECT_NE(p.err.find("--parameter 'beta': found no NAME="), std::string::npos) << p.err;
    const auto c = run("check '" + mat + "' --model sail2d-polar --parameter beta=0.17 --parameter mu=1 --cost fuel");
    EXPECT_EQ(c.status, 2);
    EXPECT_NE(c.err.find("--cost 'fuel': found 'fuel', expected 'minimum-time' or 'mayer'"), std::string::npos) << c.err;
    const auto h = run("check '" + source("cases/earth_mars_flyby/flyby_40.h5") + "' --model sail2d-polar");
    EXPECT_EQ(h.status, 2);
    EXPECT_NE(h.err.find("a file that states its own model"), std::string::npos) << h.err;
}

TEST_F(formats, bad_input_exits_2_before_any_audit)
{
    const auto csv = m_dir / "ragged.csv";
    std::ofstream(csv) << "time,r,theta,u,v,alpha\n0,1,0,0,1,0.5\n0.1,1,0.1,0,1\n";
    const auto r = run("check '" + csv.string() + "' --case '" + source("cases/earth_mars_flyby/case.json") + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(csv.string() + ": line 3: found 5 field(s), expected 6"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("feasibility"), std::string::npos) << "nothing partly audited";
}

TEST_F(formats, convert_writes_a_version_1_file_of_the_same_numbers)
{
    const auto out = (m_dir / "converted.h5").string();
    const auto mat = source("tests/importers/fixtures/ps_rendezvous_mesh_4x20_gpops_v73.mat");
    const auto r = run("convert '" + mat + "' '" + out + "' --case '" + source("cases/earth_mars_rendezvous/case.json") + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(ocpaudit::solution_format(out), "hdf5");
    const auto back = ocpaudit::read_solution(out);
    const auto ref = ocpaudit::read_solution(source("cases/earth_mars_rendezvous/ps_rendezvous_mesh_4x20.h5"));
    ASSERT_EQ(back.phases.size(), ref.phases.size());
    EXPECT_EQ(back.knots.size(), 3U);
    for (std::size_t k = 0; k < ref.phases.size(); ++k) {
        EXPECT_TRUE(back.phases[k].time == ref.phases[k].time);
        EXPECT_TRUE(back.phases[k].states == ref.phases[k].states);
        EXPECT_TRUE(back.phases[k].controls == ref.phases[k].controls);
        EXPECT_TRUE(*back.phases[k].costates == *ref.phases[k].costates);
    }
    EXPECT_EQ(back.producer, "GPOPS-II output (MAT-file 7.3)");
    const auto bad = run("convert '" + mat + "' '" + out + "'");
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("the model: found a mat file"), std::string::npos) << bad.err;
}

} // namespace
