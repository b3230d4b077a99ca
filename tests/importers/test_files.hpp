#pragma once
/// @file
/// Test material for the importers: a valid solution with exactly known
/// content, a temporary directory, and small HDF5 C API edits that turn a
/// valid file into a malformed one with exactly one defect.

#include "hdf5_handle.hpp"

#include "ocpaudit/core/solution.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace ocpaudit::test {

/// Two phases of sail2d-polar joined by a continuous knot; phase 0 on the
/// circular orbit r = 1 (r = 1, theta = t, u = 0, v = 1 is an exact Kepler
/// solution for beta = 0, mu = 1), with costates, hamiltonian and multipliers;
/// values perturbed by an ulp here and there so that a round trip through
/// decimal text would show.
[[nodiscard]] solution two_phase_solution();

/// The same with only phase 0 and no knot.
[[nodiscard]] solution one_phase_solution();

/// A fresh directory under the system temp directory, removed on destruction.
class temp_dir {
public:
    temp_dir();
    temp_dir(const temp_dir&) = delete;
    temp_dir& operator=(const temp_dir&) = delete;
    ~temp_dir();
    [[nodiscard]] std::string file(const std::string& name) const { return (m_path / name).string(); }

private:
    std::filesystem::path m_path;
};

/// An HDF5 file opened read-write; every helper takes absolute object paths.
class h5_edit {
public:
    explicit h5_edit(const std::string& path);
    [[nodiscard]] hid_t file() const { return m_file.get(); }

    void remove(const std::string& object_path);
    void remove_attribute(const std::string& object_path, const std::string& name);
    void create_group(const std::string& object_path);
    /// Replaces (or creates) a dataset of @p dims holding @p data (row-major),
    /// stored as @p file_type; @p names, when not empty, becomes its @names.
    void put_dataset(const std::string& object_path, const std::vector<hsize_t>& dims,
                     const std::vector<double>& data, hid_t file_type = H5T_IEEE_F64LE,
                     const std::string& names = {});
    /// Rewrites one element of an existing float64 dataset.
    void set_element(const std::string& dataset_path, const std::vector<hsize_t>& index, double value);
    /// A variable-length string attribute (h5py style).
    void put_string(const std::string& object_path, const std::string& name, const std::string& value,
                    H5T_cset_t cset = H5T_CSET_UTF8);
    /// A fixed-length string attribute (MATLAB style) of @p size bytes padded with @p pad,
    /// in a dataspace of @p elements values (0: scalar).
    void put_fixed_string(const std::string& object_path, const std::string& name, const std::string& value,
                          std::size_t size, H5T_str_t pad, hsize_t elements = 0);
    void put_number(const std::string& object_path, const std::string& name, double value,
                    hid_t file_type = H5T_IEEE_F64LE);

private:
    detail::hdf5_handle m_file;
    [[nodiscard]] detail::hdf5_handle open(const std::string& object_path) const;
};

/// Writes @p sol to @p path with write_solution, then applies @p edit.
void write_edited(const std::string& path, const solution& sol, const std::function<void(h5_edit&)>& edit);

/// The message of the input_error @p read throws; fails the test (and
/// returns "") when it throws nothing or something else.
[[nodiscard]] std::string input_error_message(const std::function<void()>& read);

/// A reader under test: every reader test runs over both.
struct named_reader {
    const char* name;
    solution (*read)(const std::string&, const read_limits&);
};

inline void PrintTo(const named_reader& r, std::ostream* os)
{
    *os << r.name;
}

/// read_solution_in_process and read_solution.
[[nodiscard]] std::vector<named_reader> both_readers();

/// Row-major values of @p m, as put_dataset takes them.
[[nodiscard]] std::vector<double> row_major_values(const Eigen::MatrixXd& m);

} // namespace ocpaudit::test
