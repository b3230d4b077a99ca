#include "cvode_integrator.hpp"
#include "small_dense_solver.hpp"

#include "sundials_support.hpp"

#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

namespace ocpaudit::detail {

namespace {

struct cvode_deleter {
    void operator()(void* mem) const { CVodeFree(&mem); }
};
using cvode_ptr = std::unique_ptr<void, cvode_deleter>;

// NOTE: plain fixed-point iteration (no Anderson acceleration), the classical
// functional iteration of Adams methods on non-stiff problems.
constexpr int fixed_point_acceleration_vectors = 0;

} // namespace

integration_result cvode_integrator::integrate(const rhs_function& rhs, std::span<const double> y0,
                                               std::span<const double> times) const
{
    integration_result result;
    if (!begin_integration(result, y0, times, "CVODE")) return result;
    const char* name = to_string(m_settings.kind);
    const bool adams = m_settings.kind == integrator_kind::cvode_adams;
    if (!adams && m_settings.kind != integrator_kind::cvode_bdf) {
        fail(result, 1, fmt::format("CVODE: {} is not a CVODE integrator", name));
        return result;
    }

    counting_rhs counter(rhs);
    callback_data data;
    data.rhs = &counter;
    data.n = static_cast<sunindextype>(y0.size());

    // Declaration order is destruction order reversed: the solver memory goes
    // first, the context last.
    const sundials::Context context;
    // NOTE: with the fused vector kernels on (new_nvector) a stage combination is
    // one pass; without them SUNDIALS falls back to one N_VLinearSum per term,
    // which dominated the run time for these 4- and 8-component systems.
    const nvector_ptr y(new_nvector(m_vectors, data.n, context));
    matrix_ptr jacobian;
    linear_solver_ptr linear_solver;
    nonlinear_solver_ptr nonlinear_solver;
    const cvode_ptr mem(CVodeCreate(adams ? CV_ADAMS : CV_BDF, context));
    if (!y || !mem) {
        fail(result, 1, "CVODE: could not allocate the solver");
        return result;
    }
    std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(y.get()));

    auto setup_failed = [&](int flag, const char* what, std::size_t first_bad_row = 1) {
        if (flag >= 0) return false;
        fail(result, first_bad_row, fmt::format("CVODE: {} failed with flag {} ({})", what, flag, data.last_error));
        return true;
    };
    if (setup_failed(CVodeSetErrHandlerFn(mem.get(), error_handler, &data), "CVodeSetErrHandlerFn")) return result;
    if (setup_failed(CVodeInit(mem.get(), rhs_trampoline, times[0], y.get()), "CVodeInit")) return result;
    if (setup_failed(CVodeSetUserData(mem.get(), &data), "CVodeSetUserData")) return result;
    if (setup_failed(CVodeSStolerances(mem.get(), m_settings.rel_tol, m_settings.abs_tol), "CVodeSStolerances"))
        return result;
    if (setup_failed(CVodeSetMaxNumSteps(mem.get(), max_steps_per_interval), "CVodeSetMaxNumSteps")) return result;
    if (m_settings.max_step > 0.0
        && setup_failed(CVodeSetMaxStep(mem.get(), m_settings.max_step), "CVodeSetMaxStep"))
        return result;
    if (adams) {
        nonlinear_solver.reset(SUNNonlinSol_FixedPoint(y.get(), fixed_point_acceleration_vectors, context));
        if (!nonlinear_solver) {
            fail(result, 1, "CVODE: could not allocate the fixed-point solver");
            return result;
        }
        if (setup_failed(CVodeSetNonlinearSolver(mem.get(), nonlinear_solver.get()), "CVodeSetNonlinearSolver"))
            return result;
    } else {
        // NOTE: CVODE's difference-quotient Jacobian fills a SUNDenseMatrix; the
        // small kernels work on it and factor it with small_dense_solver, the serial ones (the
        // tests' oracle) with SUNLinSol_Dense, which takes only serial, OpenMP and
        // pthreads vectors (small_nvector reports the serial id).
        const bool small = m_vectors == nvector_kind::small;
        jacobian.reset(small ? new_small_dense_matrix(data.n, context) : SUNDenseMatrix(data.n, data.n, context));
        if (jacobian)
            linear_solver.reset(small ? new_small_dense_solver(data.n, context)
                                      : SUNLinSol_Dense(y.get(), jacobian.get(), context));
        if (!linear_solver) {
            fail(result, 1, "CVODE: could not allocate the dense linear solver");
            return result;
        }
        if (setup_failed(CVodeSetLinearSolver(mem.get(), linear_solver.get(), jacobian.get()),
                         "CVodeSetLinearSolver"))
            return result;
    }

    step_to_outputs(
        "CVODE", "CVodeSetStopTime", result, y.get(), times, m_settings.node_to_node, data,
        [&](double stop) { return CVodeSetStopTime(mem.get(), stop); },
        [&](double tout, realtype* t) { return CVode(mem.get(), tout, y.get(), t, CV_NORMAL); },
        CVodeGetReturnFlagName);
    long steps = 0;
    CVodeGetNumSteps(mem.get(), &steps);
    result.stats.steps = steps;
    result.stats.rhs_calls = counter.calls();
    return result;
}

} // namespace ocpaudit::detail
