// --html OUT opened in headless Chromium (Debian `chromium`): the page must render
// every chart with as many marks as its data have rows, raise no console error or
// warning, be blocked from no fetch and fetch nothing (it is self-contained), and
// a screenshot of it is saved under the build tree (tests/reports/report_files).
// The page's own script writes that status into <pre id="render-status">
// (reports/src/html_renderer.cpp); chromium --dump-dom gives it after the
// virtual-time budget. Skipped with a message where chromium is absent.

#include "report_files.hpp"

#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/importers/solution_writer.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace ocpaudit::testing {
namespace {

bool have_chromium() { return std::string(OCPAUDIT_CHROMIUM).size() > 0 && fs::exists(OCPAUDIT_CHROMIUM); }

/// NOTE: --no-sandbox because CI runs as root, where Chromium's sandbox refuses
/// to start; the page is ocpaudit's own. The virtual-time budget lets every
/// timer of the page run before the DOM is dumped or the screenshot taken.
std::string chromium(const std::string& args)
{
    return std::string("'") + OCPAUDIT_CHROMIUM
           + "' --headless --no-sandbox --disable-gpu --no-first-run --no-default-browser-check "
             "--disable-extensions --disable-background-networking --virtual-time-budget=60000 "
           + args;
}

std::string unescape_html(std::string s)
{
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"},
                                   {"&#39;", "'"}, {"&amp;", "&"}})
        for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
            s.replace(at, from.size(), to);
    return s;
}

/// The page's render status from Chromium's dump of the DOM after it ran.
nlohmann::json render_status(const std::string& dom)
{
    const std::string open = "<pre id=\"render-status\">";
    const auto begin = dom.find(open);
    if (begin == std::string::npos) return nullptr;
    const auto end = dom.find("</pre>", begin);
    return nlohmann::json::parse(unescape_html(dom.substr(begin + open.size(), end - begin - open.size())), nullptr, false);
}

/// The lines of Chromium's log that carry a console message of the page.
std::string console_lines(const std::string& log)
{
    std::string out;
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);)
        if (line.find(":CONSOLE") != std::string::npos) out += line + "\n";
    return out;
}

struct page_figures {
    std::size_t bytes = 0;
    std::size_t charts = 0;
    std::size_t marks = 0;
    double render_ms = 0.0;
};

class html_report : public ::testing::Test {
protected:
    void SetUp() override
    {
        if (!have_chromium()) GTEST_SKIP() << "chromium not found (Debian chromium; .ci/install-deps installs it)";
        m_dir = report_dir();
    }

    /// Writes the HTML report of @p args, opens it in Chromium and checks what it rendered.
    page_figures audit_and_open(const std::string& args, const std::string& stem)
    {
        return write_and_open("check " + args, stem);
    }

    /// Runs `ocpaudit COMMAND --html PAGE` (check, report or converge), opens
    /// the page in Chromium and checks what it rendered.
    page_figures write_and_open(const std::string& command, const std::string& stem)
    {
        page_figures figures;
        const fs::path page = m_dir / (stem + ".html");
        const auto r = run_ocpaudit(command + " --html '" + page.string() + "'", m_dir);
        EXPECT_TRUE(r.status == 0 || r.status == 1) << r.err;
        const std::string html = slurp(page);
        figures.bytes = html.size();
        EXPECT_GT(figures.bytes, 0u);

        const auto start = std::chrono::steady_clock::now();
        const auto dump = run_shell(chromium("--enable-logging=stderr --v=0 --dump-dom 'file://" + page.string() + "'"), m_dir);
        const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_EQ(dump.status, 0) << dump.err;
        const nlohmann::json status = render_status(dump.out);
        if (status.is_null() || status.is_discarded()) {
            ADD_FAILURE() << "no render status in the dumped DOM; chromium said:\n" << dump.err;
            return figures;
        }
        // NOTE: Chromium logs every console message of the page as a CONSOLE line, an
        // uncaught error included, even one raised before the page's own monitor ran.
        EXPECT_EQ(console_lines(dump.err), "") << "the page wrote to the console";
        EXPECT_TRUE(status.value("done", false)) << "the page did not finish rendering: " << status.dump();
        EXPECT_TRUE(status.at("errors").empty()) << "console errors: " << status.at("errors").dump(1);
        EXPECT_TRUE(status.at("warnings").empty()) << "console warnings: " << status.at("warnings").dump(1);
        EXPECT_TRUE(status.at("resources").empty()) << "the page fetched: " << status.at("resources").dump(1);
        const auto declared = html.find("id=\"ocpaudit-charts\"");
        EXPECT_NE(declared, std::string::npos);
        for (const auto& c : status.at("charts")) {
            EXPECT_GT(c.at("expected").get<std::size_t>(), 0u) << c.at("id") << ": a chart without data";
            EXPECT_EQ(c.at("rendered"), c.at("expected")) << c.at("id") << ": marks drawn versus rows of its data";
            figures.marks += c.at("rendered").get<std::size_t>();
        }
        figures.charts = status.at("charts").size();
        figures.render_ms = status.value("render_ms", 0.0);

        const fs::path png = m_dir / (stem + ".png");
        const auto shot = run_shell(chromium("--hide-scrollbars --window-size=1400,2000 --screenshot='" + png.string()
                                             + "' 'file://" + page.string() + "'"),
                                    m_dir);
        EXPECT_EQ(shot.status, 0) << shot.err;
        EXPECT_TRUE(fs::exists(png) && fs::file_size(png) > 20000) << png << ": no screenshot, or a blank one";
        std::cout << stem << ": page " << figures.bytes << " bytes, " << figures.charts << " charts, " << figures.marks
                  << " marks, render " << figures.render_ms << " ms (page clock), chromium --dump-dom " << wall_s
                  << " s wall; screenshot " << png << '\n';
        return figures;
    }

