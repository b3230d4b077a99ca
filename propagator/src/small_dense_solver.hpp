#pragma once
// Internal: the dense linear solver CVODE's BDF integrator factors its Newton
// matrix with, SUNLinSol_Dense's algorithm compiled with the project (Debian's
// SUNDIALS is built without optimisation; what it saves: propagator/NOTES.md).

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_types.h>

namespace ocpaudit::detail {

/// In place, the LU factorisation with partial (row) pivoting of the n x n
/// column-major matrix @p a (column j at a + j * n), pivot rows into @p pivots.
/// Bit for bit SUNDlsMat_denseGETRF 6.4: the first row of largest magnitude
/// pivots, rows are swapped across all columns, the column below the pivot is
/// scaled by its reciprocal, and each later column with a nonzero entry in the
/// pivot row is updated in row order.
/// @return 0, or k + 1 when the k-th pivot is zero (the factorisation stops there).
sunindextype dense_lu_factor(realtype* a, sunindextype n, sunindextype* pivots);

/// Solves A x = b in place in @p b with dense_lu_factor's factors: the rows
/// permuted, then L y = b forward and U x = y backward (each division by the
/// pivot before its column's update). Bit for bit SUNDlsMat_denseGETRS 6.4.
void dense_lu_solve(const realtype* a, sunindextype n, const sunindextype* pivots, realtype* b);

/// A SUNLinearSolver (direct, matrix-based) for a SUNDenseMatrix of @p n rows
/// and columns: setup factors the matrix in place (SUNLS_LUFACT_FAIL on a zero
/// pivot, its index + 1 as lastflag, as SUNLinSol_Dense), solve copies b into x
/// and solves there. Destroy it with SUNLinSolFree. nullptr when out of memory.
[[nodiscard]] SUNLinearSolver new_small_dense_solver(sunindextype n, SUNContext context);

/// A SUNDenseMatrix of @p n rows and columns (SUNDIALS' own content and id, so
/// CVODE's difference-quotient Jacobian fills it as any dense matrix) whose
/// zero, copy, scale-add-identity (A = c A + I) and clone operations are
/// compiled with the project, element for element SUNMatrix_Dense's; its clones
/// have them too. Destroy it with SUNMatDestroy. nullptr when out of memory.
[[nodiscard]] SUNMatrix new_small_dense_matrix(sunindextype n, SUNContext context);

} // namespace ocpaudit::detail
