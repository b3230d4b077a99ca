#pragma once
// RAII owners of the SUNDIALS C handles the generator's Newton solves use
// (shooting.cpp, newton_solve.cpp): nothing leaks on an early return.

#include <kinsol/kinsol.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <memory>
#include <type_traits>

namespace ocpaudit::generator {

struct context_deleter {
    void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct vector_deleter {
    void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct matrix_deleter {
    void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct linear_solver_deleter {
    void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct kinsol_deleter {
    void operator()(void* mem) const { KINFree(&mem); }
};
using context_ptr = std::unique_ptr<std::remove_pointer_t<SUNContext>, context_deleter>;
using vector_ptr = std::unique_ptr<std::remove_pointer_t<N_Vector>, vector_deleter>;
using matrix_ptr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, matrix_deleter>;
using linear_solver_ptr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, linear_solver_deleter>;
using kinsol_ptr = std::unique_ptr<void, kinsol_deleter>;

} // namespace ocpaudit::generator
