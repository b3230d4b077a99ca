#include "ocpaudit/generator/shooting.hpp"

#include "sundials_handles.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace ocpaudit::generator {

namespace {

constexpr int n_unknowns = 4;


struct shooting_data {
    const transfer_problem& problem;
    const sail2d_polar& model;
    const shooting_settings& settings;
    long evaluations = 0;
};

shooting_unknowns to_array(N_Vector v)
{
    const double* p = N_VGetArrayPointer(v);
    return {p[0], p[1], p[2], p[3]};
}

double max_abs(const std::array<double, 4>& a)
{
    double m = 0.0;
    for (double v : a) m = std::max(m, std::abs(v));
    return m;
}

int residual_callback(N_Vector zz, N_Vector ff, void* user)
{
    auto& data = *static_cast<shooting_data*>(user);
    ++data.evaluations;
    const auto e = evaluate_residual(data.problem, data.model, to_array(zz), data.settings.integration);
    if (!e.ok) return 1; // recoverable: KINSOL's line search shortens the step
    std::copy(e.residual.begin(), e.residual.end(), N_VGetArrayPointer(ff));
    return 0;
}

int jacobian_callback(N_Vector zz, N_Vector /*ff*/, SUNMatrix jac, void* user, N_Vector, N_Vector)
{
    auto& data = *static_cast<shooting_data*>(user);
    const shooting_unknowns z = to_array(zz);
    for (int j = 0; j < n_unknowns; ++j) {
        const double h = data.settings.jacobian_step * std::max(1.0, std::abs(z[j]));
        shooting_unknowns zp = z, zm = z;
        zp[j] += h;
        zm[j] -= h;
        data.evaluations += 2;
        const auto ep = evaluate_residual(data.problem, data.model, zp, data.settings.integration);
        const auto em = evaluate_residual(data.problem, data.model, zm, data.settings.integration);
        if (!ep.ok || !em.ok) return 1;
        for (int i = 0; i < n_unknowns; ++i)
            SM_ELEMENT_D(jac, i, j) = (ep.residual[i] - em.residual[i]) / (2.0 * h);
    }
    return 0;
}

} // namespace

residual_evaluation evaluate_residual(const transfer_problem& problem, const sail2d_polar& model,
                                      const shooting_unknowns& z, const integration_settings& settings)
{
    residual_evaluation e;
    if (!(z[3] > 0.0)) return e;
    const std::array<double, 2> times{0.0, z[3]};
    const extremal_state y0 = initial_extremal_state(problem, z);
    const auto p = propagate_extremal(model, y0, times, settings);
    if (!p.ok) return e;
    e.final_state = p.samples.back();
    e.residual = shooting_residual(problem, model, y0, e.final_state);
    e.ok = true;
    return e;
}

shooting_result solve_shooting(const transfer_problem& problem, const sail2d_polar& model,
                               const shooting_unknowns& guess, const shooting_settings& settings)
{
    shooting_result result;
    result.z = guess;

    SUNContext raw_context = nullptr;
    if (SUNContext_Create(nullptr, &raw_context) != 0) {
        result.message = "SUNContext_Create failed";
        return result;
    }
    const context_ptr context(raw_context);
    const vector_ptr z(N_VNew_Serial(n_unknowns, context.get()));
    const vector_ptr scale(N_VNew_Serial(n_unknowns, context.get()));
    const vector_ptr constraints(N_VNew_Serial(n_unknowns, context.get()));
    const matrix_ptr jac(SUNDenseMatrix(n_unknowns, n_unknowns, context.get()));
    if (!z || !scale || !constraints || !jac) {
        result.message = "SUNDIALS allocation failed";
        return result;
    }
    const linear_solver_ptr solver(SUNLinSol_Dense(z.get(), jac.get(), context.get()));
    const kinsol_ptr kin(KINCreate(context.get()));
    if (!solver || !kin) {
        result.message = "KINSOL allocation failed";
        return result;
    }
    std::copy(guess.begin(), guess.end(), N_VGetArrayPointer(z.get()));
    N_VConst(1.0, scale.get());
    // NOTE: 0 = unconstrained costates; 2 = tf > 0 (a time-reversed extremal is no answer).
    double* c = N_VGetArrayPointer(constraints.get());
    c[0] = c[1] = c[2] = 0.0;
    c[3] = 2.0;

    shooting_data data{problem, model, settings};
    void* mem = kin.get();
    int flag = KINInit(mem, residual_callback, z.get());
    if (flag == KIN_SUCCESS) flag = KINSetUserData(mem, &data);
    if (flag == KIN_SUCCESS) flag = KINSetLinearSolver(mem, solver.get(), jac.get());
    if (flag == KIN_SUCCESS) flag = KINSetJacFn(mem, jacobian_callback);
    if (flag == KIN_SUCCESS) flag = KINSetConstraints(mem, constraints.get());
    // NOTE: a fresh Jacobian at every iteration (exact Newton, quadratic convergence)
    // rather than KINSOL's default of reusing it for 10 iterations.
    if (flag == KIN_SUCCESS) flag = KINSetMaxSetupCalls(mem, 1);
    if (flag == KIN_SUCCESS) flag = KINSetNumMaxIters(mem, settings.max_iterations);
    if (flag == KIN_SUCCESS) flag = KINSetFuncNormTol(mem, settings.residual_tolerance);
    if (flag == KIN_SUCCESS) flag = KINSetScaledStepTol(mem, 1e-15);
    if (flag == KIN_SUCCESS) flag = KINSetErrHandlerFn(mem, [](int, const char*, const char*, char*, void*) {}, nullptr);
    if (flag != KIN_SUCCESS) {
        result.message = std::string("KINSOL setup: ") + KINGetReturnFlagName(flag);
        return result;
    }

    const int solve_flag = KINSol(mem, z.get(), KIN_LINESEARCH, scale.get(), scale.get());
    KINGetNumNonlinSolvIters(mem, &result.iterations);
    result.z = to_array(z.get());
    result.residual_evaluations = data.evaluations;
    char* flag_name = KINGetReturnFlagName(solve_flag);
    result.message = flag_name;
    free(flag_name);

    const auto e = evaluate_residual(problem, model, result.z, settings.integration);
    if (!e.ok) {
        result.message += "; the final iterate does not propagate";
        return result;
    }
    result.residual = e.residual;
    result.residual_norm = max_abs(e.residual);
    const bool kinsol_ok = solve_flag == KIN_SUCCESS || solve_flag == KIN_INITIAL_GUESS_OK
                           || solve_flag == KIN_STEP_LT_STPTOL;
    result.converged = kinsol_ok && result.residual_norm < settings.accept_tolerance;
    return result;
}

} // namespace ocpaudit::generator
