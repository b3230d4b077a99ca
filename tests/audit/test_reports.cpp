// The renderers read the document and nothing else: a document built by
// audit(), one built by hand, and an error document render in every format.

#include "ocpaudit/testing/extremal.hpp"

#include "ocpaudit/audit/audit.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/importers/solution_reader.hpp"
#include "ocpaudit/reports/renderers.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

namespace ocpaudit {
namespace {

TEST(reports, json_report_has_verdict_checks_errors_and_provenance)
{
    const solution sol = testing::flyby_extremal(16);
    const auto m = make_model(sol.model, sol.parameters);
    audit_document doc = audit(sol, *m, nullptr, default_audit_settings());
    doc.provenance = {"test", "flyby.h5", "00", ""};
    const auto j = nlohmann::json::parse(render("json", doc));
    EXPECT_EQ(j.at("verdict"), "pass");
    ASSERT_EQ(j.at("checks").size(), doc.checks.size());
    for (const auto& c : j.at("checks"))
        for (const char* key : {"name", "status", "value", "threshold"}) EXPECT_TRUE(c.contains(key)) << key;
    // primary interpolant with each of the 6 integrators, then the other 4 with the reference
    EXPECT_EQ(j.at("propagations").size(), 10u);
    EXPECT_TRUE(j.at("propagations")[0].at("mean_square_error").contains("theta"));
    EXPECT_EQ(j.at("provenance").at("settings").at("thresholds").at("steering_law"), 0.5);
    EXPECT_EQ(j.at("provenance").at("settings").at("integrators").size(), 6u);
    EXPECT_EQ(j.at("provenance").at("input_file"), "flyby.h5");
    EXPECT_FALSE(j.contains("mission")) << "single phase, no case: the mission audit does not run";

    const std::string text = render("text", doc);
    EXPECT_NE(text.find("ocpaudit test: flyby.h5"), std::string::npos);
    EXPECT_NE(text.find("Mean-square error"), std::string::npos);
    EXPECT_NE(text.find("Verdict: PASS"), std::string::npos);
}

TEST(reports, plot_data_are_collected_only_when_asked_and_follow_the_audits_propagations)
{
    const solution sol = testing::flyby_extremal(16);
    const auto m = make_model(sol.model, sol.parameters);
    audit_settings settings = default_audit_settings();
    EXPECT_FALSE(audit(sol, *m, nullptr, settings).plots) << "the default audit collects no plot data";
    settings.collect_plot_data = true;
    const audit_document doc = audit(sol, *m, nullptr, settings);
    ASSERT_TRUE(doc.plots);
    const plot_section& plots = *doc.plots;
    ASSERT_EQ(plots.phases.size(), 1u);
    const plot_phase& ph = plots.phases[0];
    EXPECT_EQ(ph.time.size(), 16u);
    EXPECT_EQ(ph.hamiltonian.size(), 16u);
    EXPECT_EQ(ph.steering_controls.size(), 16u);
    EXPECT_EQ(ph.second_order.size(), 16u);
    EXPECT_EQ(ph.node_positions.size(), 16u);
    EXPECT_TRUE(std::isfinite(ph.hamiltonian_scale));
    std::size_t reference_records = 0;
    for (const auto& r : doc.propagations) reference_records += r.integrator == "odeint-rkf78";
    ASSERT_EQ(ph.paths.size(), reference_records) << "one sampled path per propagation of the reference integrator";
    for (const auto& path : ph.paths) {
        ASSERT_TRUE(path.success) << path.interpolant << ": " << path.message;
        EXPECT_LE(path.time.size(), plot_samples_per_phase);
        EXPECT_GT(path.time.size(), 100u);
        EXPECT_EQ(path.positions.size(), path.time.size());
        // NOTE: the sampled run stops at every node too, so at the node times it is the
        // audit's own propagation up to the integrator's tolerance (rtol 1e-11).
        for (std::size_t n = 0; n < ph.time.size(); ++n) {
            const auto at = std::find(path.time.begin(), path.time.end(), ph.time[n]);
            ASSERT_NE(at, path.time.end()) << "node " << n << " is a sample time";
            const auto s = static_cast<std::size_t>(at - path.time.begin());
            for (std::size_t i = 0; i < doc.state_names.size(); ++i)
                EXPECT_NEAR(path.states[s][i], path.node_states[n][i], 1e-8)
                    << path.interpolant << ", node " << n << ", " << doc.state_names[i];
        }
    }
    // NOTE: the flyby extremal steers by its own law: the law at the nodes is the file's control.
    for (std::size_t n = 1; n + 1 < ph.time.size(); ++n)
        EXPECT_NEAR(ph.steering_controls[n][0], ph.controls[n][0], 1e-6) << "node " << n;
}

// NOTE: the 3-D flyby's case puts Earth and Mars on their Table 9 orbits (Mars:
// a 1.524 DU, e 0.0935, i 1.85 deg): each orbit is plot_orbit_samples positions
// closing on itself, at a (1 - e^2) / (1 + e cos nu) from the Sun at true anomaly
// nu = 2 pi k / (n - 1), at most r sin i off the ecliptic.
TEST(reports, plot_data_carry_the_orbits_of_the_cases_bodies)
{
    const std::filesystem::path dir = std::filesystem::path(OCPAUDIT_SOURCE_DIR) / "cases" / "earth_mars_flyby_3d";
    const case_definition c = load_case(dir / "case.json");
    const solution sol = read_solution((dir / "flyby_3d_20.h5").string());
    const auto m = make_model(sol.model, sol.parameters);
    audit_settings settings = settings_for_case(c, default_audit_settings());
    settings.collect_plot_data = true;
    const audit_document doc = audit(sol, *m, &c, settings);
    ASSERT_TRUE(doc.plots);
    ASSERT_EQ(doc.plots->bodies.size(), 2u);
    EXPECT_EQ(doc.plots->bodies[0].name, "earth");
    EXPECT_EQ(doc.plots->bodies[1].name, "mars");
    for (const auto& b : doc.plots->bodies) {
        const body& elements = c.mission.bodies.at(b.name);
        ASSERT_EQ(b.orbit.size(), plot_orbit_samples) << b.name;
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(b.orbit.front()[i], b.orbit.back()[i], 1e-12) << b.name << " closes";
        for (std::size_t k = 0; k < b.orbit.size(); ++k) {
            const double nu = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(plot_orbit_samples - 1);
            const auto& r = b.orbit[k];
            const double radius = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
            EXPECT_NEAR(radius, elements.a * (1 - elements.e * elements.e) / (1 + elements.e * std::cos(nu)), 1e-12)
                << b.name << " at nu = " << nu;
            EXPECT_LE(std::abs(r[2]), radius * std::sin(elements.inclination) + 1e-15) << b.name;
        }
    }
    double off_ecliptic = 0.0;
    for (const auto& r : doc.plots->bodies[1].orbit) off_ecliptic = std::max(off_ecliptic, std::abs(r[2]));
    EXPECT_GT(off_ecliptic, 0.04) << "Mars's orbit is inclined: 1.52 DU sin 1.85 deg = 0.049 DU";

    // Without a case or a knot naming a body, no orbit is drawn.
    const audit_document bare = audit(sol, *m, nullptr, settings);
    ASSERT_TRUE(bare.plots);
    EXPECT_TRUE(bare.plots->bodies.empty());
}

/// A document made by hand: what a renderer must print, with no audit behind it.
audit_document hand_made()
{
    audit_document doc;
    doc.provenance = {"1.2.3", "in.h5", "ab", "case.json"};
    doc.solution = solution_summary{"m", "mayer", "", {{"beta", 0.1}}, {{"leg", 3, 0.0, 1.0, true, false, "file", ""}}, "file", {}};
    doc.solution->static_parameters = {{"nu_mars", 1.25}, {"nu_earth", -0.5}};
    doc.interpolant = "linear";
    doc.state_names = {"a", "b"};
    check_result c;
    c.name = "swingby:0:vinf";
    c.status = check_status::fail;
    c.value = 2e-5;
    c.threshold = 1e-6;
    c.unit = "VU";
    doc.checks = {c};
    doc.propagations = {{0, "odeint-rkf78", "linear", true, "", 10, 100, {1e-9, 2e-9}, {1e-5, 3e-5}, {1, 2}}};
    mission_section mission;
    mission.encounters = {{0, "mars", 3.0, 3.0, 3.0, 2.5, 40.0, 8.0, ""}};
    chain_entry chain;
    chain.mode = "file delta_v";
    chain.success = true;
    chain.final_error = std::numeric_limits<double>::quiet_NaN();
    chain.misses = {{0, "mars", true, "", 1.0, 1e-4, 15000.0, 4.4, 1.01, 14000.0, std::nullopt}};
    chain.knots = {{"swingby", "mars", "file delta_v", true, {0.0, 1e-7}, 0.0, 0.0}};
    mission.chained = {chain};
    mission.attribution = attribution_entry{true, "", {1e-4, -2e-4}, {1e-4, -2e-4}, {{1e-4, 0.0}}, {}};
    doc.mission = mission;
    doc.verdict = check_status::fail;
    return doc;
}

TEST(reports, every_format_renders_a_document_made_by_hand)
{
    const audit_document doc = hand_made();
    for (const auto& r : registered_renderers()) EXPECT_FALSE(r.render(doc).empty()) << r.format;

    const auto j = nlohmann::json::parse(render("json", doc));
    EXPECT_EQ(j.at("verdict"), "fail");
    EXPECT_EQ(j.at("provenance").at("case_file"), "case.json");
    EXPECT_FALSE(j.at("provenance").contains("settings")) << "none in the document";
    EXPECT_EQ(j.at("propagations")[0].at("max_error").at("b").at("node"), 2);
    EXPECT_TRUE(j.at("mission").at("chained")[0].at("final_error").is_null()) << "NaN is null";
    EXPECT_TRUE(j.at("mission").at("chained")[0].at("misses")[0].at("closest_approach_body_radii").is_null());
    EXPECT_EQ(j.at("solution").at("phases")[0].at("nodes"), 3);
    EXPECT_EQ(j.at("solution").at("static_parameters").at("nu_mars"), 1.25);

    const std::string text = render("text", doc);
    EXPECT_NE(text.find("case case.json"), std::string::npos);
    EXPECT_NE(text.find("static parameters: nu_earth = -0.5, nu_mars = 1.25\n"), std::string::npos) << text;
    EXPECT_NE(text.find("3.000e-05 b (2)"), std::string::npos) << "the largest error, its state and node:\n" << text;
    EXPECT_NE(text.find("Encounters (thesis Table 5 form)"), std::string::npos);
    EXPECT_NE(text.find("final drift: max |propagated - node| at the last node = -"), std::string::npos);
    EXPECT_NE(text.find("actual |miss|_inf 2.000e-04"), std::string::npos) << text;
    EXPECT_NE(text.find("Verdict: FAIL"), std::string::npos);
}

TEST(reports, an_error_document_is_verdict_error_with_no_checks)
{
    settings_summary s = summarize(default_audit_settings());
    const audit_document doc = error_document("bad.h5: found X, expected Y", {"1", "bad.h5", "", ""}, s);
    EXPECT_EQ(doc.verdict_name(), "error");
    const auto j = nlohmann::json::parse(render("json", doc));
    EXPECT_EQ(j.at("verdict"), "error");
    EXPECT_EQ(j.at("error"), "bad.h5: found X, expected Y");
    EXPECT_TRUE(j.at("checks").empty());
    EXPECT_EQ(j.at("provenance").at("settings").at("thresholds").size(), threshold_names().size());
    EXPECT_FALSE(j.contains("solution"));
    EXPECT_NE(render("text", doc).find("Verdict: ERROR"), std::string::npos);
}

TEST(reports, formats_are_looked_up_by_name)
{
    EXPECT_EQ(find_renderer("json").format, "json");
    EXPECT_EQ(find_renderer("text").format, "text");
    EXPECT_EQ(find_renderer("html").format, "html");
    EXPECT_TRUE(find_renderer("html").draws_plots);
    EXPECT_EQ(find_renderer("junit").format, "junit");
    EXPECT_FALSE(find_renderer("junit").draws_plots);
    try {
        (void)find_renderer("pdf");
        FAIL() << "no pdf renderer";
    } catch (const input_error& e) {
        EXPECT_NE(std::string(e.what()).find("json"), std::string::npos) << "names the known formats: " << e.what();
    }
}

} // namespace
} // namespace ocpaudit
