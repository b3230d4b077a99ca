// Corner conditions (Weierstrass-Erdmann) at free continuous knots.
//
// The condition. Join two arcs at a knot t_k where nothing constrains x(t_k) or
// t_k. The first variation of the cost with respect to the knot state is
// lambda(t_k-) - lambda(t_k+), and with respect to the knot time -(H(t_k-) - H(t_k+));
// both must vanish at an optimum (Bryson and Ho, 3.5), so lambda and H are
// continuous there even where the controls jump. A phase boundary that a producer
// put inside one leg (a mesh, DIDO's knots) is such a knot. An interior-point
// constraint psi(x(t_k), t_k) = 0 adds nu . dpsi/dx to the costate jump (and
// -nu . dpsi/dt to H's), which is why a knot a case's events name is skipped.
//
// The tests build files whose every per-phase check passes (each phase is an
// extremal by itself) and whose only defect is the junction.

#include "mission_solutions.hpp"
#include "ocpaudit/audit/audit.hpp"
#include "ocpaudit/cases/check_event_constraints.hpp"
#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/importers/solution_reader.hpp"
#include "ocpaudit/mission/corner_conditions.hpp"
#include "ocpaudit/testing/extremal.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

namespace ocpaudit {
namespace {

namespace odeint = boost::numeric::odeint;

const std::filesystem::path cases_dir = std::filesystem::path(OCPAUDIT_SOURCE_DIR) / "cases";

std::set<std::string> names_with(const audit_document& doc, check_status status)
{
    std::set<std::string> out;
    for (const auto& c : doc.checks)
        if (c.status == status) out.insert(c.name);
    return out;
}

const check_result& check_named(const audit_document& doc, const std::string& name)
{
    const check_result* r = doc.find_check(name);
    if (!r) throw std::runtime_error("no check " + name);
    return *r;
}

/// [r, theta, u, v, lambda_r, lambda_theta, lambda_u, lambda_v].
using extremal_state = std::array<double, 8>;

/// The Pontryagin system of the sail: x' = f(x, u*), lambda' = -dH/dx, u* the
/// model's steering law (the minimiser of H), so every sample is an extremal's.
struct extremal_rhs {
    const model& m;
    void operator()(const extremal_state& y, extremal_state& dy, double /*t*/) const
    {
        const std::span<const double> x(y.data(), 4), l(y.data() + 4, 4);
        std::array<double, 1> u{};
        m.optimal_control(x, l, u);
        m.dynamics(x, u, std::span<double>(dy.data(), 4));
        m.costate_dynamics(x, u, l, std::span<double>(dy.data() + 4, 4));
    }
};

// NOTE: g++ 12 reports Boost.Odeint's std::array stepper buffers as maybe
// uninitialised when the stepper is copied; they are written before use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
/// The extremal from @p y0 at t0 sampled at the n LGL nodes of [t0, t1] (1e-13
/// per step, RKF 7(8): the samples are the extremal's to ~1e-12, far below every
/// threshold the audit applies).
phase extremal_phase(const model& m, const extremal_state& y0, double t0, double t1, int n)
{
    phase ph;
    ph.time = lgl_times(n, t0, t1);
    std::vector<double> times(ph.time.data(), ph.time.data() + n);
    std::vector<extremal_state> out;
    extremal_state y = y0;
    odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<extremal_state>> stepper(
        odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(1e-13, 1e-13));
    odeint::integrate_times(stepper, extremal_rhs{m}, y, times.begin(), times.end(), 1e-3,
                            [&](const extremal_state& s, double) { out.push_back(s); });
    ph.states.resize(n, 4);
    ph.costates = Eigen::MatrixXd(n, 4);
    ph.controls.resize(n, 1);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < 4; ++j) {
            ph.states(i, j) = out[i][j];
            (*ph.costates)(i, j) = out[i][4 + j];
        }
        double u = 0.0;
        m.optimal_control(std::span<const double>(out[i].data(), 4), std::span<const double>(out[i].data() + 4, 4),
                          std::span<double>(&u, 1));
        ph.controls(i, 0) = u;
    }
    return ph;
}

