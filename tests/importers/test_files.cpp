#include "test_files.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/importers/solution_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace ocpaudit::test {

namespace {

constexpr int nodes = 16;

void check(herr_t status, const std::string& what)
{
    if (status < 0) throw std::runtime_error("test file edit failed: " + what + ": " + detail::hdf5_error_text());
}

phase circular_phase(double t0, double t1, bool with_optionals)
{
    phase p;
    p.time = Eigen::VectorXd::LinSpaced(nodes, t0, t1);
    p.states.resize(nodes, 4);
    p.controls.resize(nodes, 1);
    for (int i = 0; i < nodes; ++i) {
        const double t = p.time(i);
        p.states.row(i) << 1.0, t, 0.0, 1.0;
        p.controls(i, 0) = std::atan(0.5) * std::cos(t);
    }
    // NOTE: an ulp off a round decimal: only an exact round trip keeps it.
    p.states(3, 1) = std::nextafter(p.states(3, 1), 10.0);
    if (with_optionals) {
        p.name = "outbound";
        p.costates = Eigen::MatrixXd::Constant(nodes, 4, -1.0 / 3.0);
        p.hamiltonian = Eigen::VectorXd::Constant(nodes, std::nextafter(0.0, 1.0));
        p.control_multipliers = Eigen::MatrixXd::Zero(nodes, 1);
    }
    return p;
}

} // namespace

solution one_phase_solution()
{
    solution sol;
    sol.model = "sail2d-polar";
    sol.cost = cost_kind::minimum_time;
    sol.producer = "ocpaudit tests";
    sol.parameters = {{"beta", 0.17}, {"mu", 1.0}};
    sol.phases.push_back(circular_phase(0.0, 1.5, true));
    return sol;
}

solution two_phase_solution()
{
    solution sol = one_phase_solution();
    sol.cost = cost_kind::mayer;
    sol.phases.push_back(circular_phase(1.5, 2.8494, false));
    knot k;
    k.kind = knot_kind::swingby;
    k.body = "mars";
    k.delta_v = Eigen::VectorXd::Zero(4);
    (*k.delta_v)(2) = 1e-300;
    sol.knots.push_back(k);
    return sol;
}

temp_dir::temp_dir()
{
    std::string pattern = (std::filesystem::temp_directory_path() / "ocpaudit-importers-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    m_path = pattern;
}

temp_dir::~temp_dir()
{
    std::error_code ignored;
    std::filesystem::remove_all(m_path, ignored);
}

h5_edit::h5_edit(const std::string& path) : m_file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose)
{
    check(m_file.get(), "open " + path);
}

detail::hdf5_handle h5_edit::open(const std::string& object_path) const
{
    detail::hdf5_handle object(H5Oopen(m_file.get(), object_path.c_str(), H5P_DEFAULT), H5Oclose);
    check(object.get(), "open " + object_path);
    return object;
}

void h5_edit::remove(const std::string& object_path)
{
    check(H5Ldelete(m_file.get(), object_path.c_str(), H5P_DEFAULT), "delete " + object_path);
}

void h5_edit::remove_attribute(const std::string& object_path, const std::string& name)
{
    check(H5Adelete(open(object_path).get(), name.c_str()), "delete attribute " + name);
}

