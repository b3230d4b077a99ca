#include "small_nvector.hpp"

#include <nvector/nvector_serial.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>

// NOTE: Debian's libsundials-nvecserial 6.4.1 is compiled without optimisation
// (its kernels keep the loop counter and the pointers on the stack), so a
// 4-element N_VLinearSum costs about 180 instructions. The kernels below are
// written from the semantics of nvector_serial's operations: each element sees
// the same operations in the same order, the same branches pick the same special
// cases, and the comparisons of aliased arguments compare the same handles.
// Compiled without -ffast-math, GCC may vectorise the element-wise loops (the
// same IEEE operations per lane) but neither reorders the reductions nor, on
// baseline x86-64 (no FMA), contracts a product and a sum.

namespace ocpaudit::detail {

namespace {

using content = _N_VectorContent_Serial;

content* content_of(N_Vector v) { return static_cast<content*>(v->content); }
realtype* data(N_Vector v) { return content_of(v)->data; }
sunindextype length(N_Vector v) { return content_of(v)->length; }

// nvector_serial's SUNRsqrt: 0 for arguments <= 0, NaN passes through.
realtype root(realtype x) { return x <= 0.0 ? 0.0 : std::sqrt(x); }

// ---- constructors, destructor, utilities ----------------------------------

void set_ops(N_Vector v);

/// Attaches a content of @p n elements; with @p with_data it owns an array.
bool attach_content(N_Vector v, sunindextype n, bool with_data)
{
    auto* c = static_cast<content*>(std::malloc(sizeof(content)));
    if (!c) return false;
    c->length = n;
    c->own_data = SUNFALSE;
    c->data = nullptr;
    if (with_data && n > 0) {
        c->data = static_cast<realtype*>(std::malloc(static_cast<std::size_t>(n) * sizeof(realtype)));
        if (!c->data) {
            std::free(c);
            return false;
        }
        c->own_data = SUNTRUE;
    }
    v->content = c;
    return true;
}

N_Vector make(sunindextype n, SUNContext context, N_Vector ops_from, bool with_data)
{
    N_Vector v = N_VNewEmpty(context);
    if (!v) return nullptr;
    if (ops_from) {
        if (N_VCopyOps(ops_from, v) != 0) {
            N_VFreeEmpty(v);
            return nullptr;
        }
    } else {
        set_ops(v);
    }
    if (!attach_content(v, n, with_data)) {
        N_VFreeEmpty(v);
        return nullptr;
    }
    return v;
}

N_Vector_ID get_vector_id(N_Vector) { return SUNDIALS_NVEC_SERIAL; }
N_Vector clone_empty(N_Vector w) { return make(length(w), w->sunctx, w, false); }
N_Vector clone(N_Vector w) { return make(length(w), w->sunctx, w, true); }

void destroy(N_Vector v)
{
    if (!v) return;
    if (auto* c = content_of(v)) {
        if (c->own_data && c->data) std::free(c->data);
        std::free(c);
        v->content = nullptr;
    }
    N_VFreeEmpty(v);
}

void space(N_Vector v, sunindextype* lrw, sunindextype* liw)
{
    *lrw = length(v);
    *liw = 1;
}

realtype* get_array_pointer(N_Vector v) { return data(v); }

void set_array_pointer(realtype* p, N_Vector v)
{
    if (length(v) > 0) content_of(v)->data = p;
}

sunindextype get_length(N_Vector v) { return length(v); }

// ---- element-wise kernels of nvector_serial's special cases -----------------

void copy(N_Vector x, N_Vector z)
{
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i];
}

void sum(N_Vector x, N_Vector y, N_Vector z) // z = x + y
{
    const sunindextype n = length(x);
    const realtype *xd = data(x), *yd = data(y);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
}

void diff(N_Vector x, N_Vector y, N_Vector z) // z = x - y
{
    const sunindextype n = length(x);
    const realtype *xd = data(x), *yd = data(y);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] - yd[i];
}

void negate(N_Vector x, N_Vector z)
{
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = -xd[i];
}

void scale_sum(realtype c, N_Vector x, N_Vector y, N_Vector z) // z = c (x + y)
{
    const sunindextype n = length(x);
    const realtype *xd = data(x), *yd = data(y);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = c * (xd[i] + yd[i]);
}

