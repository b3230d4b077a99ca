#pragma once
/// @file
/// The variables an event-constraint expression may use, each a name plus the
/// place its value comes from. The layout depends on the case only (model state
/// names, constants, bodies); bind() reads the values out of one solution.
///
/// Single-phase names: <state>_0 and <state>_f (r_0, theta_f, ...), t_0, t_f,
/// the model parameters (beta, mu), the case's constants, a_<body> and pi.
/// NOTE: a multi-phase case adds sources (a phase index on state_source and
/// time_source, a knot source) and names such as r_f_p1; expressions, the
/// compiled program and the checks stay unchanged because they only see names
/// and slot indices.

#include "ocpaudit/core/solution.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ocpaudit {

enum class endpoint { initial, final };

/// A state component at the first node of the first phase or the last node of the last phase.
struct state_source {
    endpoint end = endpoint::initial;
    int component = 0;
};

/// The time of that node.
struct time_source {
    endpoint end = endpoint::initial;
};

/// A value fixed by the case (a constant, a parameter, a body radius).
struct fixed_source {
    double value = 0.0;
};

using event_variable_source = std::variant<state_source, time_source, fixed_source>;

struct event_variable {
    std::string name;
    event_variable_source source;
};

class event_variables {
public:
    /// The endpoint states and times of a model with these component names:
    /// <state>_0, <state>_f, t_0, t_f, and the constant pi.
    [[nodiscard]] static event_variables endpoints(const std::vector<std::string>& state_names);

    /// @return false (and adds nothing) when @p name is already defined.
    bool add(const std::string& name, event_variable_source source);
    [[nodiscard]] bool contains(const std::string& name) const;
    [[nodiscard]] const std::vector<event_variable>& variables() const { return m_variables; }
    /// Names in definition order.
    [[nodiscard]] std::vector<std::string> names() const;
    [[nodiscard]] std::size_t size() const { return m_variables.size(); }

    /// Values in variables() order. With @p propagated_final, the final-state
    /// sources read it instead of the last node (final times stay the node's).
    /// @throws input_error when @p sol has no phase, an empty phase, or fewer state
    ///         columns than a source needs (naming sol.source and the dataset).
    [[nodiscard]] std::vector<double> bind(const solution& sol,
                                           const std::optional<Eigen::VectorXd>& propagated_final = {}) const;

private:
    std::vector<event_variable> m_variables;
};

} // namespace ocpaudit
