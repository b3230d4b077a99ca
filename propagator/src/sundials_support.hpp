#pragma once
// RAII owners of the SUNDIALS C handles and the rhs trampoline shared by the
// CVODE and ARKODE integrators.

#include "ocpaudit/propagator/time_budget.hpp"
#include "integration_support.hpp"

#include <sundials/sundials_nvector.h>
#include <sundials/sundials_context.hpp>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <cstdlib>
#include <exception>
#include <memory>
#include <string>

namespace ocpaudit::detail {

struct nvector_deleter {
    void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct matrix_deleter {
    void operator()(SUNMatrix a) const { SUNMatDestroy(a); }
};
struct linear_solver_deleter {
    void operator()(SUNLinearSolver ls) const { SUNLinSolFree(ls); }
};
struct nonlinear_solver_deleter {
    void operator()(SUNNonlinearSolver nls) const { SUNNonlinSolFree(nls); }
};
struct c_string_deleter {
    void operator()(char* p) const { std::free(p); }
};

using nvector_ptr = std::unique_ptr<std::remove_pointer_t<N_Vector>, nvector_deleter>;
using matrix_ptr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, matrix_deleter>;
using linear_solver_ptr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, linear_solver_deleter>;
using nonlinear_solver_ptr = std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, nonlinear_solver_deleter>;

/// What the C callbacks need: the rhs, and where to leave a message.
struct callback_data {
    counting_rhs* rhs = nullptr;
    sunindextype n = 0;
    std::string last_error; ///< from the solver's error handler
    std::string rhs_error;  ///< from a throwing rhs (the solver's own message follows it)
};

/// ydot = rhs(t, y). A non-finite derivative is a recoverable failure (the
/// solver retries with a smaller step, then reports it); an exception from
/// the user's rhs is unrecoverable.
inline int rhs_trampoline(realtype t, N_Vector y, N_Vector ydot, void* user_data)
{
    auto* data = static_cast<callback_data*>(user_data);
    const auto n = static_cast<std::size_t>(data->n);
    const std::span<const double> ys(N_VGetArrayPointer(y), n);
    const std::span<double> dys(N_VGetArrayPointer(ydot), n);
    try {
        (*data->rhs)(t, ys, dys);
    } catch (const std::exception& e) {
        data->rhs_error = fmt::format("rhs threw: {}", e.what());
        return -1;
    } catch (...) {
        data->rhs_error = "rhs threw a non-standard exception";
        return -1;
    }
    return all_finite(dys) ? 0 : 1;
}

/// Keeps the solver's last error message instead of printing it; warnings are dropped.
inline void error_handler(int error_code, const char* module, const char* function, char* msg, void* user_data)
{
    if (error_code > 0) return; // CV_WARNING / ARK_WARNING
    auto* data = static_cast<callback_data*>(user_data);
    data->last_error = fmt::format("{}/{}: {}", module ? module : "?", function ? function : "?", msg ? msg : "");
}

/// "NAME at t = ... (solver message)".
template <class FlagName>
std::string describe_flag(FlagName flag_name, int flag, double t, const callback_data& data)
{
    const std::unique_ptr<char, c_string_deleter> name(flag_name(flag));
    std::string text = fmt::format("{} at t = {:.17g}", name ? name.get() : "unknown flag", t);
    if (!data.last_error.empty()) text += fmt::format(" ({})", data.last_error);
    if (!data.rhs_error.empty()) text += fmt::format("; {}", data.rhs_error);
    return text;
}

/// Advances a CVODE or ARKODE integrator from times[0] through every output
/// time, storing each state row. With @p node_to_node, @p set_stop(t) first
/// makes t a stop time, so no step crosses it. @p evolve(tout, &t) advances;
/// @p family ("CVODE", "ARKODE") and @p stop_name name them in messages.
/// On success result.success is set; a failure is recorded by fail().
template <class SetStop, class Evolve, class FlagName>
void step_to_outputs(const char* family, const char* stop_name, integration_result& result, N_Vector y,
                     std::span<const double> times, bool node_to_node, const callback_data& data, SetStop set_stop,
                     Evolve evolve, FlagName flag_name)
{
    const std::span<const double> y_view(N_VGetArrayPointer(y), static_cast<std::size_t>(data.n));
    realtype t = times[0];
    for (std::size_t i = 1; i < times.size(); ++i) {
        if (time_budget_ran_out()) {
            fail(result, i, fmt::format("{}: {} at t = {:.17g}", family, time_budget_message(), t));
            return;
        }
        if (node_to_node) {
            if (const int flag = set_stop(times[i]); flag < 0) {
                fail(result, i, fmt::format("{}: {} failed with flag {} ({})", family, stop_name, flag, data.last_error));
                return;
            }
        }
        if (const int flag = evolve(times[i], &t); flag < 0) {
            fail(result, i, fmt::format("{}: {}", family, describe_flag(flag_name, flag, t, data)));
            return;
        }
        if (!all_finite(y_view)) {
            fail(result, i, fmt::format("{}: non-finite state at t = {:.17g}", family, t));
            return;
        }
        store_row(result, i, y_view);
    }
    result.success = true;
}

} // namespace ocpaudit::detail