    fs::path m_dir;
};

TEST_F(html_report, single_phase_flyby_renders_every_chart)
{
    const auto f = audit_and_open(source("cases/earth_mars_flyby/flyby_16.h5") + " --case "
                                      + source("cases/earth_mars_flyby/case.json"),
                                  "flyby_16");
    // 4 states x (states, errors), 1 control, H, d2H/du2, the costates, the ecliptic plane.
    EXPECT_EQ(f.charts, 4u * 2 + 1 + 2 + 1 + 1);
}

TEST_F(html_report, multi_phase_cycler_renders_every_chart_with_its_knots)
{
    const auto f = audit_and_open(source("cases/synodic_cycler/ps_cycler_primer_bracket.h5") + " --case "
                                      + source("cases/synodic_cycler/case.json"),
                                  "ps_cycler_primer_bracket");
    EXPECT_GE(f.charts, 4u * 2 + 1 + 1 + 1);
    const std::string html = slurp(m_dir / "ps_cycler_primer_bracket.html");
    EXPECT_NE(html.find("knot 1 ("), std::string::npos) << "the knots are drawn on the time axes";
    EXPECT_NE(html.find("thesis Table 6 form"), std::string::npos);
}

TEST_F(html_report, a_run_stopped_by_bad_input_writes_an_error_page)
{
    const fs::path page = m_dir / "error.html";
    const auto r = run_ocpaudit("check '" + (m_dir / "missing.h5").string() + "' --html '" + page.string() + "'", m_dir);
    EXPECT_EQ(r.status, 2);
    const std::string html = slurp(page);
    EXPECT_NE(html.find("ocpaudit: error"), std::string::npos);
    EXPECT_NE(html.find("missing.h5"), std::string::npos);
    EXPECT_EQ(html.find("<h2 id=\"plots\">"), std::string::npos) << "an error page has no plots";
    const auto dump = run_shell(chromium("--dump-dom 'file://" + page.string() + "'"), m_dir);
    const nlohmann::json status = render_status(dump.out);
    ASSERT_FALSE(status.is_null() || status.is_discarded()) << dump.err;
    EXPECT_TRUE(status.at("done").get<bool>());
    EXPECT_TRUE(status.at("errors").empty()) << status.dump();
    EXPECT_TRUE(status.at("charts").empty());
}

