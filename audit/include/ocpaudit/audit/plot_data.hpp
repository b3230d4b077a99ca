#pragma once
/// @file
/// The time series a drawing renderer needs (the HTML report): per phase the
/// node states and controls, what the optimality checks read at the nodes (the
/// steering law's controls, H, d2H/du2), and a sampled path of every
/// propagation the reference integrator flew. Plain data, like the rest of the
/// audit_document; filled by audit() only under audit_settings::collect_plot_data.
/// Matrices are one row per time (node or sample), one column per component.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace ocpaudit {

using plot_matrix = std::vector<std::vector<double>>;

/// One propagation of one phase by the reference integrator, sampled.
struct plot_path {
    std::string interpolant;
    std::string integrator;
    bool success = false;
    std::string message;
    std::vector<double> time;  ///< the node times merged with a uniform grid, at most plot_samples_per_phase
    plot_matrix states;        ///< one row per time (NaN past a failure)
    plot_matrix node_states;   ///< the audit's own propagated states at the node times (propagation_record::states)
    plot_matrix positions;     ///< Cartesian positions (x, y, z DU) of states; empty without geometry
};

struct plot_phase {
    int phase = 0;
    std::string name;
    std::vector<double> time;
    plot_matrix states;
    plot_matrix controls;
    /// What the checks read at the nodes, from the costates they read (the
    /// file's or the reconstructed ones); empty when the phase has none.
    std::string costates_source = "none";
    plot_matrix steering_controls;    ///< model::optimal_control at each node's state and costates
    plot_matrix costates;             ///< those costates at the nodes (thesis Fig. 49); empty without
    /// The phase's polynomial of those costates (the one the steering
    /// interpolant reads) at costate_times: the node times merged with a
    /// uniform grid, as a path's; empty without costates.
    std::vector<double> costate_times;
    plot_matrix costate_curve;
    std::vector<double> hamiltonian;  ///< H = F + lambda . f at each node
    double hamiltonian_scale = std::numeric_limits<double>::quiet_NaN(); ///< checks' hamiltonian_scale()
    /// d2H/du2's smallest eigenvalue as second_order judges it (checks.hpp
    /// second_order_at_node), over the phase's largest |d2H/du2|; NaN at nodes
    /// with a control on its bound; empty without costates or when the control
    /// enters H linearly.
    std::vector<double> second_order;
    plot_matrix node_positions;       ///< Cartesian positions of the node states; empty without geometry
    std::vector<plot_path> paths;
};

struct plot_knot {
    std::size_t index = 0;
    std::string kind;
    std::string body;
    double time = 0.0; ///< the last node time of phase index (the next phase's first)
};

/// A body whose orbit the trajectory views draw (the case's bodies, else the
/// ones the knots name, on their orbits of core/orbit.hpp).
struct plot_body {
    std::string name;
    plot_matrix orbit; ///< Cartesian positions (x, y, z DU), plot_orbit_samples true anomalies over one revolution
};

struct plot_section {
    std::vector<std::string> control_names;
    std::vector<std::string> costate_names;
    std::vector<std::string> state_units;
    std::vector<std::string> control_units;
    std::vector<double> control_lower;
    std::vector<double> control_upper;
    std::vector<double> control_periods; ///< 0: not periodic
    bool geometry = false;               ///< positions are filled (model_capabilities::geometry)
    std::vector<plot_phase> phases;
    std::vector<plot_knot> knots;
    std::vector<plot_body> bodies; ///< empty without geometry
};

/// Largest number of sample times of a plot_path: a phase with fewer nodes gets
/// a uniform grid between them, one with more is sampled at its nodes only.
inline constexpr std::size_t plot_samples_per_phase = 200;

/// Positions of a plot_body's orbit: true anomalies 2 pi k / (n - 1), k = 0 .. n - 1, the
/// last closing the curve on the first.
inline constexpr std::size_t plot_orbit_samples = 121;

} // namespace ocpaudit
