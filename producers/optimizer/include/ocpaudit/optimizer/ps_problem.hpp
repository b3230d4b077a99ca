#pragma once
/// @file
/// A multi-phase optimal-control problem as the pseudospectral optimizer takes it:
/// phases of one model joined by knots, free parameters, and event constraints and
/// an objective written once as functions of the boundary vector (exact gradients
/// by Eigen's forward-mode AutoDiff).
///
/// Boundary vector z: for each phase p, x(t0) (nx), x(tf) (nx), t0, tf; then the
/// free parameters. The dynamics f(x, u) come from the model interface.

#include "ocpaudit/core/solution.hpp"

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ocpaudit::optimizer {

using ad_scalar = Eigen::AutoDiffScalar<Eigen::VectorXd>;

/// Read-only named access to a boundary vector.
class ad_boundary {
public:
    ad_boundary(const std::vector<ad_scalar>& z, int phases, int nx) : m_z(z), m_phases(phases), m_nx(nx) {}
    [[nodiscard]] const ad_scalar& x0(int p, int j) const { return m_z[static_cast<std::size_t>(p * stride() + j)]; }
    [[nodiscard]] const ad_scalar& xf(int p, int j) const
    {
        return m_z[static_cast<std::size_t>(p * stride() + m_nx + j)];
    }
    [[nodiscard]] const ad_scalar& t0(int p) const { return m_z[static_cast<std::size_t>(p * stride() + 2 * m_nx)]; }
    [[nodiscard]] const ad_scalar& tf(int p) const
    {
        return m_z[static_cast<std::size_t>(p * stride() + 2 * m_nx + 1)];
    }
    [[nodiscard]] const ad_scalar& parameter(int i) const
    {
        return m_z[static_cast<std::size_t>(m_phases * stride() + i)];
    }
    [[nodiscard]] int stride() const { return 2 * m_nx + 2; }

private:
    const std::vector<ad_scalar>& m_z;
    int m_phases, m_nx;
};

/// A segment whose controls are not free: at every node they are the model's steering
/// law of a costate line, u_k = u*(x_k, lambda(t_k)) (model::optimal_control), with
/// lambda = costate off `components` and value + (t - t_ref) slope on them; value and
/// slope are NLP variables, but the coefficients `held`. The transcription collocates
/// such a segment at its first N - 1 nodes and integrates its costates (pseudospectral.cpp).
/// Why a line where free controls would do (NOTES.md, "Primer brackets"): near a
/// primer null free controls have almost no authority over the cost.
/// The gauge: u* does not change when lambda is scaled by c > 0 (it minimises
/// lambda . f; the running cost does not depend on u), so at least one nonzero
/// coefficient must be held. The primer brackets hold both slopes (sail_heuristics/primer_brackets.cpp).
struct steering_line {
    std::vector<int> components;   ///< costate components on the line (the sail: lambda_u, lambda_v)
    Eigen::VectorXd costate;       ///< nx: the costate the law sees off `components`
    double t_ref = 0.0;
    Eigen::VectorXd value, slope;  ///< over components: the guess (and the held coefficients always)
    /// The coefficients held at their guess: value(i) for i < n, else slope(i - n); at
    /// least one nonzero (the gauge) and one free.
    std::vector<int> held;

    /// The costate the law sees at time @p t: `costate` with the line on `components`.
    [[nodiscard]] Eigen::VectorXd costate_at(double t) const
    {
        Eigen::VectorXd lambda = costate;
        for (std::size_t c = 0; c < components.size(); ++c)
            lambda(components[c]) = value(static_cast<Eigen::Index>(c)) + (t - t_ref) * slope(static_cast<Eigen::Index>(c));
        return lambda;
    }
};

struct ps_phase {
    std::string name;
    int nodes = 0;                    ///< 0: ps_settings::nodes
    double t0_lower = 0.0, t0_upper = 0.0;
    double duration_lower = 1e-2, duration_upper = 1e3;
    /// Guess: states linear in time from guess_x0 to guess_xf, constant control.
    Eigen::VectorXd guess_x0, guess_xf, guess_control;
    double guess_t0 = 0.0, guess_tf = 1.0;
    /// With ps_settings::periodic_controls and a warm start: this phase's controls
    /// bounded to one branch, the one holding the warm start's middle node ([lo, hi] +
    /// k (hi - lo), k fixed per control), the model seeing them less k (hi - lo),
    /// instead of unbounded and wrapped node by node. For a segment that meets a wrap
    /// crossing at a knot (fixed_mesh_settings::wrap_knots): it then ends on the bound
    /// it meets and f stays analytic (why, and why only there: NOTES.md, "Fixed branches").
    bool fixed_branch = false;
    /// On a fixed branch: the first (last) node's controls held, as fixed NLP variables,
    /// at the bound of their branch nearest the warm start's, i.e. at the wrap crossing
    /// the segment begins (ends) at; the node's stationarity row then leaves the
    /// closure, as for any control on a bound (why: NOTES.md, "Held end controls").
    bool hold_first_control = false, hold_last_control = false;
    /// Controls on the steering law of a costate line instead of free (see steering_line).
    std::optional<steering_line> steering;
};

struct ps_parameter {
    std::string name;
    double lower = 0.0, upper = 0.0, guess = 0.0;
};

struct ps_constraint {
    std::string name;
    double lower = 0.0, upper = 0.0;
};

struct ps_problem {
    std::string name;                         ///< e.g. "earth-mars-flyby"
    std::string description;
    std::string model;                        ///< model id for make_model
    std::map<std::string, double> parameters; ///< model parameters (beta, mu)
    cost_kind cost = cost_kind::minimum_time; ///< what the file declares
    std::vector<ps_phase> phases;
    std::vector<knot> knots;                  ///< kind and body; delta_v is filled from the solution
    std::vector<ps_parameter> free_parameters;
    std::vector<ps_constraint> constraints;   ///< names and bounds of events()'s entries
    std::function<std::vector<ad_scalar>(const ad_boundary&)> events;
    std::function<ad_scalar(const ad_boundary&)> objective;
};

} // namespace ocpaudit::optimizer
