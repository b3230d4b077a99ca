#pragma once
/// @file
/// The event constraints of a case, each expression parsed once by muparser and
/// bound to one value slot per event variable.

#include "ocpaudit/cases/event_constraint.hpp"
#include "ocpaudit/cases/event_functions.hpp"
#include "ocpaudit/cases/event_variables.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace ocpaudit {

class event_program {
public:
    /// Parses every expression, over @p variables and calling @p functions.
    /// @p source names the case file and @p pointer_prefix the JSON array holding
    /// the constraints (e.g. "/events/constraints"), for messages.
    /// @throws input_error "<source>: <prefix>/<i>/expression: found '<expr>' (<muparser
    ///         message or unknown variable>), expected ..." on a syntax error or unknown name.
    event_program(event_variables variables, event_functions functions, std::vector<event_constraint> constraints,
                  const std::string& source, const std::string& pointer_prefix);
    ~event_program();
    event_program(const event_program&) = delete;
    event_program& operator=(const event_program&) = delete;
    event_program(event_program&&) noexcept;
    event_program& operator=(event_program&&) noexcept;

    [[nodiscard]] const event_variables& variables() const;
    [[nodiscard]] const std::vector<event_constraint>& constraints() const;
    /// True when an expression uses a time variable (a time_source: t_0, t_f,
    /// t_0_p<k>, ...): a moving target or a time bound, under which H(tf) = 0 no
    /// longer follows from a free tf. From the variables muparser found at parse time.
    [[nodiscard]] bool depends_on_time() const;
    /// The variables constraint @p index (constraints() order) uses, as indices
    /// into variables().variables(), in definition order; from the variables
    /// muparser found at parse time (a name the expression does not mention is
    /// not used, whatever its value). @throws std::out_of_range for an index
    /// with no constraint.
    [[nodiscard]] const std::vector<std::size_t>& used_variables(std::size_t index) const;

    /// Value of each constraint expression, in constraints() order, with the
    /// variables set to @p values (variables() order, e.g. from event_variables::bind).
    /// A numerical failure (NaN, division by zero) is a non-finite value, never thrown.
    /// Safe to call from several threads (the slots are guarded).
    [[nodiscard]] std::vector<double> evaluate(std::span<const double> values) const;

private:
    struct impl;
    std::unique_ptr<impl> m_impl;
};

} // namespace ocpaudit
