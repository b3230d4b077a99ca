#include "ocpaudit/importers/solution_writer.hpp"

#include "hdf5_handle.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/core/validate_solution.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>
#include <stdexcept>
#include <vector>

namespace ocpaudit {

namespace {

using detail::hdf5_handle;
using row_major = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class file_writer {
public:
    explicit file_writer(std::string path) : m_path(std::move(path)) {}

    void write(const solution& sol)
    {
        std::unique_ptr<model> m;
        try {
            m = make_model(sol.model, sol.parameters);
        } catch (const input_error& e) {
            throw input_error(m_path + ": " + e.what());
        }
        check_shapes(sol, *m);

        detail::silence_hdf5_errors();
        const hdf5_handle file(H5Fcreate(m_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
        check(file.get(), "the file");
        const hdf5_handle root(H5Gopen2(file.get(), "/", H5P_DEFAULT), H5Gclose);
        check(root.get(), "/");
        write_string(root.get(), "format", "ocpaudit-solution");
        write_int64(root.get(), "format_version", supported_format_version);
        write_string(root.get(), "model", sol.model);
        write_string(root.get(), "cost", to_string(sol.cost));
        if (!sol.producer.empty()) write_string(root.get(), "producer", sol.producer);

        const auto parameters = create_group(root.get(), "parameters");
        for (const auto& [name, value] : sol.parameters) write_float64(parameters.get(), name.c_str(), value);
        if (!sol.static_parameters.empty()) {
            const auto statics = create_group(root.get(), "static_parameters");
            for (const auto& [name, value] : sol.static_parameters) write_float64(statics.get(), name.c_str(), value);
        }

        const auto phases = create_group(root.get(), "phases");
        const auto state_names = fmt::format("{}", fmt::join(m->state_names(), ","));
        const auto control_names = fmt::format("{}", fmt::join(m->control_names(), ","));
        const auto costate_names = fmt::format("{}", fmt::join(m->costate_names(), ","));
        for (std::size_t k = 0; k < sol.phases.size(); ++k) {
            const auto& p = sol.phases[k];
            const auto group = create_group(phases.get(), std::to_string(k).c_str());
            if (!p.name.empty()) write_string(group.get(), "name", p.name);
            write_vector(group.get(), "time", p.time);
            write_matrix(group.get(), "states", p.states, &state_names);
            write_matrix(group.get(), "controls", p.controls, &control_names);
            if (p.costates) write_matrix(group.get(), "costates", *p.costates, &costate_names);
            if (p.hamiltonian) write_vector(group.get(), "hamiltonian", *p.hamiltonian);
            if (p.control_multipliers) write_matrix(group.get(), "control_multipliers", *p.control_multipliers, nullptr);
            if (p.mesh) write_mesh(group.get(), *p.mesh);
        }
        if (sol.knots.empty()) return;
        const auto knots = create_group(root.get(), "knots");
        for (std::size_t k = 0; k < sol.knots.size(); ++k) {
            const auto& kn = sol.knots[k];
            const auto group = create_group(knots.get(), std::to_string(k).c_str());
            write_string(group.get(), "kind", to_string(kn.kind));
            if (!kn.body.empty()) write_string(group.get(), "body", kn.body);
            if (kn.delta_v) write_vector(group.get(), "delta_v", *kn.delta_v);
        }
    }

private:
    std::string m_path;

    void check(hid_t id_or_status, const std::string& piece) const
    {
        if (id_or_status < 0)
            throw std::runtime_error(
                fmt::format("{}: cannot write {} (HDF5: {})", m_path, piece, detail::hdf5_error_text()));
    }

    void check_shapes(const solution& sol, const model& m) const
    {
        const auto refuse = [&](const std::string& piece, Eigen::Index rows, Eigen::Index cols, Eigen::Index want_rows,
                                Eigen::Index want_cols) {
            if (rows != want_rows || cols != want_cols)
                throw_input_error(fmt::format("{}: {}", m_path, piece), fmt::format("({},{})", rows, cols),
                                  fmt::format("({},{}) for model {}", want_rows, want_cols, m.id()));
        };
        if (sol.phases.empty()) throw_input_error(m_path + ": /phases", "no phases", "at least one phase");
        if (sol.knots.size() != sol.phases.size() - 1)
            throw_input_error(m_path + ": /knots", fmt::format("{} knots", sol.knots.size()),
                              fmt::format("{} for {} phases", sol.phases.size() - 1, sol.phases.size()));
        for (std::size_t k = 0; k < sol.phases.size(); ++k) {
            const auto& p = sol.phases[k];
            const auto path = fmt::format("/phases/{}/", k);
            const auto n = p.time.size();
            refuse(path + "states", p.states.rows(), p.states.cols(), n, m.nx());
            refuse(path + "controls", p.controls.rows(), p.controls.cols(), n, m.nu());
            if (p.costates) refuse(path + "costates", p.costates->rows(), p.costates->cols(), n, m.nx());
            if (p.hamiltonian) refuse(path + "hamiltonian", p.hamiltonian->size(), 1, n, 1);
            if (p.control_multipliers)
                refuse(path + "control_multipliers", p.control_multipliers->rows(), p.control_multipliers->cols(), n,
                       m.nu());
        }
        for (std::size_t k = 0; k < sol.knots.size(); ++k) {
            if (sol.knots[k].delta_v)
                refuse(fmt::format("/knots/{}/delta_v", k), sol.knots[k].delta_v->size(), 1, m.nx(), 1);
        }
    }

    hdf5_handle create_group(hid_t parent, const char* name) const
    {
        hdf5_handle group(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        check(group.get(), name);
        return group;
    }

    void write_attribute(hid_t object, const char* name, hid_t file_type, hid_t memory_type, const void* value) const
    {
        const hdf5_handle space(H5Screate(H5S_SCALAR), H5Sclose);
        check(space.get(), name);
        const hdf5_handle attr(H5Acreate2(object, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        check(attr.get(), name);
        check(H5Awrite(attr.get(), memory_type, value), name);
    }

    /// Variable-length UTF-8, as h5py writes a Python str.
    void write_string(hid_t object, const char* name, const std::string& value) const
    {
        const hdf5_handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        check(type.get(), name);
        check(H5Tset_size(type.get(), H5T_VARIABLE), name);
        check(H5Tset_cset(type.get(), H5T_CSET_UTF8), name);
        const char* text = value.c_str();
        write_attribute(object, name, type.get(), type.get(), &text);
    }

    void write_int64(hid_t object, const char* name, long long value) const
    {
        write_attribute(object, name, H5T_STD_I64LE, H5T_NATIVE_LLONG, &value);
    }

    void write_float64(hid_t object, const char* name, double value) const
    {
        write_attribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
    }

    void write_dataset(hid_t group, const char* name, int rank, const hsize_t* dims, const double* data,
                       const std::string* names) const
    {
        const hdf5_handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
        check(space.get(), name);
        const hdf5_handle dataset(
            H5Dcreate2(group, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
        check(dataset.get(), name);
        check(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
        if (names != nullptr) write_string(dataset.get(), "names", *names);
    }

    void write_vector(hid_t group, const char* name, const Eigen::VectorXd& v) const
    {
        const hsize_t dims[1] = {static_cast<hsize_t>(v.size())};
        write_dataset(group, name, 1, dims, v.data(), nullptr);
    }

    /// `mesh/interval_start_nodes` as int64, `mesh/@points`.
    void write_mesh(hid_t phase_group, const phase_mesh& mesh) const
    {
        const auto group = create_group(phase_group, "mesh");
        write_string(group.get(), "points", to_string(mesh.points));
        const std::vector<long long> starts(mesh.interval_start_nodes.begin(), mesh.interval_start_nodes.end());
        const hsize_t dims[1] = {static_cast<hsize_t>(starts.size())};
        const char* name = "interval_start_nodes";
        const hdf5_handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
        check(space.get(), name);
        const hdf5_handle dataset(
            H5Dcreate2(group.get(), name, H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
        check(dataset.get(), name);
        if (!starts.empty()) check(H5Dwrite(dataset.get(), H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, starts.data()), name);
    }

    /// Rows are nodes: the N x n matrix is stored row-major as (N, n).
    void write_matrix(hid_t group, const char* name, const Eigen::MatrixXd& m, const std::string* names) const
    {
        const row_major data = m;
        const hsize_t dims[2] = {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())};
        write_dataset(group, name, 2, dims, data.data(), names);
    }
};

} // namespace

void write_solution(const std::string& path, const solution& sol)
{
    file_writer(path).write(sol);
}

} // namespace ocpaudit