void scale_diff(realtype c, N_Vector x, N_Vector y, N_Vector z) // z = c (x - y)
{
    const sunindextype n = length(x);
    const realtype *xd = data(x), *yd = data(y);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = c * (xd[i] - yd[i]);
}

void lin1(realtype a, N_Vector x, N_Vector y, N_Vector z) // z = a x + y
{
    const sunindextype n = length(x);
    const realtype *xd = data(x), *yd = data(y);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) + yd[i];
}

void lin2(realtype a, N_Vector x, N_Vector y, N_Vector z) // z = a x - y
{
    const sunindextype n = length(x);
    const realtype *xd = data(x), *yd = data(y);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) - yd[i];
}

void axpy(realtype a, N_Vector x, N_Vector y) // y += a x
{
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    realtype* yd = data(y);
    if (a == 1.0) {
        for (sunindextype i = 0; i < n; ++i) yd[i] += xd[i];
    } else if (a == -1.0) {
        for (sunindextype i = 0; i < n; ++i) yd[i] -= xd[i];
    } else {
        for (sunindextype i = 0; i < n; ++i) yd[i] += a * xd[i];
    }
}

void scale_by(realtype a, N_Vector x) // x *= a
{
    const sunindextype n = length(x);
    realtype* xd = data(x);
    for (sunindextype i = 0; i < n; ++i) xd[i] *= a;
}

// ---- standard operations ----------------------------------------------------

void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z)
{
    if (b == 1.0 && z == y) {
        axpy(a, x, y);
        return;
    }
    if (a == 1.0 && z == x) {
        axpy(b, y, x);
        return;
    }
    if (a == 1.0 && b == 1.0) {
        sum(x, y, z);
        return;
    }
    bool test = false;
    if ((test = (a == 1.0 && b == -1.0)) || (a == -1.0 && b == 1.0)) {
        diff(test ? x : y, test ? y : x, z);
        return;
    }
    if ((test = (a == 1.0)) || b == 1.0) {
        lin1(test ? b : a, test ? y : x, test ? x : y, z);
        return;
    }
    if ((test = (a == -1.0)) || b == -1.0) {
        lin2(test ? b : a, test ? y : x, test ? x : y, z);
        return;
    }
    if (a == b) {
        scale_sum(a, x, y, z);
        return;
    }
    if (a == -b) {
        scale_diff(a, x, y, z);
        return;
    }
    const sunindextype n = length(x);
    const realtype *xd = data(x), *yd = data(y);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
}

void constant(realtype c, N_Vector z)
{
    const sunindextype n = length(z);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = c;
}