/// An inclined circular Kepler orbit (sail3d-spherical with beta = 0, the sail
/// edge-on): r = 1, phi = asin(sin i sin t), theta = atan2(cos i sin t, cos t), so
/// theta' = cos i / (cos^2 t + cos^2 i sin^2 t), phi' = sin i cos t / cos phi and
/// v_r = 0; 30 LGL nodes over [0, 3] TU, i = 0.3 rad. Exact, so every check it has
/// costates for passes, and it leaves the ecliptic.
fs::path inclined_orbit_file(const fs::path& dir)
{
    const double inc = 0.3, tf = 3.0;
    const int n = 30;
    solution sol;
    sol.model = "sail3d-spherical";
    sol.cost = cost_kind::minimum_time;
    sol.parameters = {{"beta", 0.0}, {"mu", 1.0}};
    sol.producer = "tests/reports inclined_orbit_file";
    const auto m = make_model(sol.model, sol.parameters);
    phase ph;
    ph.time = (lgl_nodes(n).array() + 1.0) * (tf / 2.0);
    ph.states.resize(n, 6);
    ph.controls.resize(n, 2);
    for (int k = 0; k < n; ++k) {
        const double t = ph.time(k), phi = std::asin(std::sin(inc) * std::sin(t));
        ph.states.row(k) << 1.0, std::atan2(std::cos(inc) * std::sin(t), std::cos(t)), phi, 0.0,
            std::cos(inc) / (std::pow(std::cos(t), 2) + std::pow(std::cos(inc) * std::sin(t), 2)),
            std::sin(inc) * std::cos(t) / std::cos(phi);
        ph.controls.row(k) << std::numbers::pi / 2.0, 0.0;
    }
    // NOTE: theta by atan2 jumps by 2 pi past t = pi/2 + pi; unwrap it.
    for (int k = 1; k < n; ++k)
        while (ph.states(k, 1) < ph.states(k - 1, 1)) ph.states(k, 1) += 2.0 * std::numbers::pi;
    ph.names.states = m->state_names();
    ph.names.controls = m->control_names();
    sol.phases.push_back(std::move(ph));
    const fs::path file = dir / "inclined_orbit.h5";
    write_solution(file.string(), sol);
    return file;
}

TEST_F(html_report, a_three_dimensional_path_gets_its_side_view)
{
    const auto f = audit_and_open(inclined_orbit_file(m_dir).string(), "inclined_orbit");
    // 6 states x (states, errors), 2 controls, the ecliptic plane and the x-z view
    // (no costates: no H and no d2H/du2).
    EXPECT_EQ(f.charts, 6u * 2 + 2 + 2);
    EXPECT_NE(slurp(m_dir / "inclined_orbit.html").find("trajectory-xz"), std::string::npos);
}

TEST_F(html_report, the_mse_report_of_many_files_renders_one_chart_per_state)
{
    const auto f = write_and_open("report " + source("cases/earth_mars_flyby/flyby_16.h5") + " " +
                                      source("cases/earth_mars_flyby/flyby_40.h5") + " " +
                                      source("cases/synodic_cycler/ps_cycler_primer_bracket.h5"),
                                  "report_flyby_cycler");
    // 4 states of sail2d-polar, each its MSE across the files.
    EXPECT_EQ(f.charts, 4u);
    const std::string html = slurp(m_dir / "report_flyby_cycler.html");
    EXPECT_NE(html.find("thesis Table 8 form"), std::string::npos);
    EXPECT_NE(html.find("ps_cycler_primer_bracket.h5"), std::string::npos);
}

TEST_F(html_report, the_convergence_study_renders_its_errors_and_tf)
{
    const auto f = write_and_open("converge " + source("cases/earth_mars_flyby/ps_flyby_16.h5") + " " +
                                      source("cases/earth_mars_flyby/ps_flyby_40.h5") + " --case " +
                                      source("cases/earth_mars_flyby/case.json"),
                                  "converge_ps_flyby");
    EXPECT_EQ(f.charts, 2u) << "errors against N, tf against N";
    EXPECT_NE(slurp(m_dir / "converge_ps_flyby.html").find("two-point estimate"), std::string::npos);
}

} // namespace

/// The plot data leave the JSON report as it was: --html adds the page, nothing else.
TEST(html_report_data, the_json_report_is_the_same_with_and_without_html)
{
    const fs::path dir = report_dir();
    const std::string file = source("cases/earth_mars_flyby/flyby_16.h5");
    const auto a = run_ocpaudit("check " + file + " --json '" + (dir / "a.json").string() + "'", dir);
    const auto b = run_ocpaudit("check " + file + " --json '" + (dir / "b.json").string() + "' --html '"
                                    + (dir / "b.html").string() + "'",
                                dir);
    ASSERT_EQ(a.status, 0) << a.err;
    ASSERT_EQ(b.status, 0) << b.err;
    EXPECT_EQ(slurp(dir / "a.json"), slurp(dir / "b.json"));
    EXPECT_TRUE(fs::exists(dir / "b.html"));
}

} // namespace ocpaudit::testing
