#pragma once
/// @file
/// The variables an event-constraint expression may use, each a name plus the
/// place its value comes from. The layout depends on the case only (model state
/// names, constants, bodies); bind() reads the values out of one solution.
///
/// Names: <state>_0 and <state>_f (r_0, theta_f, ...), t_0, t_f: the first
/// node of the first phase and the last node of the last phase; per phase k,
/// <state>_0_p<k>, <state>_f_p<k>, t_0_p<k>, t_f_p<k> (add_phase_endpoints);
/// per leg L, <state>_0_L, <state>_f_L, t_0_L, t_f_L (add_leg_endpoints); for
/// a model with a geometry the same endpoints in the ecliptic Cartesian frame,
/// x_0 y_0 z_0 vx_0 vy_0 vz_0 and _f, per phase _0_p<k> / _f_p<k>
/// (add_cartesian_endpoints); the solution's named free scalars
/// (/static_parameters, add_static_parameter); the model parameters (beta, mu),
/// the case's constants, a_<body>, n_<body> and pi. Expressions, the compiled program and the checks only see names and
/// slot indices.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/solution.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ocpaudit {

enum class endpoint { initial, final };

/// A state component at the first node of the first phase or the last node of
/// the last phase, or, with @c phase, the first or last node of that phase, or,
/// with @c leg, the first node of the leg's first phase or the last of its last.
/// NOTE: a leg is the phases named after it: `@name` equal to it or beginning
/// with it and a dot (a producer's segments of one leg, "earth_to_mars.0",
/// "earth_to_mars.1"), so a case refers to a leg's ends whatever the mesh.
/// With @c ecliptic, the component is one of the position and velocity of that
/// state in the ecliptic Cartesian frame (x, y, z, vx, vy, vz: 0 .. 5), by the
/// model's geometry (model::to_cartesian).
struct state_source {
    endpoint end = endpoint::initial;
    int component = 0;
    bool ecliptic = false;
    std::optional<int> phase; ///< std::nullopt: the whole solution's first / last node
    std::optional<std::string> leg;
};

/// The time of that node.
struct time_source {
    endpoint end = endpoint::initial;
    std::optional<int> phase;
    std::optional<std::string> leg;
};

/// A value fixed by the case (a constant, a parameter, a body radius).
struct fixed_source {
    double value = 0.0;
};

/// The solution's free scalar of this name (/static_parameters/@name).
struct static_parameter_source {
    std::string name;
};

using event_variable_source = std::variant<state_source, time_source, fixed_source, static_parameter_source>;

struct event_variable {
    std::string name;
    event_variable_source source;
};

class event_variables {
public:
    /// The endpoint states and times of a model with these component names:
    /// <state>_0, <state>_f, t_0, t_f, and the constant pi.
    [[nodiscard]] static event_variables endpoints(const std::vector<std::string>& state_names);

    /// Adds <state>_0_p<k>, <state>_f_p<k>, t_0_p<k>, t_f_p<k> for k = 0 .. @p phases - 1.
    /// @return false when one of the names was already defined (that one is not added).
    bool add_phase_endpoints(const std::vector<std::string>& state_names, int phases);

    /// Adds <state>_0_<leg>, <state>_f_<leg>, t_0_<leg>, t_f_<leg> for @p leg.
    /// @return false when one of the names was already defined (that one is not added).
    bool add_leg_endpoints(const std::vector<std::string>& state_names, const std::string& leg);

    /// Adds the ecliptic Cartesian endpoints x_0 ... vz_0, x_f ... vz_f and, for
    /// k < @p phases, x_0_p<k> ... vz_f_p<k>, read through @p geometry's
    /// to_cartesian (a model whose capabilities().geometry holds).
    /// @return false when one of the names was already defined (that one is not added).
    bool add_cartesian_endpoints(std::shared_ptr<const model> geometry, int phases);

    /// Adds the variable @p name read from the solution's /static_parameters/@name.
    /// @return false (and adds nothing) when @p name is already defined.
    bool add_static_parameter(const std::string& name);

    /// @return false (and adds nothing) when @p name is already defined.
    bool add(const std::string& name, event_variable_source source);
    [[nodiscard]] bool contains(const std::string& name) const;
    [[nodiscard]] const std::vector<event_variable>& variables() const { return m_variables; }
    /// Names in definition order.
    [[nodiscard]] std::vector<std::string> names() const;
    [[nodiscard]] std::size_t size() const { return m_variables.size(); }

    /// Values in variables() order. With @p propagated_final, the final-state
    /// sources of the whole solution read it instead of the last node (final
    /// times stay the node's; per-phase sources always read the nodes).
    /// NOTE: a per-phase source of a phase the solution does not have is NaN, so
    /// its constraint is inconclusive and case_parameters names the phase count;
    /// so is a leg source when no phase is named after the leg.
    /// @throws input_error when @p sol has no phase, an empty phase, fewer state
    ///         columns than a source needs (naming sol.source and the dataset), or
    ///         lacks a static parameter a variable reads (naming the attribute).
    [[nodiscard]] std::vector<double> bind(const solution& sol,
                                           const std::optional<Eigen::VectorXd>& propagated_final = {}) const;

    /// The knot of @p sol whose side variable @p index (variables() order) reads:
    /// knot k for the end of phase k (k < P - 1) or the start of phase k + 1, the
    /// phase a per-phase source names or a leg's phase as bind() resolves it.
    /// std::nullopt for a whole-solution endpoint (<state>_0, t_f, ...), a fixed
    /// value, the first phase's start, the last phase's end, and a phase or leg
    /// the solution does not have. @throws std::out_of_range for an index with no
    /// variable.
    [[nodiscard]] std::optional<std::size_t> knot_of(std::size_t index, const solution& sol) const;

private:
    /// Component s.component of the ecliptic state at the end @p s reads of
    /// phase @p phase_index (or of @p propagated_final for the whole solution's end).
    [[nodiscard]] double ecliptic_component(const solution& sol, const state_source& s, std::size_t phase_index,
                                            const std::optional<Eigen::VectorXd>& propagated_final) const;

    std::vector<event_variable> m_variables;
    std::shared_ptr<const model> m_geometry; ///< for the ecliptic sources; null without them
};

} // namespace ocpaudit