void prod(N_Vector x, N_Vector y, N_Vector z)
{
    const sunindextype n = length(x);
    const realtype *xd = data(x), *yd = data(y);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void divide(N_Vector x, N_Vector y, N_Vector z)
{
    const sunindextype n = length(x);
    const realtype *xd = data(x), *yd = data(y);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale(realtype c, N_Vector x, N_Vector z)
{
    if (z == x) {
        scale_by(c, x);
    } else if (c == 1.0) {
        copy(x, z);
    } else if (c == -1.0) {
        negate(x, z);
    } else {
        const sunindextype n = length(x);
        const realtype* xd = data(x);
        realtype* zd = data(z);
        for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
    }
}

void absolute(N_Vector x, N_Vector z)
{
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inv(N_Vector x, N_Vector z)
{
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_const(N_Vector x, realtype b, N_Vector z)
{
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

realtype dot_prod(N_Vector x, N_Vector y)
{
    const sunindextype n = length(x);
    const realtype *xd = data(x), *yd = data(y);
    realtype s = 0.0;
    for (sunindextype i = 0; i < n; ++i) s += xd[i] * yd[i];
    return s;
}

realtype max_norm(N_Vector x)
{
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    realtype m = 0.0;
    for (sunindextype i = 0; i < n; ++i)
        if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
    return m;
}

realtype wsqr_sum(N_Vector x, N_Vector w)
{
    const sunindextype n = length(x);
    const realtype *xd = data(x), *wd = data(w);
    realtype s = 0.0;
    for (sunindextype i = 0; i < n; ++i) {
        const realtype p = xd[i] * wd[i];
        s += p * p;
    }
    return s;
}

realtype wsqr_sum_mask(N_Vector x, N_Vector w, N_Vector id)
{
    const sunindextype n = length(x);
    const realtype *xd = data(x), *wd = data(w), *idd = data(id);
    realtype s = 0.0;
    for (sunindextype i = 0; i < n; ++i) {
        if (idd[i] > 0.0) {
            const realtype p = xd[i] * wd[i];
            s += p * p;
        }
    }
    return s;
}

realtype wrms_norm(N_Vector x, N_Vector w)
{
    return root(wsqr_sum(x, w) / static_cast<realtype>(length(x)));
}

realtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id)
{
    return root(wsqr_sum_mask(x, w, id) / static_cast<realtype>(length(x)));
}

realtype minimum(N_Vector x)
{
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    realtype m = xd[0];
    for (sunindextype i = 1; i < n; ++i)
        if (xd[i] < m) m = xd[i];
    return m;
}

realtype wl2_norm(N_Vector x, N_Vector w) { return root(wsqr_sum(x, w)); }

realtype l1_norm(N_Vector x)
{
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    realtype s = 0.0;
    for (sunindextype i = 0; i < n; ++i) s += std::fabs(xd[i]);
    return s;
}

void compare(realtype c, N_Vector x, N_Vector z)
{
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    realtype* zd = data(z);
    for (sunindextype i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]) >= c ? 1.0 : 0.0;
}

booleantype inv_test(N_Vector x, N_Vector z)
{
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    realtype* zd = data(z);
    booleantype no_zero_found = SUNTRUE;
    for (sunindextype i = 0; i < n; ++i) {
        if (xd[i] == 0.0)
            no_zero_found = SUNFALSE;
        else
            zd[i] = 1.0 / xd[i];
    }
    return no_zero_found;
}

// c[i]: 0 no constraint, +-1 x[i] >= 0 / <= 0, +-2 x[i] > 0 / < 0.
booleantype constr_mask(N_Vector c, N_Vector x, N_Vector m)
{
    const sunindextype n = length(x);
    const realtype *cd = data(c), *xd = data(x);
    realtype* md = data(m);
    bool violated = false;
    for (sunindextype i = 0; i < n; ++i) {
        md[i] = 0.0;
        if (cd[i] == 0.0) continue;
        if ((std::fabs(cd[i]) > 1.5 && xd[i] * cd[i] <= 0.0) || (std::fabs(cd[i]) > 0.5 && xd[i] * cd[i] < 0.0)) {
            md[i] = 1.0;
            violated = true;
        }
    }
    return violated ? SUNFALSE : SUNTRUE;
}

realtype min_quotient(N_Vector num, N_Vector denom)
{
    const sunindextype n = length(num);
    const realtype *nd = data(num), *dd = data(denom);
    bool first = true;
    realtype m = DBL_MAX; // nvector_serial's BIG_REAL: no nonzero denominator
    for (sunindextype i = 0; i < n; ++i) {
        if (dd[i] == 0.0) continue;
        const realtype q = nd[i] / dd[i];
        if (first) {
            m = q;
            first = false;
        } else {
            m = m < q ? m : q; // SUNMIN: q when either is NaN
        }
    }
    return m;
}

// ---- fused operations ---------------------------------------------------------

/// z = sum c[i] x(i), i < nsum, with nvector_serial's special cases; x(i) is a
/// handle, so "x(0) is z" compares handles as nvector_serial does.
template <class Source>
int combine(int nsum, const realtype* c, Source x, N_Vector z)
{
    if (nsum < 1) return -1;
    if (nsum == 1) {
        scale(c[0], x(0), z);
        return 0;
    }
    if (nsum == 2) {
        linear_sum(c[0], x(0), c[1], x(1), z);
        return 0;
    }
    const sunindextype n = length(z);
    realtype* zd = data(z);
    if (x(0) == z && c[0] == 1.0) {
        // z += c[i] x(i), i >= 1
    } else if (x(0) == z) {
        for (sunindextype j = 0; j < n; ++j) zd[j] *= c[0];
    } else {
        const realtype* xd = data(x(0));
        for (sunindextype j = 0; j < n; ++j) zd[j] = c[0] * xd[j];
    }
    for (int i = 1; i < nsum; ++i) {
        const realtype* xd = data(x(i));
        for (sunindextype j = 0; j < n; ++j) zd[j] += c[i] * xd[j];
    }
    return 0;
}

int linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z)
{
    return combine(nvec, c, [X](int i) { return X[i]; }, z);
}

// Z[i] = a[i] x + Y[i]; nvector_serial updates in place (Y[i] += a[i] x) when
// the arrays Y and Z are the same array, and @p in_place says so.
void scale_add_each(int nvec, const realtype* a, N_Vector x, bool in_place, auto y_of, auto z_of)
{
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    for (int i = 0; i < nvec; ++i) {
        realtype* yd = data(y_of(i));
        if (in_place) {
            for (sunindextype j = 0; j < n; ++j) yd[j] += a[i] * xd[j];
        } else {
            realtype* zd = data(z_of(i));
            for (sunindextype j = 0; j < n; ++j) zd[j] = a[i] * xd[j] + yd[j];
        }
    }
}

int scale_add_multi(int nvec, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z)
{
    if (nvec < 1) return -1;
    if (nvec == 1) {
        linear_sum(a[0], x, 1.0, Y[0], Z[0]);
        return 0;
    }
    scale_add_each(nvec, a, x, Y == Z, [Y](int i) { return Y[i]; }, [Z](int i) { return Z[i]; });
    return 0;
}

int dot_prod_multi(int nvec, N_Vector x, N_Vector* Y, realtype* dots)
{
    if (nvec < 1) return -1;
    if (nvec == 1) {
        dots[0] = dot_prod(x, Y[0]);
        return 0;
    }
    const sunindextype n = length(x);
    const realtype* xd = data(x);
    for (int i = 0; i < nvec; ++i) {
        const realtype* yd = data(Y[i]);
        dots[i] = 0.0;
        for (sunindextype j = 0; j < n; ++j) dots[i] += xd[j] * yd[j];
    }
    return 0;
}

// ---- vector array operations --------------------------------------------------

/// Z[i] = op(X[i], Y[i]) for each i < nvec, op(xd, yd, zd, n) on the data.
template <class Op>
void each_triple(int nvec, N_Vector* X, N_Vector* Y, N_Vector* Z, Op op)
{
    const sunindextype n = length(X[0]);
    for (int i = 0; i < nvec; ++i) op(data(X[i]), data(Y[i]), data(Z[i]), n);
}

void axpy_array(int nvec, realtype a, N_Vector* X, N_Vector* Y) // Y[i] += a X[i]
{
    for (int i = 0; i < nvec; ++i) axpy(a, X[i], Y[i]);
}

int linear_sum_vector_array(int nvec, realtype a, N_Vector* X, realtype b, N_Vector* Y, N_Vector* Z)
{
    if (nvec < 1) return -1;
    if (nvec == 1) {
        linear_sum(a, X[0], b, Y[0], Z[0]);
        return 0;
    }
    if (b == 1.0 && Z == Y) {
        axpy_array(nvec, a, X, Y);
        return 0;
    }
    if (a == 1.0 && Z == X) {
        axpy_array(nvec, b, Y, X);
        return 0;
    }
    if (a == 1.0 && b == 1.0) {
        each_triple(nvec, X, Y, Z, [](const realtype* x, const realtype* y, realtype* z, sunindextype n) {
            for (sunindextype j = 0; j < n; ++j) z[j] = x[j] + y[j];
        });
        return 0;
    }
    bool test = false;
    if ((test = (a == 1.0 && b == -1.0)) || (a == -1.0 && b == 1.0)) {
        // Z = V2 - V1 with V1 the array whose coefficient is -1
        each_triple(nvec, test ? X : Y, test ? Y : X, Z,
                    [](const realtype* v2, const realtype* v1, realtype* z, sunindextype n) {
                        for (sunindextype j = 0; j < n; ++j) z[j] = v2[j] - v1[j];
                    });
        return 0;
    }
    if ((test = (a == 1.0)) || b == 1.0) {
        const realtype c = test ? b : a;
        each_triple(nvec, test ? Y : X, test ? X : Y, Z,
                    [c](const realtype* v1, const realtype* v2, realtype* z, sunindextype n) {
                        for (sunindextype j = 0; j < n; ++j) z[j] = (c * v1[j]) + v2[j];
                    });
        return 0;
    }
    if ((test = (a == -1.0)) || b == -1.0) {
        const realtype c = test ? b : a;
        each_triple(nvec, test ? Y : X, test ? X : Y, Z,
                    [c](const realtype* v1, const realtype* v2, realtype* z, sunindextype n) {
                        for (sunindextype j = 0; j < n; ++j) z[j] = (c * v1[j]) - v2[j];
                    });
        return 0;
    }
    if (a == b) {
        each_triple(nvec, X, Y, Z, [a](const realtype* x, const realtype* y, realtype* z, sunindextype n) {
            for (sunindextype j = 0; j < n; ++j) z[j] = a * (x[j] + y[j]);
        });
        return 0;
    }
    if (a == -b) {
        each_triple(nvec, X, Y, Z, [a](const realtype* x, const realtype* y, realtype* z, sunindextype n) {
            for (sunindextype j = 0; j < n; ++j) z[j] = a * (x[j] - y[j]);
        });
        return 0;
    }
    each_triple(nvec, X, Y, Z, [a, b](const realtype* x, const realtype* y, realtype* z, sunindextype n) {
        for (sunindextype j = 0; j < n; ++j) z[j] = a * x[j] + b * y[j];
    });
    return 0;
}

/// Z[i] = c(i) X[i], in place (X[i] *= c(i)) when X and Z are the same array.
template <class Coefficient>
void scale_each(int nvec, Coefficient c, N_Vector* X, N_Vector* Z)
{
    const sunindextype n = length(Z[0]);
    for (int i = 0; i < nvec; ++i) {
        realtype* xd = data(X[i]);
        if (X == Z) {
            for (sunindextype j = 0; j < n; ++j) xd[j] *= c(i);
        } else {
            realtype* zd = data(Z[i]);
            for (sunindextype j = 0; j < n; ++j) zd[j] = c(i) * xd[j];
        }
    }
}

int scale_vector_array(int nvec, realtype* c, N_Vector* X, N_Vector* Z)
{
    if (nvec < 1) return -1;
    if (nvec == 1) {
        scale(c[0], X[0], Z[0]);
        return 0;
    }
    scale_each(nvec, [c](int i) { return c[i]; }, X, Z);
    return 0;
}

int const_vector_array(int nvec, realtype c, N_Vector* Z)
{
    if (nvec < 1) return -1;
    for (int i = 0; i < nvec; ++i) constant(c, Z[i]);
    return 0;
}

int wrms_norm_vector_array(int nvec, N_Vector* X, N_Vector* W, realtype* norms)
{
    if (nvec < 1) return -1;
    for (int i = 0; i < nvec; ++i) norms[i] = wrms_norm(X[i], W[i]);
    return 0;
}

int wrms_norm_mask_vector_array(int nvec, N_Vector* X, N_Vector* W, N_Vector id, realtype* norms)
{
    if (nvec < 1) return -1;
    for (int i = 0; i < nvec; ++i) norms[i] = wrms_norm_mask(X[i], W[i], id);
    return 0;
}

// Z[j][i] = a[j] X[i] + Y[j][i], j < nsum, i < nvec.
int scale_add_multi_vector_array(int nvec, int nsum, realtype* a, N_Vector* X, N_Vector** Y, N_Vector** Z)
{
    if (nvec < 1 || nsum < 1) return -1;
    if (nvec == 1) {
        if (nsum == 1) {
            linear_sum(a[0], X[0], 1.0, Y[0][0], Z[0][0]);
            return 0;
        }
        // nvector_serial gathers Y[j][0] and Z[j][0] into two new arrays and
        // calls its N_VScaleAddMulti, which therefore never updates in place.
        scale_add_each(nsum, a, X[0], false, [Y](int j) { return Y[j][0]; }, [Z](int j) { return Z[j][0]; });
        return 0;
    }
    if (nsum == 1) return linear_sum_vector_array(nvec, a[0], X, 1.0, Y[0], Z[0]);
    for (int i = 0; i < nvec; ++i)
        scale_add_each(nsum, a, X[i], Y == Z, [Y, i](int j) { return Y[j][i]; }, [Z, i](int j) { return Z[j][i]; });
    return 0;
}

// Z[j] = sum c[i] X[i][j], i < nsum, j < nvec.
int linear_combination_vector_array(int nvec, int nsum, realtype* c, N_Vector** X, N_Vector* Z)
{
    if (nvec < 1 || nsum < 1) return -1;
    if (nvec == 1) return combine(nsum, c, [X](int i) { return X[i][0]; }, Z[0]);
    if (nsum == 1) {
        scale_each(nvec, [c](int) { return c[0]; }, X[0], Z);
        return 0;
    }
    if (nsum == 2) return linear_sum_vector_array(nvec, c[0], X[0], c[1], X[1], Z);
    const sunindextype n = length(Z[0]);
    for (int j = 0; j < nvec; ++j) {
        realtype* zd = data(Z[j]);
        if (X[0] == Z && c[0] == 1.0) {
            // Z[j] += c[i] X[i][j], i >= 1
        } else if (X[0] == Z) {
            for (sunindextype k = 0; k < n; ++k) zd[k] *= c[0];
        } else {
            const realtype* xd = data(X[0][j]);
            for (sunindextype k = 0; k < n; ++k) zd[k] = c[0] * xd[k];
        }
        for (int i = 1; i < nsum; ++i) {
            const realtype* xd = data(X[i][j]);
            for (sunindextype k = 0; k < n; ++k) zd[k] += c[i] * xd[k];
        }
    }
    return 0;
}

void set_ops(N_Vector v)
{
    N_Vector_Ops ops = v->ops;
    ops->nvgetvectorid = get_vector_id;
    ops->nvclone = clone;
    ops->nvcloneempty = clone_empty;
    ops->nvdestroy = destroy;
    ops->nvspace = space;
    ops->nvgetarraypointer = get_array_pointer;
    ops->nvsetarraypointer = set_array_pointer;
    ops->nvgetlength = get_length;
    ops->nvgetlocallength = get_length;

    ops->nvlinearsum = linear_sum;
    ops->nvconst = constant;
    ops->nvprod = prod;
    ops->nvdiv = divide;
    ops->nvscale = scale;
    ops->nvabs = absolute;
    ops->nvinv = inv;
    ops->nvaddconst = add_const;
    ops->nvdotprod = dot_prod;
    ops->nvmaxnorm = max_norm;
    ops->nvwrmsnorm = wrms_norm;
    ops->nvwrmsnormmask = wrms_norm_mask;
    ops->nvmin = minimum;
    ops->nvwl2norm = wl2_norm;
    ops->nvl1norm = l1_norm;
    ops->nvcompare = compare;
    ops->nvinvtest = inv_test;
    ops->nvconstrmask = constr_mask;
    ops->nvminquotient = min_quotient;

    ops->nvlinearcombination = linear_combination;
    ops->nvscaleaddmulti = scale_add_multi;
    ops->nvdotprodmulti = dot_prod_multi;

    ops->nvlinearsumvectorarray = linear_sum_vector_array;
    ops->nvscalevectorarray = scale_vector_array;
    ops->nvconstvectorarray = const_vector_array;
    ops->nvwrmsnormvectorarray = wrms_norm_vector_array;
    ops->nvwrmsnormmaskvectorarray = wrms_norm_mask_vector_array;
    ops->nvscaleaddmultivectorarray = scale_add_multi_vector_array;
    ops->nvlinearcombinationvectorarray = linear_combination_vector_array;

    ops->nvdotprodlocal = dot_prod;
    ops->nvmaxnormlocal = max_norm;
    ops->nvminlocal = minimum;
    ops->nvl1normlocal = l1_norm;
    ops->nvinvtestlocal = inv_test;
    ops->nvconstrmasklocal = constr_mask;
    ops->nvminquotientlocal = min_quotient;
    ops->nvwsqrsumlocal = wsqr_sum;
    ops->nvwsqrsummasklocal = wsqr_sum_mask;
    ops->nvdotprodmultilocal = dot_prod_multi;
}

} // namespace

N_Vector new_small_nvector(sunindextype length, SUNContext context)
{
    if (length < 0) return nullptr;
    return make(length, context, nullptr, true);
}

N_Vector new_nvector(nvector_kind kind, sunindextype length, SUNContext context)
{
    if (kind == nvector_kind::small) return new_small_nvector(length, context);
    N_Vector v = N_VNew_Serial(length, context);
    if (v) N_VEnableFusedOps_Serial(v, SUNTRUE);
    return v;
}

} // namespace ocpaudit::detail
