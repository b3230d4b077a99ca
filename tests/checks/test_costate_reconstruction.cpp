// Costates reconstructed for a primal-only file (checks/costate_reconstruction.hpp).
//
// The conditions. Along an extremal of the sail problem (thesis chapter III,
// eq. 2; H = F + lambda . f) the costates obey lambda' = -dH/dx = -(df/dx)^T lambda:
// linear and homogeneous in lambda (F is a constant, 1 for minimum time and 0
// for a Mayer cost, so it never enters dH/dx), hence lambda(t) = Phi(t, t0) lambda0
// along the file's own trajectory. Where the cone angle is off its bounds the
// minimum principle makes H stationary, dH/dalpha = 0, which with lambda = Phi lambda0
// is one linear equation in lambda0 per node; for minimum time with free final
// time H = 1 + lambda . f = 0 at every node adds N inhomogeneous equations that fix
// the scale. The least-squares lambda0 of these equations is the file's own when
// the file is an extremal: the committed references cases/earth_mars_rendezvous/
// rendezvous_{40,60}.h5, cases/earth_mars_flyby/flyby_{16,40}.h5 and cases/
// mars_earth_rendezvous/rendezvous_40.h5 are exact extremals (producers/generator:
// indirect shooting, costates with H = 0 to 1e-13), so their costates, removed
// and reconstructed, come back to the integration's accuracy; a control moved off
// the extremal by a smooth bump leaves a stationarity residual no lambda0 removes.

#include "ocpaudit/audit/audit.hpp"
#include "ocpaudit/case_tools/corruption.hpp"
#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/checks/audit.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/checks/costate_reconstruction.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/importers/solution_reader.hpp"
#include "ocpaudit/testing/extremal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <utility>
#include <string>
#include <vector>

