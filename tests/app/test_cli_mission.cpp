// A two-phase solution through the real binary: two Keplerian arcs (beta = 0)
// joined at Mars' orbit by an exact zero-sphere swingby (tests/mission), so the
// knot checks, the Table 5 row and both chained propagations have known answers.

#include "../mission/mission_solutions.hpp"

#include "ocpaudit/core/units.hpp"
#include "ocpaudit/importers/solution_writer.hpp"
#include "ocpaudit/mission/body_constants.hpp"
#include "ocpaudit/mission/swingby.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using namespace ocpaudit;

const double vu = units::vu_km_s();
/// Thesis Table 5's Mars V_inf, 2.53 km/s, arriving outward and slower than Mars.
const Eigen::Vector2d vinf_minus = (2.53 / vu) * Eigen::Vector2d(0.6, -0.8);
/// The turn giving periapsis 1.27 Mars radii at 2.53 km/s (thesis eq. 18; Table 5: 75 deg).
const double delta = turn_angle_for_periapsis(2.53, 1.27, mars_constants());

class cli_mission : public ::testing::Test {
protected:
    void SetUp() override
    {
        m_dir = fs::temp_directory_path() / ("ocpaudit_cli_mission_" + std::to_string(::getpid()) + "_"
                                             + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(m_dir);
    }
    void TearDown() override { if (!std::getenv("KEEP")) fs::remove_all(m_dir); }

    /// Writes @p sol, audits it, returns the exit status and the JSON report.
    int audit(const solution& sol, nlohmann::json& report) const
    {
        const auto file = m_dir / "mission.h5", json_path = m_dir / "report.json", out = m_dir / "out.txt";
        write_solution(file.string(), sol);
        const std::string cmd = std::string("'") + OCPAUDIT_EXE + "' check '" + file.string() + "' --json '"
                                + json_path.string() + "' >'" + out.string() + "' 2>&1";
        const int raw = std::system(cmd.c_str());
        std::ifstream in(json_path);
        std::stringstream s;
        s << in.rdbuf();
        report = nlohmann::json::parse(s.str());
        std::ifstream text(out);
        std::stringstream t;
        t << text.rdbuf();
        m_text = t.str();
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    }
    static std::string status_of(const nlohmann::json& report, const std::string& name)
    {
        for (const auto& c : report.at("checks"))
            if (c.at("name") == name) return c.at("status");
        return "absent";
    }
    fs::path m_dir;
    mutable std::string m_text;
};

TEST_F(cli_mission, exact_swingby_passes_with_table5_figures_and_both_chains)
{
    nlohmann::json r;
    const int status = audit(test::two_arc_swingby(vinf_minus, test::rotated(vinf_minus, delta)), r);
    EXPECT_EQ(status, 0) << m_text;
    for (const char* name : {"swingby:0:position", "swingby:0:time", "swingby:0:radius", "swingby:0:vinf",
                             "swingby:0:periapsis", "feasibility"})
        EXPECT_EQ(status_of(r, name), "pass") << name;
    const auto& e = r.at("mission").at("encounters").at(0);
    EXPECT_NEAR(e.at("vinf_km_s").get<double>(), 2.53, 1e-9) << "built with 2.53 km/s";
    EXPECT_NEAR(e.at("periapsis_body_radii").get<double>(), 1.27, 1e-9) << "the turn was solved for 1.27";
    EXPECT_NEAR(e.at("turn_angle_deg").get<double>(), units::rad_to_deg(delta), 1e-9);
    EXPECT_NE(m_text.find("Encounters (thesis Table 5 form)"), std::string::npos);
    ASSERT_EQ(r.at("mission").at("chained").size(), 2u);
    for (const auto& c : r.at("mission").at("chained")) {
        EXPECT_TRUE(c.at("success").get<bool>()) << c.at("mode");
        // NOTE: the arcs are exact conics to 1e-13; the chain crosses the knot by
        // the node difference or by the solution's own turn, both exact here, so
        // the whole mission drifts only by the integrators' error (rtol 1e-11).
        EXPECT_LT(c.at("final_error").get<double>(), 1e-8) << c.at("mode");
        EXPECT_LT(c.at("misses").at(0).at("distance_du").get<double>(), 1e-8) << c.at("mode");
    }
}

TEST_F(cli_mission, unequal_vinf_fails_the_vinf_check_only)
{
    nlohmann::json r;
    const int status = audit(test::two_arc_swingby(vinf_minus, 1.001 * test::rotated(vinf_minus, delta)), r);
    EXPECT_EQ(status, 1);
    EXPECT_EQ(status_of(r, "swingby:0:vinf"), "fail");
    for (const char* name : {"swingby:0:position", "swingby:0:time", "swingby:0:radius", "feasibility"})
        EXPECT_EQ(status_of(r, name), "pass") << name;
    EXPECT_EQ(r.at("verdict"), "fail");
}

TEST_F(cli_mission, a_shifted_second_arc_is_a_missed_encounter)
{
    // Phase 1 rotated by 1e-4 rad about the Sun: each arc is still an exact conic
    // (feasibility passes), but the knot sides are 1.5e-4 DU (23 000 km) apart.
    nlohmann::json r;
    const int status = audit(test::two_arc_swingby(vinf_minus, test::rotated(vinf_minus, delta), "mars", 1e-4), r);
    EXPECT_EQ(status, 1);
    EXPECT_EQ(status_of(r, "swingby:0:position"), "fail");
    EXPECT_EQ(status_of(r, "feasibility"), "pass");
}

} // namespace
