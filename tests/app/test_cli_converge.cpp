// `ocpaudit converge` (issue 20, item 4) on the committed references, and the
// progress meter (item 5) on a terminal and off one.
//
// flyby_16/40 and rendezvous_40/60 are samples of one indirect extremal each
// (producers/generator), so tf and the final state are the same at both N and
// the errors the audit measures (the propagation's departure from the nodes)
// fall with N as the global Lagrange interpolant of the controls converges:
// the observed rates must be positive and the limit of tf the extremal's own.
// ps_flyby_16/40 are optimizer runs (producers/optimizer) whose tf converges.

#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ocpaudit::test::slurp;

class converge : public ocpaudit::test::cli_fixture {
protected:
    json study(const std::string& files, const std::string& case_file, ocpaudit::test::run_result* out = nullptr) const
    {
        const auto path = m_dir / "study.json";
        const auto r = run("converge " + files + " --case '" + source(case_file) + "' --json '" + path.string() + "'");
        EXPECT_EQ(r.status, 0) << r.out << r.err;
        EXPECT_EQ(r.err, "") << "no progress line when stderr is not a terminal";
        if (out) *out = r;
        return json::parse(slurp(path));
    }
    [[nodiscard]] std::string pair(const std::string& a, const std::string& b) const
    {
        // NOTE: appended piece by piece: g++ 12 -O3 warns (-Wrestrict, a false
        // positive) on the chain of operator+ over a literal here.
        std::string out = "'";
        out += source(a);
        out += "' '";
        out += source(b);
        out += "'";
        return out;
    }
};

const std::string flyby_case = "cases/earth_mars_flyby/case.json";

// NOTE: 1e-9 TU (5e-3 s of a 2.85 TU = 166-day flight). The extremal samples'
// final times agree to rounding (the generator writes one tf); the optimizer's at 16
// and 40 nodes are within 2e-10 and 1e-12 TU of the extremal's (its NLP tolerance).
// So the limit must land within 1e-9 TU of the extremal's tf; these differences are
// too small to test the extrapolation formula itself, which
// tests/reports/test_convergence_study.cpp does on exact sequences.
constexpr double tf_tolerance = 1e-9;
const std::string rendezvous_case = "cases/earth_mars_rendezvous/case.json";

TEST_F(converge, flyby_16_and_40_converge_to_the_extremals_tf_a_two_point_estimate)
{
    ocpaudit::test::run_result r;
    // NOTE: given finest first; the study orders by N.
    const json s = study(pair("cases/earth_mars_flyby/flyby_40.h5", "cases/earth_mars_flyby/flyby_16.h5"), flyby_case, &r);
    ASSERT_EQ(s.at("points").size(), 2u);
    EXPECT_EQ(s.at("points")[0].at("nodes"), 16);
    EXPECT_EQ(s.at("points")[1].at("nodes"), 40);
    const auto& feasibility = s.at("series")[0];
    EXPECT_EQ(feasibility.at("quantity"), "feasibility");
    EXPECT_GT(feasibility.at("spectral").at("rate").get<double>(), 0.0) << "the error falls with N";
    EXPECT_GT(feasibility.at("algebraic").at("rate").get<double>(), 0.0);
    EXPECT_EQ(feasibility.at("better"), "undecided");
    EXPECT_NE(feasibility.at("note").get<std::string>().find("two-point estimate"), std::string::npos);
    EXPECT_NE(r.out.find("two-point estimate"), std::string::npos) << "said on stdout too";
    const double tf16 = s.at("points")[0].at("tf"), tf40 = s.at("points")[1].at("tf");
    EXPECT_NEAR(tf16, tf40, tf_tolerance) << "both files sample one extremal";
    ASSERT_TRUE(s.at("tf_limit").at("available").get<bool>());
    EXPECT_NEAR(s.at("tf_limit").at("value").get<double>(), tf40, tf_tolerance) << s.at("tf_limit").at("method");
    EXPECT_NE(s.at("tf_limit").at("method").get<std::string>().find("spectral"), std::string::npos);
    EXPECT_EQ(s.at("problem").at("model"), "sail2d-polar");
}

