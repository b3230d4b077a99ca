#pragma once
/// @file
/// Initial-value integrators from two independent families (Boost.Odeint and
/// SUNDIALS), chosen at run time by integrator_settings and built by make_integrator.
/// A failed integration is a result with a reason, never an exception.

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ocpaudit {

enum class integrator_kind {
    odeint_dopri5,          ///< Dormand-Prince 5(4), controlled
    odeint_rkf78,           ///< Runge-Kutta-Fehlberg 7(8), controlled
    odeint_bulirsch_stoer,  ///< Bulirsch-Stoer extrapolation
    cvode_adams,            ///< CVODE variable-order Adams-Moulton, functional iteration
    cvode_bdf,              ///< CVODE BDF, Newton with dense linear solver
    arkode_erk8             ///< ARKODE ERKStep, Fehlberg 7(8), 13 stages (ARKODE_FEHLBERG_13_7_8: SUNDIALS 6.4's
                            ///< only 8th-order explicit table)
};

[[nodiscard]] const char* to_string(integrator_kind kind);
[[nodiscard]] std::optional<integrator_kind> integrator_kind_from_string(const std::string& text);
[[nodiscard]] std::vector<integrator_kind> all_integrator_kinds();

struct integrator_settings {
    integrator_kind kind = integrator_kind::odeint_rkf78;
    double rel_tol = 1e-11;
    double abs_tol = 1e-12;
    double max_step = 0.0;     ///< 0: no limit
    bool node_to_node = true;  ///< stop at every output time, never step over one
};

struct integration_stats {
    long steps = 0;      ///< accepted steps
    long rhs_calls = 0;
};

struct integration_result {
    bool success = false;
    std::string message;       ///< why it failed, empty on success
    Eigen::MatrixXd y;         ///< one row per output time (rows past a failure are NaN)
    integration_stats stats;
};

/// dy/dt = rhs(t, y). Hot path.
using rhs_function = std::function<void(double t, std::span<const double> y, std::span<double> dydt)>;

class integrator {
public:
    virtual ~integrator() = default;
    [[nodiscard]] virtual const integrator_settings& settings() const = 0;
    /// Integrates from y0 at times[0] and returns y at every entry of @p times (ascending).
    [[nodiscard]] virtual integration_result integrate(const rhs_function& rhs, std::span<const double> y0,
                                                       std::span<const double> times) const = 0;
};

/// @throws std::invalid_argument on non-positive tolerances.
[[nodiscard]] std::unique_ptr<integrator> make_integrator(const integrator_settings& settings);

} // namespace ocpaudit
