#pragma once
// Internal: the N_Vector the CVODE and ARKODE integrators work on, nvector_serial's
// layout and arithmetic compiled with the project (why, and what it saves:
// propagator/NOTES.md).

#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>

namespace ocpaudit::detail {

/// Which N_Vector implementation an integrator makes its state from.
enum class nvector_kind {
    small,  ///< new_small_nvector: the integrators' default
    serial, ///< SUNDIALS' nvector_serial with its fused operations on: the tests' oracle
};

/// A vector of @p length doubles (uninitialised) on @p context, or nullptr when
/// out of memory. Destroy it with N_VDestroy.
///
/// Contract:
/// - every operation nvector_serial 6.4 provides with its fused and vector-array
///   operations enabled, except printing and the XBraid buffer operations, gives
///   bit for bit nvector_serial's results: per element the same floating-point
///   operations in the same order, the same special cases of the coefficients
///   and of aliased arguments, reductions summed in index order;
/// - N_VGetVectorID reports SUNDIALS_NVEC_SERIAL and the content is a
///   _N_VectorContent_Serial (length, own_data, data), because SUNLinSol_Dense
///   accepts only the serial, OpenMP and pthreads vectors; any code that reads a
///   serial vector's content through NV_DATA_S and friends reads this one right;
/// - N_VClone gives a vector of the same length with its own data, N_VCloneEmpty
///   one without data (N_VSetArrayPointer attaches it; CVODE's difference-quotient
///   Jacobian does so with each column), and N_VDestroy frees only what it owns.
[[nodiscard]] N_Vector new_small_nvector(sunindextype length, SUNContext context);

/// A vector of @p kind and @p length with the fused and vector-array operations
/// enabled, or nullptr when out of memory.
[[nodiscard]] N_Vector new_nvector(nvector_kind kind, sunindextype length, SUNContext context);

} // namespace ocpaudit::detail