TEST_F(converge, rendezvous_40_and_60_converge_too)
{
    const json s = study(pair("cases/earth_mars_rendezvous/rendezvous_40.h5", "cases/earth_mars_rendezvous/rendezvous_60.h5"),
                         rendezvous_case);
    const auto& feasibility = s.at("series")[0];
    EXPECT_GT(feasibility.at("spectral").at("rate").get<double>(), 0.0);
    EXPECT_NEAR(s.at("tf_limit").at("value").get<double>(), s.at("points")[1].at("tf").get<double>(), tf_tolerance);
}

TEST_F(converge, optimizer_runs_at_16_and_40_nodes_give_a_limit_near_the_extremals_tf)
{
    const json s = study(pair("cases/earth_mars_flyby/ps_flyby_16.h5", "cases/earth_mars_flyby/ps_flyby_40.h5"), flyby_case);
    const json reference = study(pair("cases/earth_mars_flyby/flyby_16.h5", "cases/earth_mars_flyby/flyby_40.h5"), flyby_case);
    const double tf_reference = reference.at("points")[1].at("tf");
    EXPECT_NEAR(s.at("tf_limit").at("value").get<double>(), tf_reference, tf_tolerance);
    for (const std::size_t i : {0u, 1u, 2u})
        EXPECT_GT(s.at("series")[i].at("spectral").at("rate").get<double>(), 0.0) << s.at("series")[i].at("quantity");
}

TEST_F(converge, files_of_different_problems_or_the_same_n_are_refused_naming_the_file)
{
    auto r = run("converge " + pair("cases/earth_mars_rendezvous/ps_rendezvous_16.h5", "cases/earth_mars_rendezvous/ps_rendezvous_2x30.h5"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("ps_rendezvous_2x30.h5: found 2 phase(s), expected 1 phase(s)"), std::string::npos) << r.err;
    r = run("converge " + pair("cases/earth_mars_flyby/flyby_16.h5", "cases/earth_mars_flyby_3d/flyby_3d_40.h5"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("found model"), std::string::npos) << r.err;
    r = run("converge " + pair("cases/earth_mars_flyby/flyby_40.h5", "cases/earth_mars_flyby/ps_flyby_40.h5"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("N = 40 nodes"), std::string::npos) << r.err;
    r = run("converge '" + source("cases/earth_mars_flyby/flyby_16.h5") + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("two files or more"), std::string::npos) << r.err;
}

TEST_F(converge, the_html_page_is_written)
{
    const auto html = m_dir / "c.html";
    const auto r = run("converge " + pair("cases/earth_mars_flyby/flyby_16.h5", "cases/earth_mars_flyby/flyby_40.h5") +
                       " --html '" + html.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string page = slurp(html);
    EXPECT_NE(page.find("id=\"ocpaudit-charts\""), std::string::npos);
    EXPECT_NE(page.find("Limit of tf"), std::string::npos);
}

/// The progress meter on a terminal: `script` (util-linux) runs the command on a
/// pseudo-terminal and records what it wrote there. OCPAUDIT_PROGRESS_DELAY=0
/// shows the meter at once (it waits a second by default, longer than this run).
TEST_F(converge, on_a_terminal_the_progress_is_redrawn_in_place_and_cleared)
{
    if (std::string(OCPAUDIT_SCRIPT).empty()) GTEST_SKIP() << "script (util-linux) not found";
    const auto log = m_dir / "tty.log";
    const std::string command = std::string("OCPAUDIT_PROGRESS_DELAY=0 '") + OCPAUDIT_EXE + "' report '" +
                                source("cases/earth_mars_flyby/flyby_16.h5") + "' '" +
                                source("cases/earth_mars_flyby/flyby_40.h5") + "' -j 1 --csv '" +
                                (m_dir / "r.csv").string() + "' >/dev/null";
    const std::string cmd = std::string("'") + OCPAUDIT_SCRIPT + "' -qec \"" + command + "\" '" + log.string() + "' </dev/null >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const std::string tty = slurp(log);
    EXPECT_NE(tty.find("\rocpaudit: files audited "), std::string::npos) << "redrawn in place from column 0:\n" << tty;
    EXPECT_NE(tty.find("/2"), std::string::npos) << "counts against the total:\n" << tty;
    EXPECT_NE(tty.find("\r\033[K"), std::string::npos) << "the line is cleared when done";
}

} // namespace
