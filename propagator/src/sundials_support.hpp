#pragma once
// RAII owners of the SUNDIALS C handles and the rhs trampoline shared by the
// CVODE and ARKODE integrators.

#include "integration_support.hpp"

#include <nvector/nvector_serial.h>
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

} // namespace ocpaudit::detail
