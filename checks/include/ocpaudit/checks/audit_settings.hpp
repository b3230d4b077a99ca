#pragma once
/// @file
/// What an audit runs and the thresholds it judges by: plain data, so a report
/// can print exactly what ran.

#include "ocpaudit/propagator/integrator.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ocpaudit {

/// Defaults and the reasons for them are in README.md ("Checks and thresholds").
struct audit_thresholds {
    /// Largest |propagated - node| of any state at any node, canonical units
    /// (DU, rad, DU/TU). NOTE: 1e-5 DU is 1500 km. The exact rendezvous extremal
    /// (cases/earth_mars_rendezvous) sampled at 40 LGL nodes and re-propagated
    /// through the steering law misses by 1.5e-6 (at 60 nodes 1.7e-7): that is
    /// the error of Lagrange-interpolating its costates across the sharp turn,
    /// not of the solution. 1e-5 keeps a margin of 6 over it and is 100 times
    /// below a 1e-3 DU state error, which must fail.
    double feasibility = 1e-5;
    /// Largest difference between any two integrators' propagated states. NOTE:
    /// 100x below the feasibility threshold, so the spread of the integrators
    /// cannot decide a pass; above it the verdict is inconclusive. At the default
    /// rtol 1e-11 the six integrators spread by 1.1e-8 to 1.3e-8 over the 7 TU rendezvous.
    double integrator_agreement = 1e-7;
    /// Allowed excess of a control over its bounds, rad. NOTE: NLP solvers meet
    /// bounds to their constraint tolerance (IPOPT: 1e-8); 1e-6 rad leaves room.
    double control_bounds = 1e-6;
    /// (max H - min H) / max(|F|, max |lambda . f|) over the nodes. NOTE: relative,
    /// because the costates of a Mayer problem have an arbitrary scale.
    double hamiltonian_spread = 1e-6;
    /// max |H| for minimum time (free final time, F = 1), same scale as above.
    double hamiltonian_zero = 1e-6;
    /// max |H_file - H| over the nodes, same scale.
    double hamiltonian_file = 1e-6;
    /// Smallest d2H/du2 (smallest eigenvalue) allowed at nodes with the control
    /// off its bounds, relative to the largest |d2H/du2| there. NOTE:
    /// Legendre-Clebsch requires >= 0; -1e-8 absorbs rounding where H is flat
    /// (a flyby's final node, where lambda_u = lambda_v = 0, gives -1e-15).
    double second_order = -1e-8;
    /// Largest angle between file controls and the steering law at interior
    /// nodes, deg. NOTE: a direct method's controls miss the law by its
    /// discretisation error; 0.5 deg accepts that and still catches a few degrees.
    double steering_law_deg = 0.5;
    /// max_i |lambda_prop,i - lambda_file,i|_inf / max_i |lambda_file,i|_inf.
    double adjoint = 1e-4;
    /// The thresholds a registered check declares without a member above
    /// (check_registry.hpp), by name; one not set here has its registered default.
    std::map<std::string, double> more;
};

/// Names used on the command line (`--threshold NAME=VALUE`) and in case files:
/// every threshold of the check registry (check_registry.hpp), in its order.
[[nodiscard]] std::vector<std::string> threshold_names();
/// Sets the named threshold. @throws input_error for an unknown name.
void set_threshold(audit_thresholds& thresholds, const std::string& name, double value);
/// The named threshold's value. @throws input_error for an unknown name.
[[nodiscard]] double get_threshold(const audit_thresholds& thresholds, const std::string& name);

struct audit_settings {
    /// Every integrator propagates with the primary interpolant; the first is the
    /// reference for the adjoint and for the other interpolants' errors.
    std::vector<integrator_settings> integrators;
    /// std::nullopt: steering when the file has costates, otherwise lagrange.
    std::optional<interpolant_kind> interpolant;
    /// Interpolants whose mean-square errors are tabulated with the reference
    /// integrator (all of them by default; steering is skipped without costates).
    std::vector<interpolant_kind> compared_interpolants;
    /// Every integrator with every compared interpolant, rather than only with the primary.
    bool full_matrix = false;
    /// Samples inside each node interval where control bounds are checked.
    int samples_per_interval = 16;
    /// The problem's event constraints depend on the phase times (a moving target:
    /// phasing with a planet, a bound on tf). Transversality then gives
    /// H(tf) = -nu . de/dtf rather than 0, and hamiltonian_zero is skipped.
    bool time_dependent_events = false;
    /// Reconstruct the costates of the phases that have none (`--reconstruct-costates`,
    /// costate_reconstruction.hpp) and run the optimality checks on them.
    bool reconstruct_costates = false;
    /// Fill audit_document::plots (audit/plot_data.hpp): node series and sampled
    /// paths for a renderer that draws them (the HTML report). Off by default, so
    /// the default audit does not pay for the extra propagations.
    bool collect_plot_data = false;
    /// Wall clock for the whole audit (`--time-budget`, propagator/time_budget.hpp);
    /// once spent, the propagations stop and the audit is inconclusive. NOTE: 300 s
    /// is 50 times the longest audit of the repository's files (a 5000-node phase,
    /// 6 s); a valid file whose dynamics make every integrator grind to its step
    /// caps could otherwise take hours. 0: no budget.
    double time_budget_seconds = 300.0;
    audit_thresholds thresholds;
};

/// All six integrators at the default tolerances, all interpolants.
[[nodiscard]] audit_settings default_audit_settings();

} // namespace ocpaudit
