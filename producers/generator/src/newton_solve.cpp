#include "ocpaudit/generator/newton_solve.hpp"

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


struct newton_data {
    const residual_function& f;
    const shooting_settings& settings;
    std::size_t n;
    long evaluations = 0;
};

std::vector<double> to_vector(N_Vector v, std::size_t n)
{
    const double* p = N_VGetArrayPointer(v);
    return {p, p + n};
}

double max_abs(const std::vector<double>& a)
{
    double m = 0.0;
    for (double v : a) m = std::max(m, std::abs(v));
    return m;
}

int residual_callback(N_Vector zz, N_Vector ff, void* user)
{
    auto& data = *static_cast<newton_data*>(user);
    ++data.evaluations;
    const auto r = data.f(to_vector(zz, data.n));
    if (!r) return 1; // recoverable: KINSOL's line search shortens the step
    std::copy(r->begin(), r->end(), N_VGetArrayPointer(ff));
    return 0;
}

int jacobian_callback(N_Vector zz, N_Vector /*ff*/, SUNMatrix jac, void* user, N_Vector, N_Vector)
{
    auto& data = *static_cast<newton_data*>(user);
    const std::vector<double> z = to_vector(zz, data.n);
    for (std::size_t j = 0; j < data.n; ++j) {
        const double h = data.settings.jacobian_step * std::max(1.0, std::abs(z[j]));
        std::vector<double> zp = z, zm = z;
        zp[j] += h;
        zm[j] -= h;
        data.evaluations += 2;
        const auto rp = data.f(zp);
        const auto rm = data.f(zm);
        if (!rp || !rm) return 1;
        for (std::size_t i = 0; i < data.n; ++i)
            SM_ELEMENT_D(jac, static_cast<sunindextype>(i), static_cast<sunindextype>(j))
                = ((*rp)[i] - (*rm)[i]) / (2.0 * h);
    }
    return 0;
}

} // namespace

newton_result solve_newton(const residual_function& f, const std::vector<double>& guess,
                           const std::vector<double>& constraints, const shooting_settings& settings)
{
    if (guess.empty() || constraints.size() != guess.size())
        throw std::invalid_argument("solve_newton: " + std::to_string(guess.size()) + " unknowns and "
                                    + std::to_string(constraints.size())
                                    + " constraints; expected a non-empty guess and one constraint per unknown");
    const std::size_t n = guess.size();
    const auto ni = static_cast<sunindextype>(n);
    newton_result result;
    result.z = guess;

    SUNContext raw_context = nullptr;
    if (SUNContext_Create(nullptr, &raw_context) != 0) {
        result.message = "SUNContext_Create failed";
        return result;
    }
    const context_ptr context(raw_context);
    const vector_ptr z(N_VNew_Serial(ni, context.get()));
    const vector_ptr scale(N_VNew_Serial(ni, context.get()));
    const vector_ptr bounds(N_VNew_Serial(ni, context.get()));
    const matrix_ptr jac(SUNDenseMatrix(ni, ni, context.get()));
    if (!z || !scale || !bounds || !jac) {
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
    std::copy(constraints.begin(), constraints.end(), N_VGetArrayPointer(bounds.get()));
    N_VConst(1.0, scale.get());

    newton_data data{f, settings, n};
    void* mem = kin.get();
    int flag = KINInit(mem, residual_callback, z.get());
    if (flag == KIN_SUCCESS) flag = KINSetUserData(mem, &data);
    if (flag == KIN_SUCCESS) flag = KINSetLinearSolver(mem, solver.get(), jac.get());
    if (flag == KIN_SUCCESS) flag = KINSetJacFn(mem, jacobian_callback);
    if (flag == KIN_SUCCESS) flag = KINSetConstraints(mem, bounds.get());
    // NOTE: a fresh Jacobian at every iteration (exact Newton, quadratic
    // convergence) rather than KINSOL's default of reusing it for 10 iterations.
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
    result.z = to_vector(z.get(), n);
    result.residual_evaluations = data.evaluations;
    char* flag_name = KINGetReturnFlagName(solve_flag);
    result.message = flag_name;
    free(flag_name);

    const auto r = f(result.z);
    if (!r) {
        result.message += "; the final iterate does not evaluate";
        return result;
    }
    result.residual = *r;
    result.residual_norm = max_abs(*r);
    // NOTE: a line search that fails at a residual already below accept_tolerance
    // is at the noise floor (measured on the 3-D transfers: residuals 1.1e-12 to
    // 3.4e-12 there); settings.line_search_stall_converges says whether it counts.
    const bool kinsol_ok = solve_flag == KIN_SUCCESS || solve_flag == KIN_INITIAL_GUESS_OK
                           || solve_flag == KIN_STEP_LT_STPTOL
                           || (settings.line_search_stall_converges && solve_flag == KIN_LINESEARCH_NONCONV);
    result.converged = kinsol_ok && result.residual_norm < settings.accept_tolerance;
    return result;
}

} // namespace ocpaudit::generator
