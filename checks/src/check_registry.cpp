#include "ocpaudit/checks/check_registry.hpp"

#include "ocpaudit/checks/checks.hpp"

#include <utility>

namespace ocpaudit {

namespace {

constexpr const char* canonical = "canonical (DU, rad, DU/TU)";
constexpr const char* h_scale = "relative to max(|F|, max |lambda.f|)";

/// A threshold kept in audit_thresholds: its default is the member's initialiser
/// (audit_settings.hpp holds the measurements behind each).
threshold_definition member_threshold(std::string name, double audit_thresholds::*member, std::string unit,
                                      std::string reason)
{
    return {std::move(name), audit_thresholds{}.*member, std::move(unit), std::move(reason), member};
}

/// A node check whose own threshold is @p own; @p more are further thresholds it reads.
check_definition node_check(std::string name, std::string unit, std::string reason, threshold_definition own,
                            node_check_function run, std::vector<threshold_definition> more = {})
{
    check_definition d{std::move(name), std::move(unit), std::move(reason), own.default_value, {std::move(own)}, run};
    for (auto& t : more) d.thresholds.push_back(std::move(t));
    return d;
}

} // namespace

// NOTE: the definitions of the checks whose files predate the registry. A new
// check defines its `<name>_check()` in its own file instead.

check_definition feasibility_check()
{
    return node_check(
        "feasibility", canonical,
        "largest |propagated - node| state error, reference integrator, verdict's interpolant; inconclusive when "
        "the integrators spread by more than integrator_agreement",
        member_threshold("feasibility", &audit_thresholds::feasibility, "DU, rad, DU/TU",
                         "the exact rendezvous extremal at 40 LGL nodes misses by 1.5e-6; a 1e-3 DU error must fail"),
        [](const node_check_context& c) { return check_feasibility(c.primary, c.state_names, c.settings.thresholds); },
        {member_threshold("integrator_agreement", &audit_thresholds::integrator_agreement, "DU, rad, DU/TU",
                          "100x below feasibility, so the integrators' own spread (1.1e-8 to 1.3e-8) cannot decide "
                          "a pass")});
}

check_definition control_bounds_check()
{
    return node_check(
        "control_bounds", "rad beyond bound",
        "largest excess over the model's control bounds at the nodes and at --samples points per interval",
        member_threshold("control_bounds", &audit_thresholds::control_bounds, "rad",
                         "NLP solvers meet bounds to their constraint tolerance (~1e-8)"),
        [](const node_check_context& c) {
            return check_control_bounds(c.sol, c.m, c.interpolant, c.settings.samples_per_interval,
                                        c.settings.thresholds.control_bounds);
        });
}

check_definition hamiltonian_spread_check()
{
    return node_check("hamiltonian_spread", h_scale,
                      "(max H - min H) / scale at the nodes, per phase, from the file's costates",
                      member_threshold("hamiltonian_spread", &audit_thresholds::hamiltonian_spread, "relative",
                                       "relative (a Mayer problem's costates have any scale); the reference "
                                       "extremals give 1e-12"),
                      [](const node_check_context& c) {
                          return check_hamiltonian_spread(c.sol, c.m, c.settings.thresholds.hamiltonian_spread);
                      });
}

check_definition hamiltonian_zero_check()
{
    return node_check("hamiltonian_zero", h_scale, "max |H| / scale; minimum time only (free final time, F = 1)",
                      member_threshold("hamiltonian_zero", &audit_thresholds::hamiltonian_zero, "relative",
                                       "H = 0 along a free-final-time extremal"),
                      [](const node_check_context& c) {
                          return check_hamiltonian_zero(c.sol, c.m, c.settings.thresholds.hamiltonian_zero,
                                                        c.settings.time_dependent_events);
                      });
}

check_definition hamiltonian_file_check()
{
    return node_check("hamiltonian_file", h_scale, "max |H_file - H| / scale, where the file has hamiltonian",
                      member_threshold("hamiltonian_file", &audit_thresholds::hamiltonian_file, "relative",
                                       "the file's own H should be ours to rounding"),
                      [](const node_check_context& c) {
                          return check_hamiltonian_file(c.sol, c.m, c.settings.thresholds.hamiltonian_file);
                      });
}

check_definition second_order_check()
{
    return node_check("second_order", "d2H/du2 relative to max |d2H/du2|",
                      "smallest d2H/du2 eigenvalue at nodes with the controls off their bounds (Legendre-Clebsch)",
                      member_threshold("second_order", &audit_thresholds::second_order, "relative",
                                       "Legendre-Clebsch requires >= 0; -1e-8 absorbs rounding where H is flat"),
                      [](const node_check_context& c) {
                          return check_second_order(c.sol, c.m, c.settings.thresholds.second_order);
                      });
}

check_definition steering_law_check()
{
    return node_check("steering_law", "deg",
                      "largest angle between the file's controls and the steering law at interior nodes",
                      member_threshold("steering_law", &audit_thresholds::steering_law_deg, "deg",
                                       "a direct method misses the law by its discretisation error; a few degrees "
                                       "must fail"),
                      [](const node_check_context& c) {
                          return check_steering_law(c.sol, c.m, c.settings.thresholds.steering_law_deg);
                      });
}

check_definition adjoint_check()
{
    return node_check("adjoint", "relative to max |lambda_file|",
                      "costates propagated from the first node versus the file's, reference integrator",
                      member_threshold("adjoint", &audit_thresholds::adjoint, "relative",
                                       "the reference extremals give 1e-12 to 1e-9"),
                      [](const node_check_context& c) {
                          return check_adjoint(c.sol, c.m, c.interpolant, c.reference, c.settings.thresholds.adjoint);
                      });
}

// NOTE: the registration list, one line per node check, in the order run_audit
// runs them and the reports list them. CHECK(x) calls `check_definition
// x_check()`, defined in the check's own file (or above).
#define OCPAUDIT_NODE_CHECKS(CHECK)                                                                                    \
    CHECK(feasibility)                                                                                                 \
    CHECK(control_bounds)                                                                                              \
    CHECK(hamiltonian_spread)                                                                                          \
    CHECK(hamiltonian_zero)                                                                                            \
    CHECK(hamiltonian_file)                                                                                            \
    CHECK(second_order)                                                                                                \
    CHECK(steering_law)                                                                                                \
    CHECK(adjoint)

#define OCPAUDIT_DECLARE_CHECK(x) check_definition x##_check();
OCPAUDIT_NODE_CHECKS(OCPAUDIT_DECLARE_CHECK)
#undef OCPAUDIT_DECLARE_CHECK

const std::vector<check_definition>& node_checks()
{
#define OCPAUDIT_MAKE_CHECK(x) x##_check(),
    static const std::vector<check_definition> checks{OCPAUDIT_NODE_CHECKS(OCPAUDIT_MAKE_CHECK)};
#undef OCPAUDIT_MAKE_CHECK
    return checks;
}

const std::vector<threshold_definition>& registered_thresholds()
{
    static const std::vector<threshold_definition> all = [] {
        std::vector<threshold_definition> out;
        for (const auto& c : node_checks())
            for (const auto& t : c.thresholds) out.push_back(t);
        return out;
    }();
    return all;
}

const threshold_definition* find_threshold_definition(const std::string& name)
{
    for (const auto& t : registered_thresholds())
        if (t.name == name) return &t;
    return nullptr;
}

double node_check_context::threshold(const std::string& name) const { return get_threshold(settings.thresholds, name); }

} // namespace ocpaudit
