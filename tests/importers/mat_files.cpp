#include "mat_files.hpp"

#include <stdexcept>

namespace ocpaudit::test {

mat_var mat_double(const std::string& name, const Eigen::MatrixXd& m)
{
    size_t dims[2] = {static_cast<size_t>(m.rows()), static_cast<size_t>(m.cols())};
    Eigen::MatrixXd copy = m; // NOTE: matio copies the data (no MAT_F_DONT_COPY_DATA); Eigen is column-major like MATLAB.
    mat_var v(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, copy.data(), 0));
    if (!v) throw std::runtime_error("matio: cannot create " + name);
    return v;
}

mat_var mat_struct(const std::string& name, std::size_t n, const std::vector<std::string>& fields)
{
    std::vector<const char*> names;
    for (const auto& f : fields) names.push_back(f.c_str());
    size_t dims[2] = {1, n};
    mat_var v(Mat_VarCreateStruct(name.c_str(), 2, dims, names.data(), static_cast<unsigned>(names.size())));
    if (!v) throw std::runtime_error("matio: cannot create struct " + name);
    return v;
}

void mat_set(matvar_t* s, const std::string& field, std::size_t index, mat_var value)
{
    matvar_t* old = Mat_VarSetStructFieldByName(s, field.c_str(), index, value.get());
    if (old != nullptr) Mat_VarFree(old);
    (void)value.release();
}

void write_mat(const std::string& path, mat_ft version, const std::vector<matvar_t*>& variables)
{
    mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, version);
    if (mat == nullptr) throw std::runtime_error("matio: cannot create " + path);
    for (matvar_t* v : variables) {
        if (Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE) != 0) {
            Mat_Close(mat);
            throw std::runtime_error("matio: cannot write a variable to " + path);
        }
    }
    Mat_Close(mat);
}

mat_var gpops_output(const solution& sol, const gpops_options& o)
{
    const auto P = sol.phases.size();
    std::vector<std::string> fields{"time", "state", "control"};
    if (o.costates) fields.emplace_back("costate");
    auto phases = mat_struct("phase", P, fields);
    for (std::size_t k = 0; k < P; ++k) {
        const auto& p = sol.phases[k];
        mat_set(phases.get(), "time", k, mat_double("time", p.time));
        mat_set(phases.get(), "state", k, mat_double("state", p.states));
        mat_set(phases.get(), "control", k, mat_double("control", p.controls));
        if (o.costates && p.costates) mat_set(phases.get(), "costate", k, mat_double("costate", *p.costates));
    }
    std::vector<std::string> solution_fields{"phase"};
    if (!sol.static_parameters.empty()) solution_fields.emplace_back("parameter");
    auto solution_var = mat_struct("solution", 1, solution_fields);
    mat_set(solution_var.get(), "phase", 0, std::move(phases));
    if (!sol.static_parameters.empty()) {
        Eigen::RowVectorXd values(static_cast<Eigen::Index>(sol.static_parameters.size()));
        Eigen::Index i = 0;
        for (const auto& [name, value] : sol.static_parameters) values(i++) = value;
        mat_set(solution_var.get(), "parameter", 0, mat_double("parameter", values));
    }
    std::vector<std::string> result_fields{"solution"};
    if (!o.colpoints.empty()) result_fields.emplace_back("setup");
    auto result = mat_struct("result", 1, result_fields);
    mat_set(result.get(), "solution", 0, std::move(solution_var));
    if (!o.colpoints.empty()) {
        auto mesh_phases = mat_struct("phase", o.colpoints.size(), {"colpoints", "fraction"});
        for (std::size_t k = 0; k < o.colpoints.size(); ++k) {
            const auto& c = o.colpoints[k];
            Eigen::RowVectorXd points(static_cast<Eigen::Index>(c.size()));
            for (std::size_t j = 0; j < c.size(); ++j) points(static_cast<Eigen::Index>(j)) = c[j];
            Eigen::RowVectorXd fraction = Eigen::RowVectorXd::Constant(points.size(), 1.0 / static_cast<double>(points.size()));
            if (k < o.fraction.size() && !o.fraction[k].empty()) {
                fraction.resize(static_cast<Eigen::Index>(o.fraction[k].size()));
                for (std::size_t j = 0; j < o.fraction[k].size(); ++j) fraction(static_cast<Eigen::Index>(j)) = o.fraction[k][j];
            }
            mat_set(mesh_phases.get(), "colpoints", k, mat_double("colpoints", points));
            mat_set(mesh_phases.get(), "fraction", k, mat_double("fraction", fraction));
        }
        auto mesh = mat_struct("mesh", 1, {"phase"});
        mat_set(mesh.get(), "phase", 0, std::move(mesh_phases));
        auto setup = mat_struct("setup", 1, {"mesh"});
        mat_set(setup.get(), "mesh", 0, std::move(mesh));
        mat_set(result.get(), "setup", 0, std::move(setup));
    }
    auto output = mat_struct("output", 1, {"result"});
    mat_set(output.get(), "result", 0, std::move(result));
    return output;
}

mat_var dido_primal(const solution& sol)
{
    auto primal = mat_struct("primal", sol.phases.size(), {"nodes", "states", "controls"});
    for (std::size_t k = 0; k < sol.phases.size(); ++k) {
        const auto& p = sol.phases[k];
        mat_set(primal.get(), "nodes", k, mat_double("nodes", p.time.transpose()));
        mat_set(primal.get(), "states", k, mat_double("states", p.states.transpose()));
        mat_set(primal.get(), "controls", k, mat_double("controls", p.controls.transpose()));
    }
    return primal;
}

mat_var dido_dual(const solution& sol)
{
    auto dual = mat_struct("dual", sol.phases.size(), {"dynamics", "Hamiltonian"});
    for (std::size_t k = 0; k < sol.phases.size(); ++k) {
        const auto& p = sol.phases[k];
        if (p.costates) mat_set(dual.get(), "dynamics", k, mat_double("dynamics", p.costates->transpose()));
        if (p.hamiltonian) mat_set(dual.get(), "Hamiltonian", k, mat_double("Hamiltonian", p.hamiltonian->transpose()));
    }
    return dual;
}

} // namespace ocpaudit::test
