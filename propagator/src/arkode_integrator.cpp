#include "arkode_integrator.hpp"

#include "sundials_support.hpp"

#include <arkode/arkode_erkstep.h>

namespace ocpaudit::detail {

namespace {

struct erkstep_deleter {
    void operator()(void* mem) const { ERKStepFree(&mem); }
};
using erkstep_ptr = std::unique_ptr<void, erkstep_deleter>;

} // namespace

integration_result arkode_integrator::integrate(const rhs_function& rhs, std::span<const double> y0,
                                                std::span<const double> times) const
{
    integration_result result;
    if (!begin_integration(result, y0, times, "ARKODE")) return result;
    if (m_settings.kind != integrator_kind::arkode_erk8) {
        fail(result, 1, fmt::format("ARKODE: {} is not an ARKODE integrator", to_string(m_settings.kind)));
        return result;
    }

    counting_rhs counter(rhs);
    callback_data data;
    data.rhs = &counter;
    data.n = static_cast<sunindextype>(y0.size());

    const sundials::Context context;
    // NOTE: with the fused vector kernels on (new_nvector) a stage combination is
    // one pass; without them SUNDIALS falls back to one N_VLinearSum per term,
    // which dominated the run time for these 4- and 8-component systems.
    const nvector_ptr y(new_nvector(m_vectors, data.n, context));
    if (!y) {
        fail(result, 1, "ARKODE: could not allocate the state vector");
        return result;
    }
    std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(y.get()));
    const erkstep_ptr mem(ERKStepCreate(rhs_trampoline, times[0], y.get(), context));
    if (!mem) {
        fail(result, 1, "ARKODE: ERKStepCreate failed");
        return result;
    }

    auto setup_failed = [&](int flag, const char* what, std::size_t first_bad_row = 1) {
        if (flag >= 0) return false;
        fail(result, first_bad_row, fmt::format("ARKODE: {} failed with flag {} ({})", what, flag, data.last_error));
        return true;
    };
    if (setup_failed(ERKStepSetErrHandlerFn(mem.get(), error_handler, &data), "ERKStepSetErrHandlerFn"))
        return result;
    if (setup_failed(ERKStepSetUserData(mem.get(), &data), "ERKStepSetUserData")) return result;
    // NOTE: ARKODE_FEHLBERG_13_7_8 is SUNDIALS 6.4's only explicit table of
    // order 8 (names are stages_embedding_order). Its tableau is the one odeint's
    // rkf78 uses, but the implementation (step control, error norm, stop times)
    // is SUNDIALS' own, so the two families stay independent code.
    if (setup_failed(ERKStepSetTableNum(mem.get(), ARKODE_FEHLBERG_13_7_8), "ERKStepSetTableNum")) return result;
    if (setup_failed(ERKStepSStolerances(mem.get(), m_settings.rel_tol, m_settings.abs_tol), "ERKStepSStolerances"))
        return result;
    if (setup_failed(ERKStepSetMaxNumSteps(mem.get(), max_steps_per_interval), "ERKStepSetMaxNumSteps"))
        return result;
    if (m_settings.max_step > 0.0
        && setup_failed(ERKStepSetMaxStep(mem.get(), m_settings.max_step), "ERKStepSetMaxStep"))
        return result;
    if (setup_failed(ERKStepSetInitStep(mem.get(), first_step(m_settings, times)), "ERKStepSetInitStep"))
        return result;

    step_to_outputs(
        "ARKODE", "ERKStepSetStopTime", result, y.get(), times, m_settings.node_to_node, data,
        [&](double stop) { return ERKStepSetStopTime(mem.get(), stop); },
        [&](double tout, realtype* t) { return ERKStepEvolve(mem.get(), tout, y.get(), t, ARK_NORMAL); },
        ERKStepGetReturnFlagName);
    long steps = 0;
    ERKStepGetNumSteps(mem.get(), &steps);
    result.stats.steps = steps;
    result.stats.rhs_calls = counter.calls();
    return result;
}

} // namespace ocpaudit::detail
