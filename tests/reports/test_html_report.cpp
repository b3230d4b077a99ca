// --html OUT opened in headless Chromium (Debian `chromium`): the page must render
// every chart with as many marks as its data have rows, raise no console error or
// warning (a Content-Security-Policy violation is both), be blocked from no fetch
// and fetch nothing (it is self-contained), and a screenshot of it is saved under
// the build tree (tests/reports/report_files). The page's own script writes that
// status into <pre id="render-status"> (reports/src/html_renderer.cpp); chromium
// --dump-dom gives it after the virtual-time budget. The 3-D view is turned by a
// synthetic drag and by its sliders; the page is printed to PDF (--print-to-pdf)
// and read back with poppler's pdfinfo and pdftotext. Skipped with a message
// where chromium (or, for the PDF, poppler-utils) is absent.

#include "report_files.hpp"

#include "ocpaudit/audit/plot_data.hpp"
#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/importers/solution_writer.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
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
    nlohmann::json status; ///< the page's render status
};

/// The render status's entry of chart @p id, or null.
nlohmann::json chart_status(const page_figures& f, const std::string& id)
{
    if (!f.status.is_object()) return nullptr;
    for (const auto& c : f.status.at("charts"))
        if (c.at("id") == id) return c;
    return nullptr;
}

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
        figures.status = status;

        const fs::path png = m_dir / (stem + ".png");
        const auto shot = run_shell(chromium("--hide-scrollbars --window-size=" + m_window + " --screenshot='" + png.string()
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
    std::string m_window = "1400,2000"; ///< the screenshot's width and height, px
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
    // NOTE: tall enough for every chart (README's screenshot: the costates and
    // the trajectory come last).
    m_window = "1400,3500";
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

TEST_F(html_report, a_three_dimensional_path_gets_its_side_and_3d_views)
{
    const auto f = audit_and_open(inclined_orbit_file(m_dir).string(), "inclined_orbit");
    // 6 states x (states, errors), 2 controls, the ecliptic plane, the x-z view and
    // the 3-D view (no costates: no H and no d2H/du2).
    EXPECT_EQ(f.charts, 6u * 2 + 2 + 3);
    EXPECT_NE(slurp(m_dir / "inclined_orbit.html").find("trajectory-xz"), std::string::npos);
    EXPECT_FALSE(chart_status(f, "trajectory-3d").is_null()) << "the 3-D view was drawn";
}

/// @p html with @p script run at the end of its body.
std::string with_script(std::string html, const std::string& script)
{
    const auto at = html.rfind("</body>");
    html.insert(at == std::string::npos ? html.size() : at, "<script>" + script + "</script>\n");
    return html;
}

/// The rows the marks of @p marks (a Vega specification's) draw from the data
/// sets @p rows: a mark's own data set, or a facet group's (whose inner marks
/// draw the facets, so they are not counted again).
std::size_t drawn_rows(const nlohmann::json& marks, const std::map<std::string, std::size_t>& rows)
{
    std::size_t n = 0;
    for (const auto& m : marks) {
        const auto from = m.value("from", nlohmann::json::object());
        const std::string data = from.contains("facet") ? from.at("facet").at("data").get<std::string>()
                                                        : from.value("data", std::string());
        if (rows.contains(data)) n += rows.at(data);
    }
    return n;
}

/// The marks chart @p id of @p html's chart list (the specification as the page
/// carries it) must draw, counted here apart from the renderer: a Vega-Lite
/// chart's layers' rows, a Vega chart's marks' rows (drawn_rows); @p per_set
/// gets the rows of each of a Vega chart's data sets.
std::size_t data_rows(const std::string& html, const std::string& id, std::map<std::string, std::size_t>* per_set = nullptr)
{
    const std::string open = "<script type=\"application/json\" id=\"ocpaudit-charts\">";
    const auto begin = html.find(open);
    if (begin == std::string::npos) return 0;
    const auto end = html.find("</script>", begin);
    const auto list = nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
    std::size_t marks = 0;
    for (const auto& c : list) {
        if (c.at("id") != id) continue;
        const auto& spec = c.at("spec");
        std::map<std::string, std::size_t> sets;
        for (const auto& d : spec.contains("data") ? spec.at("data") : nlohmann::json::array())
            sets[d.at("name").get<std::string>()] = d.at("values").size();
        if (spec.contains("marks")) marks += drawn_rows(spec.at("marks"), sets);
        for (const auto& l : spec.contains("layer") ? spec.at("layer") : nlohmann::json::array())
            marks += l.at("data").at("values").size();
        if (per_set) *per_set = sets;
    }
    return marks;
}

TEST_F(html_report, the_3d_flyby_reference_draws_its_rotatable_view_with_the_planets_orbits)
{
    const auto f = audit_and_open(source("cases/earth_mars_flyby_3d/flyby_3d_40.h5") + " --case "
                                      + source("cases/earth_mars_flyby_3d/case.json"),
                                  "flyby_3d_40");
    const std::string html = slurp(m_dir / "flyby_3d_40.html");
    const auto view = chart_status(f, "trajectory-3d");
    ASSERT_FALSE(view.is_null()) << "no 3-D view";
    std::map<std::string, std::size_t> sets;
    const std::size_t rows = data_rows(html, "trajectory-3d", &sets);
    EXPECT_EQ(view.at("expected").get<std::size_t>(), rows) << "the page's count is the rows its marks draw";
    EXPECT_EQ(view.at("rendered").get<std::size_t>(), rows) << "one mark item per row";
    // NOTE: the case's bodies, Earth and Mars on their Table 9 orbits, each
    // plot_orbit_samples positions and one label; 40 nodes; the Sun; the tripod
    // (its rules and its labels, two marks of one data set).
    EXPECT_EQ(sets["orbits"], 2u * plot_orbit_samples);
    EXPECT_EQ(sets["body_labels"], 2u);
    EXPECT_EQ(sets["nodes"], 40u);
    EXPECT_EQ(sets["sun"], 1u);
    EXPECT_EQ(sets["tripod"], 3u);
    EXPECT_GT(sets["paths"], 40u) << "each interpolant's propagation, sampled";
    // The ecliptic view draws the same orbits.
    EXPECT_EQ(data_rows(html, "trajectory-xy"), chart_status(f, "trajectory-xy").at("rendered").get<std::size_t>());
    std::cout << "flyby_3d_40 3-D view: " << rows << " marks (paths " << sets["paths"] << ", nodes " << sets["nodes"]
              << ", orbits " << sets["orbits"] << ")\n";

    // The view alone, for README: its figure moved to the top of the page once
    // every chart is drawn. NOTE: not scrolled to: headless Chromium's screenshot
    // of a page scrolled by a script comes out blank.
    const fs::path scrolled = m_dir / "flyby_3d_40_view.html", png = m_dir / "flyby_3d_40_view.png";
    std::ofstream(scrolled) << with_script(html, "var poll = setInterval(function () { if (!window.ocpaudit_status.done) "
                                                 "return; clearInterval(poll); var f = document.getElementById("
                                                 "'figure-trajectory-3d'); document.body.insertBefore(f, "
                                                 "document.body.firstChild); }, 50);");
    const auto shot = run_shell(chromium("--hide-scrollbars --window-size=640,600 --screenshot='" + png.string()
                                         + "' 'file://" + scrolled.string() + "'"),
                                m_dir);
    EXPECT_EQ(shot.status, 0) << shot.err;
    EXPECT_TRUE(fs::exists(png) && fs::file_size(png) > 20000) << png << ": no screenshot, or a blank one";
}

/// The text of <pre id="@p id"> in Chromium's dump of the DOM, unescaped.
std::string pre_text(const std::string& dom, const std::string& id)
{
    const std::string open = "<pre id=\"" + id + "\">";
    const auto begin = dom.find(open);
    if (begin == std::string::npos) return "";
    const auto end = dom.find("</pre>", begin);
    return unescape_html(dom.substr(begin + open.size(), end - begin - open.size()));
}

// NOTE: once the charts have rendered, a drag of (+60, +20) px over the 3-D view
// (mousedown on its SVG, mousemove and mouseup on the window, as a pointer
// does), then its elevation slider set to 90; the view's first line is read
// after each, and the sliders' values after the drag. Then the pointer over a
// node of the 3-D view and over a node of the first state chart: the tooltips
// (vega-tooltip's element) their expressions give through the interpreter.
constexpr const char* turn_script = R"js(
(function () {
  var out = document.createElement('pre'); out.id = 'turn-test'; document.body.appendChild(out);
  function shape() { var p = document.querySelector('#trajectory-3d svg .mark-line path'); return p ? p.getAttribute('d') : ''; }
  function sliders() { return document.querySelectorAll('#trajectory-3d .vega-bindings input[type=range]'); }
  var poll = setInterval(function () {
    if (!window.ocpaudit_status.done) return;
    clearInterval(poll);
    var result = { before: shape(), sliders: sliders().length };
    var svg = document.querySelector('#trajectory-3d svg'), box = svg.getBoundingClientRect();
    var x0 = box.left + box.width / 2, y0 = box.top + box.height / 2;
    svg.dispatchEvent(new MouseEvent('mousedown', { clientX: x0, clientY: y0, bubbles: true }));
    window.dispatchEvent(new MouseEvent('mousemove', { clientX: x0 + 60, clientY: y0 + 20, bubbles: true }));
    window.dispatchEvent(new MouseEvent('mouseup', { clientX: x0 + 60, clientY: y0 + 20, bubbles: true }));
    setTimeout(function () {
      result.dragged = shape();
      result.azimuth = Number(sliders()[0].value); result.elevation = Number(sliders()[1].value);
      sliders()[1].value = '90'; sliders()[1].dispatchEvent(new Event('input', { bubbles: true }));
      setTimeout(function () {
        result.top = shape();
        result.tooltips = [];
        ['#trajectory-3d .nodes_points path', '#state-0 .mark-symbol path'].forEach(function (which, k) {
          setTimeout(function () {
            var node = document.querySelector(which);
            if (!node) { result.tooltips.push('no ' + which); return; }
            var at = node.getBoundingClientRect();
            ['pointermove', 'mousemove'].forEach(function (type) {
              node.dispatchEvent(new MouseEvent(type, { clientX: at.left + at.width / 2, clientY: at.top + at.height / 2,
                                                        bubbles: true }));
            });
            setTimeout(function () {
              var tip = document.getElementById('vg-tooltip-element');
              result.tooltips.push(tip ? tip.textContent : '');
              if (result.tooltips.length === 2) out.textContent = JSON.stringify(result);
            }, 300);
          }, 700 * k);
        });
      }, 500);
    }, 500);
  }, 50);
})();
)js";

TEST_F(html_report, the_3d_view_turns_by_drag_and_by_its_sliders)
{
    const fs::path page = m_dir / "inclined_orbit.html";
    const auto r = run_ocpaudit("check '" + inclined_orbit_file(m_dir).string() + "' --html '" + page.string() + "'", m_dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const fs::path turned = m_dir / "inclined_orbit_turned.html";
    std::ofstream(turned) << with_script(slurp(page), turn_script);
    const auto dump = run_shell(chromium("--dump-dom 'file://" + turned.string() + "'"), m_dir);
    ASSERT_EQ(dump.status, 0) << dump.err;
    const auto result = nlohmann::json::parse(pre_text(dump.out, "turn-test"), nullptr, false);
    ASSERT_TRUE(result.is_object()) << "the script wrote no result; chromium said:\n" << dump.err;
    EXPECT_EQ(result.at("sliders"), 2) << "azimuth and elevation";
    EXPECT_NE(result.at("before"), "");
    EXPECT_NE(result.at("dragged"), result.at("before")) << "the drag turned the view";
    // NOTE: half a degree per pixel from azimuth -35, elevation 30 (html_orbit_view.cpp).
    EXPECT_EQ(result.at("azimuth"), -35 + 30) << "60 px to the right";
    EXPECT_EQ(result.at("elevation"), 30 + 10) << "20 px down";
    EXPECT_NE(result.at("top"), result.at("dragged")) << "the elevation slider turned the view";
    ASSERT_EQ(result.at("tooltips").size(), 2u);
    const std::string node_tip = result.at("tooltips")[0], state_tip = result.at("tooltips")[1];
    EXPECT_NE(node_tip.find("phase"), std::string::npos) << "3-D view node: " << node_tip;
    EXPECT_NE(node_tip.find("node"), std::string::npos) << "3-D view node: " << node_tip;
    EXPECT_TRUE(state_tip.rfind("t", 0) == 0 && state_tip.find("v") != std::string::npos)
        << "state chart node (t, v): " << state_tip;
    EXPECT_NE(state_tip, node_tip) << "the second tooltip is the state chart's";
    std::cout << "tooltips: 3-D node '" << node_tip << "', state node '" << state_tip << "'\n";
    const auto status = render_status(dump.out);
    ASSERT_TRUE(status.is_object());
    EXPECT_TRUE(status.at("errors").empty()) << status.at("errors").dump(1);
}

TEST_F(html_report, the_policy_forbids_code_from_strings_and_a_violation_fails_the_page)
{
    const fs::path page = m_dir / "inclined_orbit.html";
    const auto r = run_ocpaudit("check '" + inclined_orbit_file(m_dir).string() + "' --html '" + page.string() + "'", m_dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string html = slurp(page);
    const auto policy = html.find("Content-Security-Policy");
    ASSERT_NE(policy, std::string::npos);
    const std::string meta = html.substr(policy, html.find('>', policy) - policy);
    EXPECT_EQ(meta.find("unsafe-eval"), std::string::npos) << meta;
    EXPECT_NE(meta.find("default-src 'none'"), std::string::npos) << meta;
    EXPECT_NE(html.find("/* vega-interpreter "), std::string::npos) << "the CSP-safe interpreter is inlined";

    // NOTE: the control: the same page with one string evaluated as code, which the
    // policy blocks; the checks the page tests make must see it.
    const fs::path evil = m_dir / "inclined_orbit_eval.html";
    std::ofstream(evil) << with_script(html, "Function('return 1')();");
    const auto dump = run_shell(chromium("--enable-logging=stderr --v=0 --dump-dom 'file://" + evil.string() + "'"), m_dir);
    ASSERT_EQ(dump.status, 0) << dump.err;
    const auto status = render_status(dump.out);
    ASSERT_TRUE(status.is_object()) << dump.err;
    EXPECT_TRUE(status.at("done").get<bool>()) << "the charts still render";
    EXPECT_FALSE(status.at("errors").empty()) << "the blocked evaluation is a page error";
    EXPECT_NE(status.at("errors").dump().find("unsafe-eval"), std::string::npos) << status.at("errors").dump(1);
    EXPECT_NE(console_lines(dump.err), "") << "and a console message";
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

bool have_poppler()
{
    return std::string(OCPAUDIT_PDFINFO).size() > 0 && fs::exists(OCPAUDIT_PDFINFO)
           && std::string(OCPAUDIT_PDFTOTEXT).size() > 0 && fs::exists(OCPAUDIT_PDFTOTEXT);
}

struct printed_page {
    int pages = 0;
    double page_width = 0.0;  ///< pt
    double widest_word = 0.0; ///< the largest right edge of any word, pt
    std::string text;         ///< pdftotext's, on one line
};

/// @p page printed by headless Chromium to @p pdf (its default paper, Letter; no header or footer),
/// read back by pdfinfo and pdftotext -bbox.
printed_page print_to_pdf(const fs::path& page, const fs::path& pdf, const fs::path& dir)
{
    printed_page out;
    const auto printed = run_shell(chromium("--no-pdf-header-footer --print-to-pdf='" + pdf.string() + "' 'file://"
                                            + page.string() + "'"),
                                   dir);
    EXPECT_EQ(printed.status, 0) << printed.err;
    if (!fs::exists(pdf)) {
        ADD_FAILURE() << pdf << " was not written; chromium said:\n" << printed.err;
        return out;
    }
    const auto info = run_shell("'" + std::string(OCPAUDIT_PDFINFO) + "' '" + pdf.string() + "'", dir);
    EXPECT_EQ(info.status, 0) << info.err;
    std::smatch m;
    if (std::regex_search(info.out, m, std::regex(R"(Pages:\s+(\d+))"))) out.pages = std::stoi(m[1]);
    const fs::path words = dir / (pdf.stem().string() + "_words.html");
    const auto text = run_shell("'" + std::string(OCPAUDIT_PDFTOTEXT) + "' -bbox '" + pdf.string() + "' '" + words.string() + "'", dir);
    EXPECT_EQ(text.status, 0) << text.err;
    const std::string bbox = slurp(words);
    if (std::regex_search(bbox, m, std::regex(R"re(<page width="([0-9.]+)")re"))) out.page_width = std::stod(m[1]);
    const std::regex word(R"re(<word xMin="[0-9.]+" yMin="[0-9.]+" xMax="([0-9.]+)" yMax="[0-9.]+">([^<]*)</word>)re");
    for (auto it = std::sregex_iterator(bbox.begin(), bbox.end(), word); it != std::sregex_iterator(); ++it) {
        out.widest_word = std::max(out.widest_word, std::stod((*it)[1]));
        out.text += unescape_html((*it)[2]) + " ";
    }
    return out;
}

class printed_report : public html_report {
protected:
    void SetUp() override
    {
        html_report::SetUp();
        if (IsSkipped()) return;
        if (!have_poppler()) GTEST_SKIP() << "pdfinfo or pdftotext not found (Debian poppler-utils)";
    }
    /// The page of @p solution (under the source tree) audited with @p case_file, opened, then printed to
    /// <stem>.pdf in the test's directory.
    std::pair<page_figures, printed_page> audit_open_and_print(const std::string& solution,
                                                               const std::string& case_file, const std::string& stem)
    {
        const auto f = audit_and_open(source(solution) + " --case " + source(case_file), stem);
        return {f, print_to_pdf(m_dir / (stem + ".html"), m_dir / (stem + ".pdf"), m_dir)};
    }
};

// NOTE: the cycler's page: 5 phases, 4 knots, every table; its plots at most
// three to a page (each whole, scaled to the width), each main part on a new
// page, so more pages than charts / 3 plus the parts, and fewer than a page per chart
// plus a page per table.
TEST_F(printed_report, the_cycler_page_prints_every_chart_to_the_page_width)
{
    const auto [f, p] = audit_open_and_print("cases/synodic_cycler/ps_cycler_primer_bracket.h5",
                                             "cases/synodic_cycler/case.json", "ps_cycler_primer_bracket");
    const fs::path pdf = m_dir / "ps_cycler_primer_bracket.pdf";
    ASSERT_GT(p.pages, 0);
    EXPECT_GT(fs::file_size(pdf), 100000u) << "the charts are in it";
    EXPECT_GE(static_cast<std::size_t>(p.pages), f.charts / 3 + 4) << "summary, plots, checks, tables, provenance";
    EXPECT_LE(static_cast<std::size_t>(p.pages), f.charts + 12);
    EXPECT_GT(p.page_width, 0.0);
    EXPECT_LE(p.widest_word, p.page_width) << "nothing runs off the page's width";
    // The chart's own text (titles and axes drawn in the SVG), the checks table's,
    // the tables'.
    for (const char* words : {"Costates: the nodes", "Trajectory in the ecliptic plane", "t (TU)", "interpolant",
                              "hamiltonian_spread", "feasibility", "Table 6 form", "Provenance"})
        EXPECT_NE(p.text.find(words), std::string::npos) << "'" << words << "' is not in the printed page";
    EXPECT_EQ(p.text.find("Text report"), std::string::npos) << "the text report (a <details>) is not printed";
    std::cout << "printed " << pdf << ": " << p.pages << " pages, " << fs::file_size(pdf) << " bytes, " << f.charts
              << " charts; widest word ends at " << p.widest_word << " of " << p.page_width << " pt\n";
}

TEST_F(printed_report, the_3d_flyby_page_prints_its_views_without_the_controls)
{
    const auto [f, p] =
        audit_open_and_print("cases/earth_mars_flyby_3d/flyby_3d_40.h5", "cases/earth_mars_flyby_3d/case.json", "flyby_3d_40");
    const fs::path pdf = m_dir / "flyby_3d_40.pdf";
    ASSERT_GT(p.pages, 0);
    EXPECT_LE(p.widest_word, p.page_width) << "nothing runs off the page's width";
    EXPECT_NE(p.text.find("Trajectory in 3-D"), std::string::npos);
    EXPECT_NE(p.text.find("mars"), std::string::npos) << "the orbits' labels, drawn in the 3-D view";
    EXPECT_EQ(p.text.find("azimuth (deg)"), std::string::npos) << "the sliders are not printed";
    std::cout << "printed " << pdf << ": " << p.pages << " pages, " << f.charts << " charts\n";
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