namespace ocpaudit {
namespace {

const std::filesystem::path cases_dir = std::filesystem::path(OCPAUDIT_SOURCE_DIR) / "cases";

solution read(const std::string& relative) { return read_solution_in_process((cases_dir / relative).string()); }

solution without_costates(solution sol)
{
    for (auto& ph : sol.phases) {
        ph.costates.reset();
        ph.hamiltonian.reset();
    }
    return sol;
}

costate_reconstruction_settings reference_settings()
{
    costate_reconstruction_settings s;
    s.integrator = default_audit_settings().integrators.front();
    return s;
}

/// max |a - b| / max |b|: the recovery error of reconstructed costates @p a against the file's @p b.
double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

const check_result& find(const audit_document& doc, const std::string& name)
{
    const check_result* c = doc.find_check(name);
    if (!c) throw std::runtime_error("no check " + name);
    return *c;
}

/// The optimality checks: the ones that read the costates.
const std::vector<std::string> optimality_checks{"hamiltonian_spread", "hamiltonian_zero", "second_order",
                                                 "steering_law", "adjoint"};

struct extremal_file {
    std::string case_dir;
    std::string file;
};

void PrintTo(const extremal_file& e, std::ostream* out) { *out << e.case_dir << "/" << e.file; }

class exact_extremal : public ::testing::TestWithParam<extremal_file> {};

TEST_P(exact_extremal, costates_removed_are_recovered_to_1e_6)
{
    const solution sol = read(GetParam().case_dir + "/" + GetParam().file);
    ASSERT_EQ(sol.cost, cost_kind::minimum_time);
    const auto m = make_model(sol.model, sol.parameters);
    const phase& ph = sol.phases.at(0);
    ASSERT_TRUE(ph.costates);
    phase primal = ph;
    primal.costates.reset();
    const phase_costate_reconstruction r = reconstruct_phase_costates(*m, primal, sol.cost, reference_settings());
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_EQ(r.scale_rule, costate_scale_rule::hamiltonian_zero) << "minimum time: H = 0 fixes the scale";
    EXPECT_EQ(r.hamiltonian_rows, ph.nodes());
    const double error = relative_error(r.costates, *ph.costates);
    std::cout << GetParam().file << ": recovery " << error << ", stationarity residual " << r.stationarity_residual
              << ", H residual " << r.hamiltonian_residual << ", determinacy " << r.determinacy << ", "
              << r.interior_nodes << " interior nodes, " << r.refinements << " refinements (last change "
              << r.refinement_change << ")\n";
    EXPECT_LT(error, 1e-6) << "the file is an exact extremal: its costates are the only ones meeting the conditions";
    EXPECT_LT(r.stationarity_residual, 1e-6);
    EXPECT_LT(r.hamiltonian_residual, 1e-6);
    EXPECT_GT(r.determinacy, 1e-8) << "the nodes fix lambda0: a well-posed reconstruction";
}

INSTANTIATE_TEST_SUITE_P(committed, exact_extremal,
                         ::testing::Values(extremal_file{"earth_mars_rendezvous", "rendezvous_40.h5"},
                                           extremal_file{"earth_mars_rendezvous", "rendezvous_60.h5"},
                                           extremal_file{"earth_mars_flyby", "flyby_16.h5"},
                                           extremal_file{"earth_mars_flyby", "flyby_40.h5"},
                                           extremal_file{"mars_earth_rendezvous", "rendezvous_40.h5"}));

/// @p sol with its costates removed, audited with its case under --reconstruct-costates.
audit_document audit_reconstructed(const solution& sol, const std::string& case_dir,
                                   std::optional<interpolant_kind> interpolant = std::nullopt)
{
    const case_definition c = load_case(cases_dir / case_dir / "case.json");
    audit_settings settings = settings_for_case(c);
    settings.reconstruct_costates = true;
    settings.interpolant = interpolant;
    const auto m = make_model(sol.model, sol.parameters);
    return audit(without_costates(sol), *m, &c, settings);
}

TEST(reconstructed_audit, a_primal_only_flyby_passes_with_the_lagrange_verdict)
{
    for (const char* file : {"flyby_16.h5", "flyby_40.h5"}) {
        SCOPED_TRACE(file);
        const audit_document doc = audit_reconstructed(read(std::string("earth_mars_flyby/") + file), "earth_mars_flyby");
        EXPECT_EQ(doc.verdict_name(), "pass");
        EXPECT_EQ(doc.interpolant, "lagrange") << "auto picks by the file's own costates: a primal-only file's verdict "
                                                  "interpolant is lagrange, reconstructed costates or not";
        ASSERT_TRUE(doc.solution);
        EXPECT_EQ(doc.solution->costates, "reconstructed");
        EXPECT_EQ(doc.solution->phases.at(0).costates_source, "reconstructed");
        EXPECT_FALSE(doc.solution->phases.at(0).costates) << "the file itself has none";
        const auto& rec = find(doc, "costate_reconstruction");
        EXPECT_EQ(rec.status, check_status::pass) << rec.detail;
        EXPECT_LT(rec.value, 1e-9) << "an exact extremal: dH/dalpha = 0 and H = 0 at every node to rounding";
        for (const auto& name : optimality_checks) {
            const auto& c = find(doc, name);
            EXPECT_EQ(c.status, check_status::pass) << name << " " << c.value << " " << c.detail;
            EXPECT_NE(c.detail.find("costates reconstructed"), std::string::npos) << name << ": " << c.detail;
        }
    }
}

TEST(reconstructed_audit, the_rendezvous_extremals_pass_once_the_verdict_steers_by_the_reconstructed_costates)
{
    for (const char* file : {"rendezvous_40.h5", "rendezvous_60.h5"}) {
        SCOPED_TRACE(file);
        const solution sol = read(std::string("earth_mars_rendezvous/") + file);
        // Asked for: the steering interpolant on the reconstructed costates flies the
        // trajectory as the file's own costates do (its case expects a pass).
        const audit_document steered = audit_reconstructed(sol, "earth_mars_rendezvous", interpolant_kind::steering);
        EXPECT_EQ(steered.verdict_name(), "pass");
        EXPECT_EQ(steered.interpolant, "steering");
        EXPECT_NE(find(steered, "feasibility").detail.find("costates reconstructed"), std::string::npos)
            << "the verdict's controls came from the reconstructed costates";
        // By default the verdict stays lagrange, as for any primal-only file: the
        // Lagrange interpolant of the node controls misses the sharp turn (feasibility
        // 1.6e-2 at 40 nodes, 4.2e-3 at 60), with or without the reconstruction.
        const audit_document lagrange = audit_reconstructed(sol, "earth_mars_rendezvous");
        EXPECT_EQ(lagrange.interpolant, "lagrange");
        const case_definition c = load_case(cases_dir / "earth_mars_rendezvous" / "case.json");
        const auto m = make_model(sol.model, sol.parameters);
        const audit_document flagless = audit(without_costates(sol), *m, &c, settings_for_case(c));
        // Feasibility is judged by witnesses (issue 17, item 3): without costates only
        // the node-value interpolants are witnesses and all miss the turn; with the
        // reconstructed costates the steering law agrees with the node controls, so
        // the steering reconstruction is a witness too, and it flies the trajectory.
        EXPECT_EQ(find(flagless, "feasibility").status, check_status::fail);
        const check_result& witnessed = find(lagrange, "feasibility");
        EXPECT_EQ(witnessed.status, check_status::pass) << witnessed.detail;
        EXPECT_TRUE(witnessed.where.ends_with("/steering")) << witnessed.where;
        EXPECT_NE(witnessed.detail.find("costates reconstructed"), std::string::npos) << witnessed.detail;
        for (const char* name : {"costate_reconstruction", "hamiltonian_spread", "hamiltonian_zero", "second_order",
                                 "steering_law"})
            EXPECT_EQ(find(lagrange, name).status, check_status::pass) << name << " " << find(lagrange, name).detail;
    }
}

/// alpha_i + 0.05 exp(-((t_i - t_m) / w)^2) at every node: a smooth bump of
/// 0.05 rad (2.9 deg) centred mid-arc, a tenth of the arc wide.
solution bumped(solution sol)
{
    for (auto& ph : sol.phases) {
        const double tm = 0.5 * (ph.t0() + ph.tf()), w = 0.1 * (ph.tf() - ph.t0());
        for (Eigen::Index i = 0; i < ph.nodes(); ++i)
            ph.controls(i, 0) += 0.05 * std::exp(-std::pow((ph.time(i) - tm) / w, 2));
    }
    return sol;
}

TEST(corrupted_control, a_smooth_bump_of_0_05_rad_leaves_a_residual_no_costates_remove)
{
    // NOTE: off the extremal by d(t), dH/dalpha = H_aa d + O(d^2): with H_aa of the
    // size of the gradient's own terms the relative residual is ~ d, here 0.05 at the
    // bump's peak less what a refitted lambda0 absorbs (a 4-parameter family cannot
    // follow a bump a tenth of the arc wide).
    for (const auto& [case_dir, file] : {std::pair{"earth_mars_flyby", "flyby_40.h5"},
                                         std::pair{"earth_mars_rendezvous", "rendezvous_60.h5"}}) {
        SCOPED_TRACE(file);
        const audit_document doc = audit_reconstructed(bumped(read(std::string(case_dir) + "/" + file)), case_dir);
        const auto& rec = find(doc, "costate_reconstruction");
        std::cout << file << " with the bump: residual " << rec.value << "; steering_law "
                  << find(doc, "steering_law").value << " deg\n";
        EXPECT_EQ(rec.status, check_status::fail) << rec.detail;
        EXPECT_GT(rec.value, 2e-2);
        EXPECT_EQ(find(doc, "steering_law").status, check_status::fail)
            << "the law at the reconstructed costates is the unbumped control";
        EXPECT_EQ(doc.verdict_name(), "fail");
    }
}

TEST(corrupted_control, the_case_tools_control_corruptions_are_caught_on_the_reconstructed_costates)
{
    // cases/tools (ocpaudit_corrupt): control-5deg moves one interior node by 5 deg
    // (0.087 rad), steering-drift adds a drift growing linearly to 3 deg (0.052 rad)
    // at the final node. A refitted lambda0 absorbs part of either (a linear drift
    // on the flyby almost all of its stationarity, 1.6e-3, though not H = 0, 2.2e-2;
    // one node of the rendezvous moved by 5 deg leaves 7.5e-3 at an uncertainty of
    // 0.2), so the reconstruction is not always the check that fails; what must hold
    // is that no confident costates pass them: costate_reconstruction fails, or it is
    // inconclusive and an optimality check on the reconstructed costates fails.
    for (const char* name : {"control-5deg", "steering-drift"}) {
        for (const auto& [case_dir, file] : {std::pair{"earth_mars_flyby", "flyby_40.h5"},
                                             std::pair{"earth_mars_rendezvous", "rendezvous_60.h5"}}) {
            SCOPED_TRACE(std::string(name) + " " + file);
            solution sol = read(std::string(case_dir) + "/" + file);
            case_tools::find_corruption(name).apply(sol);
            const audit_document doc = audit_reconstructed(sol, case_dir);
            const auto& rec = find(doc, "costate_reconstruction");
            std::string failing;
            bool optimality_fails = false;
            for (const auto& c : doc.checks)
                if (c.status == check_status::fail) {
                    failing += " " + c.name;
                    optimality_fails = optimality_fails
                                       || std::find(optimality_checks.begin(), optimality_checks.end(), c.name)
                                              != optimality_checks.end();
                }
            std::cout << name << " on " << file << ": costate_reconstruction " << rec.value << " ("
                      << to_string(rec.status) << "), steering_law " << find(doc, "steering_law").value
                      << " deg; failing:" << failing << "\n";
            EXPECT_NE(rec.status, check_status::pass) << rec.detail;
            EXPECT_TRUE(rec.status == check_status::fail || optimality_fails) << failing;
            EXPECT_EQ(doc.verdict_name(), "fail");
        }
    }
}

TEST(mayer, the_scale_is_unit_norm_and_the_sign_the_one_under_which_the_controls_minimise_h)
{
    // The rendezvous extremal minimises tf; written as a Mayer cost (phi = tf, F = 0)
    // it is the same extremal with lambda fixed only up to a positive factor (the
    // multiplier of phi). The homogeneous equations give the direction; |lambda0| = 1
    // the scale; of +-lambda0 the minimum principle keeps the one under which the
    // file's controls minimise H = lambda . f: the file's own sign.
    solution sol = read("earth_mars_rendezvous/rendezvous_40.h5");
    sol.cost = cost_kind::mayer;
    const auto m = make_model(sol.model, sol.parameters);
    phase primal = sol.phases.at(0);
    const Eigen::MatrixXd file = *primal.costates / primal.costates->row(0).norm();
    primal.costates.reset();
    const phase_costate_reconstruction r = reconstruct_phase_costates(*m, primal, sol.cost, reference_settings());
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_EQ(r.scale_rule, costate_scale_rule::unit_norm);
    EXPECT_NEAR(r.initial.norm(), 1.0, 1e-14);
    std::cout << "rendezvous_40 as Mayer: recovery " << relative_error(r.costates, file) << ", gap "
              << r.minimum_principle_gap << " (other sign " << r.other_sign_gap << "), determinacy " << r.determinacy
              << "\n";
    EXPECT_LT(relative_error(r.costates, file), 1e-6) << "the file's costates over |lambda(t0)|, sign included";
    EXPECT_LT(r.minimum_principle_gap, 1e-9) << "the node controls are the law's: H at its minimum";
    EXPECT_GT(r.other_sign_gap, 1.0) << "-lambda makes the controls maximise H";

    // The committed Mayer file (the synodic cycler, 5 phases): each phase gets its own
    // lambda0 (no knot condition joins them), compared with its costates normalised alike.
    const solution cycler = read("synodic_cycler/ps_cycler_primer_bracket.h5");
    ASSERT_EQ(cycler.cost, cost_kind::mayer);
    const auto mc = make_model(cycler.model, cycler.parameters);
    for (std::size_t p = 0; p < cycler.phases.size(); ++p) {
        phase ph = cycler.phases[p];
        const Eigen::MatrixXd own = *ph.costates / ph.costates->row(0).norm();
        ph.costates.reset();
        const auto rp = reconstruct_phase_costates(*mc, ph, cycler.cost, reference_settings());
        ASSERT_TRUE(rp.success) << rp.message;
        EXPECT_LT(relative_error(rp.costates, own), 1e-3)
            << "phase " << p << ": the producer's costate estimate, to its own accuracy (2e-4 measured)";
        EXPECT_GT(rp.costates.row(0).dot(own.row(0)), 0.0) << "phase " << p << ": the file's sign";
    }
}

TEST(ill_posed, a_coasting_arc_fixes_only_h_and_gives_no_confident_answer)
{
    // The sail edge-on at every node (alpha = -pi/2, its bound): no node gives a
    // stationarity equation, and H = 1 + lambda . f = 0 is one equation, not N: with
    // the control fixed, H is constant along every solution of lambda' = -dH/dx, so
    // the N rows f_i^T Phi_i are one row N times. Three of the four directions of
    // lambda0 are free: the determinacy is 0 to rounding.
    const double a = 1.0;
    solution coast = testing::kepler_circular(20, a, 2.0);
    coast.cost = cost_kind::minimum_time;
    coast.parameters["beta"] = 0.17;
    coast.phases[0].controls.setConstant(-std::acos(0.0));
    const auto m = make_model(coast.model, coast.parameters);
    const auto r = reconstruct_phase_costates(*m, coast.phases[0], coast.cost, reference_settings());
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_EQ(r.interior_nodes, 0);
    std::cout << "coasting arc: determinacy " << r.determinacy << ", uncertainty " << r.uncertainty << "\n";
    EXPECT_LT(r.determinacy, 1e-10);
    EXPECT_FALSE(well_posed(r, 0.1));
    audit_settings settings = default_audit_settings();
    settings.reconstruct_costates = true;
    const audit_document doc = audit(coast, *m, nullptr, settings);
    const auto& rec = find(doc, "costate_reconstruction");
    EXPECT_EQ(rec.status, check_status::inconclusive) << rec.detail;
    EXPECT_NE(rec.detail.find("ill-posed"), std::string::npos) << rec.detail;
    for (const auto& name : optimality_checks)
        EXPECT_NE(find(doc, name).status, check_status::pass) << name << ": a guess of many must not pass";
    EXPECT_NE(doc.verdict_name(), "pass");
}

TEST(ill_posed, the_sail_off_gives_no_equation_and_the_optimality_checks_skip)
{
    // beta = 0: the control does not enter f, dH/dalpha = 0 for every lambda, so no
    // node says anything about the costates (and a Mayer cost has no H = 0 to add).
    const double a = 1.524;
    const solution kepler = testing::kepler_circular(20, a, 2.0 * 3.141592653589793 * std::pow(a, 1.5));
    const auto m = make_model(kepler.model, kepler.parameters);
    audit_settings settings = default_audit_settings();
    settings.reconstruct_costates = true;
    const audit_document doc = audit(kepler, *m, nullptr, settings);
    const auto& rec = find(doc, "costate_reconstruction");
    EXPECT_EQ(rec.status, check_status::inconclusive) << rec.detail;
    EXPECT_NE(rec.detail.find("not reconstructed"), std::string::npos) << rec.detail;
    EXPECT_EQ(find(doc, "steering_law").status, check_status::skipped);
    EXPECT_EQ(doc.solution->costates, "none");
}

TEST(reconstructed_audit, the_files_own_hamiltonian_is_not_compared_with_reconstructed_costates)
{
    // The producer's H belongs to its costates; reconstructed ones carry their rule's
    // scale (|lambda0| = 1 for a Mayer cost, the file's H times 1 / |lambda_file(t0)|).
    solution sol = read("earth_mars_flyby/flyby_40.h5");
    ASSERT_TRUE(sol.phases[0].hamiltonian);
    sol.phases[0].costates.reset(); // the hamiltonian dataset stays
    const auto m = make_model(sol.model, sol.parameters);
    audit_settings settings = default_audit_settings();
    settings.reconstruct_costates = true;
    const audit_document doc = audit(sol, *m, nullptr, settings);
    const auto& h = find(doc, "hamiltonian_file");
    EXPECT_EQ(h.status, check_status::skipped);
    EXPECT_NE(h.detail.find("reconstructed, not the producer's"), std::string::npos) << h.detail;
    EXPECT_EQ(doc.verdict_name(), "pass");
}

TEST(reconstructed_audit, without_the_flag_or_with_file_costates_nothing_changes)
{
    const solution sol = read("earth_mars_flyby/flyby_16.h5");
    const auto m = make_model(sol.model, sol.parameters);
    const audit_document off = audit(without_costates(sol), *m, nullptr, default_audit_settings());
    EXPECT_EQ(find(off, "costate_reconstruction").status, check_status::skipped);
    EXPECT_EQ(find(off, "steering_law").status, check_status::skipped);
    EXPECT_EQ(off.solution->costates, "none");
    audit_settings on = default_audit_settings();
    on.reconstruct_costates = true;
    const audit_document own = audit(sol, *m, nullptr, on);
    EXPECT_EQ(find(own, "costate_reconstruction").status, check_status::skipped);
    EXPECT_EQ(own.solution->costates, "file");
    EXPECT_EQ(find(own, "steering_law").detail.find("reconstructed"), std::string::npos);
}

// Every committed solution with its costates removed, audited with its case and
// --reconstruct-costates. The figures are checks/NOTES.md's.
TEST(costate_reconstruction_figures, fails_exactly_where_the_files_own_costates_fail_the_steering_law)
{
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(cases_dir)) {
        const auto file = entry.path() / "case.json";
        if (!std::filesystem::exists(file)) continue;
        const case_definition c = load_case(file);
        for (const auto& s : c.solutions) {
            ++files;
            const solution sol = read_solution_in_process(s.file.string());
            const auto m = make_model(sol.model, sol.parameters);
            audit_settings settings = settings_for_case(c);
            settings.reconstruct_costates = true;
            const solution primal = without_costates(sol);
            const audit_document doc = audit(primal, *m, &c, settings);
            const audit_report report = run_audit(primal, *m, settings);
            const std::string label = entry.path().filename().string() + "/" + s.file.filename().string();
            std::cout << label << " (" << to_string(sol.cost) << ", " << sol.phases.size() << " phases): verdict "
                      << doc.verdict_name() << " (with the file's costates: " << s.expected.verdict << ")\n";
            for (std::size_t p = 0; p < sol.phases.size(); ++p) {
                const auto& r = report.reconstructions.at(p);
                ASSERT_TRUE(r && r->success) << label << " phase " << p << ": " << (r ? r->message : "");
                // NOTE: the fit's equations, dH/du = 0 at the nodes off their bounds, are the
                // minimum principle where H is smooth in u; where the control enters H linearly
                // (sail2d-rate: bang-bang with singular arcs) they hold on singular arcs only, and a
                // bang arc's nodes a little off the bound give equations that are false there.
                // Measured on ps_rendezvous_rate_3x30: determinacy 1.5e-3, 8.5e-5 (the bang arc)
                // and 9.6e-3, residual 1 in every phase; costate_reconstruction fails it, below.
                if (!m->capabilities().control_enters_linearly) {
                    EXPECT_GT(r->determinacy, 1e-3) << label << " phase " << p;
                }
                const auto& fails = s.expected.failing_checks;
                if (std::find(fails.begin(), fails.end(), "steering_law") == fails.end() &&
                    !m->capabilities().control_enters_linearly) {
                    EXPECT_TRUE(well_posed(*r, 0.1)) << label << " phase " << p << ": uncertainty " << r->uncertainty;
                }
                Eigen::MatrixXd own = *sol.phases[p].costates;
                if (r->scale_rule == costate_scale_rule::unit_norm) own /= own.row(0).norm();
                std::cout << "  phase " << p << ": " << to_string(r->scale_rule) << "; residual "
                          << r->stationarity_residual << ", H " << r->hamiltonian_residual << ", determinacy "
                          << r->determinacy << ", uncertainty " << r->uncertainty << ", gap " << r->minimum_principle_gap << " / " << r->other_sign_gap
                          << ", refinements " << r->refinements << ", vs the file's costates "
                          << relative_error(r->costates, own) << "\n";
            }
            for (const auto& name : {"costate_reconstruction", "feasibility", "hamiltonian_spread", "hamiltonian_zero",
                                     "second_order", "steering_law", "adjoint"})
                std::cout << "  " << name << " " << to_string(find(doc, name).status) << " " << find(doc, name).value
                          << "\n";
            const auto& fails = s.expected.failing_checks;
            // NOTE: for a control entering H linearly the fit's equations are false on bang
            // arcs (above), so it fails whatever the file's costates give; the steering law is
            // inconclusive there (it judges bang arcs only where the switching function decides).
            const bool law_fails = std::find(fails.begin(), fails.end(), "steering_law") != fails.end() ||
                                   m->capabilities().control_enters_linearly;
            EXPECT_EQ(find(doc, "costate_reconstruction").status, law_fails ? check_status::fail : check_status::pass)
                << label << ": the residual is the steering law's miss, seen without the file's costates";
        }
    }
    EXPECT_GE(files, 20);
}

} // namespace
} // namespace ocpaudit
