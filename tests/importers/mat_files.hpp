#pragma once
/// @file
/// MAT-files written with matio for the tests and the fixtures: the GPOPS-II
/// and DIDO layouts of a solution (importers/src/mat_reader.cpp), and the
/// pieces to build a defective one.

#include "ocpaudit/core/solution.hpp"

#include <matio.h>

#include <memory>
#include <string>
#include <vector>

namespace ocpaudit::test {

/// A matio variable; a struct owns the fields set into it.
struct mat_var_deleter {
    void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using mat_var = std::unique_ptr<matvar_t, mat_var_deleter>;

/// A real double matrix (MATLAB's column-major order).
[[nodiscard]] mat_var mat_double(const std::string& name, const Eigen::MatrixXd& m);
/// A 1 x @p n struct array with @p fields, each empty until set.
[[nodiscard]] mat_var mat_struct(const std::string& name, std::size_t n, const std::vector<std::string>& fields);
/// Sets field @p field of element @p index (0-based) of @p s to @p value (owned by @p s from then).
void mat_set(matvar_t* s, const std::string& field, std::size_t index, mat_var value);
/// Writes @p variables to @p path as a MAT-file of @p version (MAT_FT_MAT5 or MAT_FT_MAT73), uncompressed.
void write_mat(const std::string& path, mat_ft version, const std::vector<matvar_t*>& variables);

/// Which members a layout carries.
struct gpops_options {
    bool costates = true;
    /// Per phase: colpoints of output.result.setup.mesh.phase(p) (empty: no mesh).
    std::vector<std::vector<double>> colpoints;
    /// Per phase: fraction of the same phase (empty: 1/K each, K = colpoints' size).
    std::vector<std::vector<double>> fraction;
};

/// `output.result.solution.phase(p)`: time N x 1, state N x nx, control N x nu, costate N x nx;
/// `output.result.solution.parameter`: sol.static_parameters' values in name order, when any.
[[nodiscard]] mat_var gpops_output(const solution& sol, const gpops_options& options = {});
/// `primal(p)`: nodes 1 x N, states nx x N, controls nu x N; `dual(p)`: dynamics, Hamiltonian.
[[nodiscard]] mat_var dido_primal(const solution& sol);
[[nodiscard]] mat_var dido_dual(const solution& sol);

} // namespace ocpaudit::test
