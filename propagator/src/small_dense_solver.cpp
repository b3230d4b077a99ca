#include "small_dense_solver.hpp"

#include <sundials/sundials_nvector.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <new>
#include <utility>
#include <vector>

namespace ocpaudit::detail {

sunindextype dense_lu_factor(realtype* a, sunindextype n, sunindextype* pivots)
{
    for (sunindextype k = 0; k < n; ++k) {
        realtype* col_k = a + k * n;
        sunindextype pivot = k;
        for (sunindextype i = k + 1; i < n; ++i)
            if (std::abs(col_k[i]) > std::abs(col_k[pivot])) pivot = i;
        pivots[k] = pivot;
        if (col_k[pivot] == 0.0) return k + 1;
        if (pivot != k)
            for (sunindextype j = 0; j < n; ++j) std::swap(a[j * n + pivot], a[j * n + k]);
        const realtype reciprocal = 1.0 / col_k[k];
        for (sunindextype i = k + 1; i < n; ++i) col_k[i] *= reciprocal;
        for (sunindextype j = k + 1; j < n; ++j) {
            realtype* col_j = a + j * n;
            const realtype a_kj = col_j[k];
            if (a_kj == 0.0) continue;
            for (sunindextype i = k + 1; i < n; ++i) col_j[i] -= a_kj * col_k[i];
        }
    }
    return 0;
}

void dense_lu_solve(const realtype* a, sunindextype n, const sunindextype* pivots, realtype* b)
{
    for (sunindextype k = 0; k < n; ++k)
        if (pivots[k] != k) std::swap(b[k], b[pivots[k]]);
    for (sunindextype k = 0; k + 1 < n; ++k) {
        const realtype* col_k = a + k * n;
        const realtype b_k = b[k];
        for (sunindextype i = k + 1; i < n; ++i) b[i] -= col_k[i] * b_k;
    }
    for (sunindextype k = n - 1; k > 0; --k) {
        const realtype* col_k = a + k * n;
        b[k] /= col_k[k];
        const realtype b_k = b[k];
        for (sunindextype i = 0; i < k; ++i) b[i] -= col_k[i] * b_k;
    }
    if (n > 0) b[0] /= a[0];
}

namespace {

struct solver_content {
    sunindextype n;
    std::vector<sunindextype> pivots;
    sunindextype last_flag = 0;
};

solver_content& content(SUNLinearSolver s) { return *static_cast<solver_content*>(s->content); }

SUNLinearSolver_Type get_type(SUNLinearSolver /*s*/) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver /*s*/) { return SUNLINEARSOLVER_CUSTOM; }

int initialize(SUNLinearSolver s)
{
    content(s).last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

int setup(SUNLinearSolver s, SUNMatrix a)
{
    solver_content& c = content(s);
    if (a == nullptr || SUNDenseMatrix_Rows(a) != c.n || SUNDenseMatrix_Columns(a) != c.n) {
        c.last_flag = SUNLS_ILL_INPUT;
        return SUNLS_ILL_INPUT;
    }
    c.last_flag = dense_lu_factor(SUNDenseMatrix_Data(a), c.n, c.pivots.data());
    return c.last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

int solve(SUNLinearSolver s, SUNMatrix a, N_Vector x, N_Vector b, realtype /*tol*/)
{
    solver_content& c = content(s);
    if (a == nullptr || x == nullptr || b == nullptr) {
        c.last_flag = SUNLS_MEM_NULL;
        return SUNLS_MEM_NULL;
    }
    N_VScale(1.0, b, x);
    dense_lu_solve(SUNDenseMatrix_Data(a), c.n, c.pivots.data(), N_VGetArrayPointer(x));
    c.last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

sunindextype last_flag(SUNLinearSolver s) { return content(s).last_flag; }

int space(SUNLinearSolver s, long int* real_words, long int* int_words)
{
    *real_words = 0;
    *int_words = 2 + static_cast<long int>(content(s).n);
    return SUNLS_SUCCESS;
}

int destroy(SUNLinearSolver s)
{
    if (s == nullptr) return SUNLS_SUCCESS;
    delete static_cast<solver_content*>(s->content);
    s->content = nullptr;
    SUNLinSolFreeEmpty(s);
    return SUNLS_SUCCESS;
}

// ---- the dense matrix's operations ------------------------------------------

bool same_shape(SUNMatrix a, SUNMatrix b)
{
    return SUNMatGetID(a) == SUNMATRIX_DENSE && SUNMatGetID(b) == SUNMATRIX_DENSE && SM_ROWS_D(a) == SM_ROWS_D(b)
           && SM_COLUMNS_D(a) == SM_COLUMNS_D(b);
}

int matrix_zero(SUNMatrix a)
{
    realtype* d = SM_DATA_D(a);
    for (sunindextype k = 0; k < SM_LDATA_D(a); ++k) d[k] = 0.0;
    return SUNMAT_SUCCESS;
}

int matrix_copy(SUNMatrix a, SUNMatrix b) // b = a
{
    if (!same_shape(a, b)) return SUNMAT_ILL_INPUT;
    const realtype* from = SM_DATA_D(a);
    realtype* to = SM_DATA_D(b);
    for (sunindextype k = 0; k < SM_LDATA_D(a); ++k) to[k] = from[k];
    return SUNMAT_SUCCESS;
}

int matrix_scale_add_identity(realtype c, SUNMatrix a) // a = c a + I
{
    const sunindextype rows = SM_ROWS_D(a), columns = SM_COLUMNS_D(a);
    for (sunindextype j = 0; j < columns; ++j) {
        realtype* col = SM_COLUMN_D(a, j);
        for (sunindextype i = 0; i < rows; ++i) col[i] *= c;
        if (j < rows) col[j] += 1.0;
    }
    return SUNMAT_SUCCESS;
}

void use_small_operations(SUNMatrix a);

SUNMatrix matrix_clone(SUNMatrix a)
{
    SUNMatrix b = SUNDenseMatrix(SM_ROWS_D(a), SM_COLUMNS_D(a), a->sunctx);
    if (b != nullptr) use_small_operations(b);
    return b;
}

void use_small_operations(SUNMatrix a)
{
    a->ops->zero = matrix_zero;
    a->ops->copy = matrix_copy;
    a->ops->scaleaddi = matrix_scale_add_identity;
    a->ops->clone = matrix_clone;
}

} // namespace

SUNMatrix new_small_dense_matrix(sunindextype n, SUNContext context)
{
    SUNMatrix a = SUNDenseMatrix(n, n, context);
    if (a != nullptr) use_small_operations(a);
    return a;
}

SUNLinearSolver new_small_dense_solver(sunindextype n, SUNContext context)
{
    SUNLinearSolver s = SUNLinSolNewEmpty(context);
    if (s == nullptr) return nullptr;
    try {
        s->content = new solver_content{n, std::vector<sunindextype>(static_cast<std::size_t>(n)), 0};
    } catch (const std::bad_alloc&) {
        SUNLinSolFreeEmpty(s);
        return nullptr;
    }
    s->ops->gettype = get_type;
    s->ops->getid = get_id;
    s->ops->initialize = initialize;
    s->ops->setup = setup;
    s->ops->solve = solve;
    s->ops->lastflag = last_flag;
    s->ops->space = space;
    s->ops->free = destroy;
    return s;
}

} // namespace ocpaudit::detail