void h5_edit::create_group(const std::string& object_path)
{
    const detail::hdf5_handle group(
        H5Gcreate2(m_file.get(), object_path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    check(group.get(), "create group " + object_path);
}

void h5_edit::put_dataset(const std::string& object_path, const std::vector<hsize_t>& dims,
                          const std::vector<double>& data, hid_t file_type, const std::string& names)
{
    if (H5Lexists(m_file.get(), object_path.c_str(), H5P_DEFAULT) > 0) remove(object_path);
    const detail::hdf5_handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
    check(space.get(), "dataspace");
    const detail::hdf5_handle dataset(
        H5Dcreate2(m_file.get(), object_path.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
        H5Dclose);
    check(dataset.get(), "create " + object_path);
    if (!data.empty())
        check(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write");
    if (!names.empty()) put_string(object_path, "names", names);
}

void h5_edit::set_element(const std::string& dataset_path, const std::vector<hsize_t>& index, double value)
{
    const detail::hdf5_handle dataset(H5Dopen2(m_file.get(), dataset_path.c_str(), H5P_DEFAULT), H5Dclose);
    check(dataset.get(), "open " + dataset_path);
    const detail::hdf5_handle file_space(H5Dget_space(dataset.get()), H5Sclose);
    check(H5Sselect_elements(file_space.get(), H5S_SELECT_SET, 1, index.data()), "select");
    const hsize_t one = 1;
    const detail::hdf5_handle memory_space(H5Screate_simple(1, &one, nullptr), H5Sclose);
    check(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(), H5P_DEFAULT, &value),
          "write element");
}

namespace {

void replace_attribute(hid_t object, const std::string& name, hid_t file_type, hid_t memory_type, hid_t space,
                       const void* value)
{
    if (H5Aexists(object, name.c_str()) > 0) check(H5Adelete(object, name.c_str()), "delete attribute " + name);
    const detail::hdf5_handle attr(H5Acreate2(object, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT),
                                   H5Aclose);
    check(attr.get(), "create attribute " + name);
    check(H5Awrite(attr.get(), memory_type, value), "write attribute " + name);
}

} // namespace

void h5_edit::put_string(const std::string& object_path, const std::string& name, const std::string& value,
                         H5T_cset_t cset)
{
    const detail::hdf5_handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    check(H5Tset_size(type.get(), H5T_VARIABLE), "string type");
    check(H5Tset_cset(type.get(), cset), "string cset");
    const detail::hdf5_handle space(H5Screate(H5S_SCALAR), H5Sclose);
    const char* text = value.c_str();
    replace_attribute(open(object_path).get(), name, type.get(), type.get(), space.get(), &text);
}

void h5_edit::put_fixed_string(const std::string& object_path, const std::string& name, const std::string& value,
                               std::size_t size, H5T_str_t pad, hsize_t elements)
{
    const detail::hdf5_handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    check(H5Tset_size(type.get(), size), "string size");
    check(H5Tset_strpad(type.get(), pad), "string pad");
    const detail::hdf5_handle space(elements == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &elements, nullptr),
                                    H5Sclose);
    const char fill = pad == H5T_STR_SPACEPAD ? ' ' : '\0';
    std::string buffer;
    for (hsize_t e = 0; e < std::max<hsize_t>(elements, 1); ++e) {
        std::string one = value;
        one.resize(size, fill);
        buffer += one;
    }
    replace_attribute(open(object_path).get(), name, type.get(), type.get(), space.get(), buffer.data());
}

void h5_edit::put_number(const std::string& object_path, const std::string& name, double value, hid_t file_type)
{
    const detail::hdf5_handle space(H5Screate(H5S_SCALAR), H5Sclose);
    replace_attribute(open(object_path).get(), name, file_type, H5T_NATIVE_DOUBLE, space.get(), &value);
}

void write_edited(const std::string& path, const solution& sol, const std::function<void(h5_edit&)>& edit)
{
    write_solution(path, sol);
    h5_edit file(path);
    edit(file);
}

std::string input_error_message(const std::function<void()>& read)
{
    try {
        read();
    } catch (const input_error& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected an input_error, got: " << e.what();
        return {};
    }
    ADD_FAILURE() << "expected an input_error, nothing was thrown";
    return {};
}

std::vector<named_reader> both_readers()
{
    return {{"in_process", &read_solution_in_process}, {"sandboxed", &read_solution}};
}

std::vector<double> row_major_values(const Eigen::MatrixXd& m)
{
    std::vector<double> values;
    for (Eigen::Index i = 0; i < m.rows(); ++i)
        for (Eigen::Index j = 0; j < m.cols(); ++j) values.push_back(m(i, j));
    return values;
}

} // namespace ocpaudit::test