/// The extremal from @p y0 at t0 to the time its r reaches @p radius (Newton on
/// the final time, dr/dt = u): a free final time, as the flyby's.
double time_to_radius(const model& m, const extremal_state& y0, double t0, double guess, double radius)
{
    double t1 = guess;
    for (int it = 0; it < 20; ++it) {
        const phase ph = extremal_phase(m, y0, t0, t1, 2);
        const double miss = ph.states(1, 0) - radius;
        t1 -= miss / ph.states(1, 2);
        if (std::abs(miss) < 1e-14) break;
    }
    return t1;
}
#pragma GCC diagnostic pop

extremal_state node_of(const phase& ph, Eigen::Index i)
{
    extremal_state y{};
    for (int j = 0; j < 4; ++j) {
        y[j] = ph.states(i, j);
        y[4 + j] = (*ph.costates)(i, j);
    }
    return y;
}

std::string read_text(const std::filesystem::path& p)
{
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A two-phase Earth-Mars flyby: phase 0 the committed flyby extremal (thesis
/// III.D.1.a) from its first node to half its time, phase 1 the extremal leaving
/// that same state with the costate @p knot_costate(x(t_k), lambda(t_k-)) until r
/// reaches @p a_mars. 20 nodes each.
template <class Costate>
solution two_phase_flyby(const model& m, double a_mars, Costate knot_costate)
{
    const solution flyby = testing::flyby_extremal(40);
    const phase& ref = flyby.phases.front();
    const double t_k = 0.5 * (ref.t0() + ref.tf());
    solution sol = test::empty_solution("two_phase_flyby");
    sol.parameters = flyby.parameters;
    sol.phases.push_back(extremal_phase(m, node_of(ref, 0), ref.t0(), t_k, 20));
    extremal_state y_k = node_of(sol.phases[0], 19);
    const std::array<double, 4> l = knot_costate(std::array<double, 4>{y_k[0], y_k[1], y_k[2], y_k[3]},
                                                 std::array<double, 4>{y_k[4], y_k[5], y_k[6], y_k[7]});
    std::copy(l.begin(), l.end(), y_k.begin() + 4);
    const double t_f = time_to_radius(m, y_k, t_k, ref.tf(), a_mars);
    sol.phases.push_back(extremal_phase(m, y_k, t_k, t_f, 20));
    sol.knots.push_back(knot{knot_kind::continuous, "", std::nullopt});
    return sol;
}

/// The second extremal's costate at the knot: lambda_r moved by 5 % of the largest
/// costate, then the whole vector scaled so that H = 1 + lambda . f(x, u*) = 0 again.
/// NOTE: why this one. Minimum time with a free final time makes H = 0 on every
/// extremal, so scaling lambda (which keeps the steering law and the linear adjoint)
/// would break hamiltonian_zero; rescaling a perturbed direction d by
/// c = -1 / (d . f(x, u*(d))) > 0 keeps u*(c d) = u*(d) and gives H = 0, so the new
/// phase passes every per-phase check, and is a different extremal from the same
/// state. H is 0 on both sides, so the H corner condition holds: only the costate
/// one can see the junction.
std::array<double, 4> other_extremal_costate(const model& m, const std::array<double, 4>& x,
                                             const std::array<double, 4>& lambda)
{
    const double largest = std::max({std::abs(lambda[0]), std::abs(lambda[1]), std::abs(lambda[2]), std::abs(lambda[3])});
    std::array<double, 4> d = lambda;
    d[0] += 0.05 * largest;
    double u = 0.0;
    m.optimal_control(x, d, std::span<double>(&u, 1));
    std::array<double, 4> f{};
    m.dynamics(x, std::span<const double>(&u, 1), f);
    const double df = d[0] * f[0] + d[1] * f[1] + d[2] * f[2] + d[3] * f[3];
    for (auto& v : d) v *= -1.0 / df;
    return d;
}

struct flyby_fixture : ::testing::Test {
    case_definition the_case = load_case(cases_dir / "earth_mars_flyby" / "case.json");
    std::unique_ptr<model> m;
    double a_mars = 0.0;
    solution sol;
    void SetUp() override
    {
        m = make_model("sail2d-polar", {{"beta", 0.17}, {"mu", 1.0}});
        const auto mars = std::find_if(the_case.bodies.begin(), the_case.bodies.end(),
                                       [](const case_body& b) { return b.name == "mars"; });
        ASSERT_NE(mars, the_case.bodies.end());
        a_mars = mars->a;
        sol = two_phase_flyby(*m, a_mars, [&](const std::array<double, 4>& x, const std::array<double, 4>& l) {
            return other_extremal_costate(*m, x, l);
        });
    }
};

TEST_F(flyby_fixture, one_extremal_through_a_free_knot_passes_every_check)
{
    // Phase 1 continuing with phase 0's own costate: one extremal cut in two, so
    // the knot is a mesh boundary and lambda, H are continuous to the integration's
    // rounding (1e-12).
    const solution same = two_phase_flyby(
        *m, a_mars, [](const std::array<double, 4>&, const std::array<double, 4>& l) { return l; });
    const audit_document doc = audit(same, *m, &the_case, settings_for_case(the_case));
    EXPECT_EQ(doc.verdict, check_status::pass);
    EXPECT_LT(check_named(doc, "continuous:0:costate").value, 1e-12);
    EXPECT_LT(check_named(doc, "continuous:0:hamiltonian").value, 1e-12);
}

TEST_F(flyby_fixture, another_extremal_after_the_knot_fails_only_the_costate_corner)
{
    const audit_document doc = audit(sol, *m, &the_case, settings_for_case(the_case));
    EXPECT_EQ(names_with(doc, check_status::fail), std::set<std::string>{"continuous:0:costate"})
        << "each phase is an extremal (feasibility, H, steering, adjoint pass); the junction is not";
    EXPECT_TRUE(names_with(doc, check_status::inconclusive).empty());

    // The figure by its definition: max_i |jump_i| / max(|lambda-|_inf, |lambda+|_inf).
    const Eigen::VectorXd minus = sol.phases[0].costates->row(19).transpose();
    const Eigen::VectorXd plus = sol.phases[1].costates->row(0).transpose();
    const double expected =
        (plus - minus).cwiseAbs().maxCoeff() / std::max(minus.cwiseAbs().maxCoeff(), plus.cwiseAbs().maxCoeff());
    const auto& costate = check_named(doc, "continuous:0:costate");
    EXPECT_NEAR(costate.value, expected, 1e-15);
    EXPECT_GT(costate.value, 1e3 * default_corner_costate_tolerance) << "a 5 % move of lambda_r, renormalised";
    EXPECT_EQ(costate.threshold, default_corner_costate_tolerance);
    // H = 0 on both sides (minimum time, free final time): the H condition holds.
    const auto& h = check_named(doc, "continuous:0:hamiltonian");
    EXPECT_EQ(h.status, check_status::pass);
    EXPECT_LT(h.value, 1e-11);
}

TEST_F(flyby_fixture, without_a_case_the_jump_is_inconclusive_not_a_failure)
{
    // Nobody says whether the knot carries an interior-point constraint, which
    // would make the jump legitimate: not a failure, but not a pass either.
    const audit_document doc = audit(sol, *m, nullptr, default_audit_settings());
    EXPECT_TRUE(names_with(doc, check_status::fail).empty());
    EXPECT_EQ(names_with(doc, check_status::inconclusive), std::set<std::string>{"continuous:0:costate"});
    EXPECT_EQ(doc.verdict, check_status::inconclusive);
    EXPECT_NE(check_named(doc, "continuous:0:costate").detail.find("give --case"), std::string::npos);
    EXPECT_EQ(check_named(doc, "continuous:0:hamiltonian").status, check_status::pass)
        << "a jump below the threshold passes with or without a case";
}

TEST_F(flyby_fixture, a_knot_a_case_event_names_is_skipped_with_the_reason)
{
    // The flyby case plus an interior-point condition on phase 0's end (r_f_p0 is
    // read at knot 0's left side): the costates may jump there by nu . dpsi/dx.
    std::string text = read_text(cases_dir / "earth_mars_flyby" / "case.json");
    const std::string anchor = "\"constraints\": [";
    const auto at = text.find(anchor);
    ASSERT_NE(at, std::string::npos);
    text.insert(at + anchor.size(), R"json({"name": "knot_radius", "expression": "r_f_p0", "lower": 1.0,
        "upper": 1.6, "on": "solution"},)json");
    const case_definition named = parse_case(text, "flyby_with_knot.json", cases_dir / "earth_mars_flyby");
    EXPECT_EQ(knots_named_by_events(named, sol), (std::map<std::size_t, std::vector<std::string>>{{0, {"knot_radius"}}}));

    const audit_document doc = audit(sol, *m, &named, settings_for_case(named));
    for (const char* name : {"continuous:0:costate", "continuous:0:hamiltonian"}) {
        const auto& r = check_named(doc, name);
        EXPECT_EQ(r.status, check_status::skipped) << name;
        EXPECT_NE(r.detail.find("knot_radius"), std::string::npos) << r.detail;
        EXPECT_NE(r.detail.find("interior-point"), std::string::npos) << r.detail;
    }
    EXPECT_EQ(doc.verdict, check_status::pass);
}

TEST(corner_conditions, a_mayer_phase_with_its_costates_scaled_by_1_25_fails_only_the_corner)
{
    // The committed synodic cycler (Mayer, cost V_inf(Mars) + V_inf(Earth)). With
    // F = 0 the costates have no scale of their own: c lambda keeps the adjoint
    // (linear, homogeneous), the steering law (a ratio of costates) and a constant
    // H = c lambda . f, so phase 4 scaled by 1.25 is still an extremal by every
    // per-phase check. At knot 3 (inside the return leg, which no event names):
    // costate: |1.25 lambda - lambda| / (1.25 |lambda|) = 0.25 / 1.25 = 0.2;
    // H:       |1.25 H - H| / (1.25 |H|) = 0.2 (the phase scale max |lambda . f| is |H|).
    const auto dir = cases_dir / "synodic_cycler";
    const case_definition c = load_case(dir / "case.json");
    const solution ref = read_solution_in_process((dir / "ps_cycler_primer_bracket.h5").string());
    ASSERT_EQ(ref.cost, cost_kind::mayer);
    ASSERT_EQ(ref.phases.size(), 5u);
    ASSERT_EQ(ref.knots[3].kind, knot_kind::continuous);
    const auto m = make_model(ref.model, ref.parameters);
    solution scaled = ref;
    *scaled.phases[4].costates *= 1.25;
    if (scaled.phases[4].hamiltonian) *scaled.phases[4].hamiltonian *= 1.25; // H = lambda . f, as the producer writes it
    if (scaled.phases[4].control_multipliers) *scaled.phases[4].control_multipliers *= 1.25;

    const audit_document before = audit(ref, *m, &c, settings_for_case(c));
    const audit_document after = audit(scaled, *m, &c, settings_for_case(c));
    EXPECT_EQ(check_named(before, "continuous:3:costate").status, check_status::pass);
    EXPECT_EQ(check_named(before, "continuous:3:hamiltonian").status, check_status::pass);
    std::set<std::string> expected = names_with(before, check_status::fail);
    expected.insert({"continuous:3:costate", "continuous:3:hamiltonian"});
    EXPECT_EQ(names_with(after, check_status::fail), expected);
    EXPECT_EQ(names_with(after, check_status::inconclusive), names_with(before, check_status::inconclusive));
    // The reference's own jump there is 1.3e-9 (costate) and 6.3e-8 (H): that much off 0.2.
    EXPECT_NEAR(check_named(after, "continuous:3:costate").value, 0.2, 1e-7);
    EXPECT_NEAR(check_named(after, "continuous:3:hamiltonian").value, 0.2, 1e-6);
}

TEST(corner_conditions, the_knots_an_event_names_are_read_at_its_variables_sides)
{
    // Three phases, legs outbound (phases 0, 1) and inbound (phase 2): knot 0 is
    // inside outbound, knot 1 the legs' boundary.
    auto sol = test::empty_solution("legs");
    sol.phases.push_back(test::circular_arc(1.0, 0.0, 0.0, 1.0, 5));
    sol.phases.push_back(test::circular_arc(1.0, 1.0, 1.0, 2.0, 5));
    sol.phases.push_back(test::circular_arc(1.0, 2.0, 2.0, 3.0, 5));
    sol.phases[0].name = "outbound.0";
    sol.phases[1].name = "outbound.1";
    sol.phases[2].name = "inbound";
    sol.knots.assign(2, knot{knot_kind::continuous, "", std::nullopt});
    const auto c = parse_case(R"json({
  "name": "legs", "description": "knots named by events",
  "model": {"id": "sail2d-polar", "parameters": {"beta": 0.0, "mu": 1.0}},
  "cost": "minimum-time", "phases": 3, "legs": ["outbound", "inbound"],
  "events": {"tolerance": 1e-6, "constraints": [
    {"name": "leg_end", "expression": "r_f_outbound", "lower": 1, "upper": 1, "on": "solution"},
    {"name": "leg_link", "expression": "t_0_inbound - t_f_outbound", "lower": 0, "upper": 0, "on": "solution"},
    {"name": "first_end", "expression": "r_f_p0", "lower": 1, "upper": 1, "on": "solution"},
    {"name": "whole", "expression": "r_0_p0 + r_f + t_f + r_0_outbound + r_f_inbound", "lower": 0, "on": "solution"},
    {"name": "last_start", "expression": "v_0_p2", "lower": 0, "on": "solution"},
    {"name": "last_end", "expression": "r_f_p2", "lower": 0, "on": "solution"}
  ]},
  "solutions": [{"file": "x.h5", "expected": {"verdict": "pass"}}]
})json",
                              "legs.json", "/cases/legs");
    // r_0_p0, r_0_outbound: the first phase's start; r_f, t_f, r_f_p2, r_f_inbound: the
    // last phase's end; neither is a knot's side.
    const std::map<std::size_t, std::vector<std::string>> expected{{0, {"first_end"}},
                                                                   {1, {"leg_end", "leg_link", "last_start"}}};
    EXPECT_EQ(knots_named_by_events(c, sol), expected);
}

TEST(corner_conditions, knots_without_costates_are_skipped_with_the_reason)
{
    // Keplerian arcs (tests/mission/mission_solutions.hpp) carry no costates.
    auto sol = test::empty_solution("no_costates");
    sol.phases.push_back(test::circular_arc(1.0, 0.0, 0.0, 1.0, 5));
    sol.phases.push_back(test::circular_arc(1.0, 1.0, 1.0, 2.0, 5));
    sol.knots.push_back(knot{knot_kind::continuous, "", std::nullopt});
    mission_settings settings = default_mission_settings();
    settings.event_knots.emplace();
    const auto results = check_corner_conditions(sol, test::planar_sail(), 0, settings);
    ASSERT_EQ(results.size(), 2u);
    for (const auto& r : results) {
        EXPECT_EQ(r.status, check_status::skipped) << r.name;
        EXPECT_EQ(r.detail, "phase 0 has no costates");
    }
    EXPECT_EQ(results[0].name, "continuous:0:costate");
    EXPECT_EQ(results[1].name, "continuous:0:hamiltonian");
}

} // namespace
} // namespace ocpaudit
