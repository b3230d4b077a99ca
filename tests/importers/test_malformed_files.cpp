// Every class of malformed solution file the reader must refuse, written here
// with the HDF5 C API as a valid file plus exactly one defect. Each must come
// back as an input_error whose message starts with the file and names the
// defective piece (and, for node data, the node index), from the in-process
// reader and from the sandboxed one alike.

#include "test_files.hpp"

#include "ocpaudit/importers/solution_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ocpaudit::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

struct malformed_case {
    const char* name;
    bool two_phases;
    std::function<void(h5_edit&)> edit;
    std::vector<std::string> pieces; ///< each must appear in the message
};

const std::string p0 = "/phases/0";
const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

std::vector<double> iota(std::size_t n)
{
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = 0.1 * static_cast<double>(i);
    return v;
}

void check(herr_t status)
{
    if (status < 0) throw std::runtime_error("HDF5 call in a test edit failed: " + detail::hdf5_error_text());
}

/// An unwritten chunked float64 dataset of @p dims: declared, never stored.
void put_huge_dataset(h5_edit& e, const std::string& path, const std::vector<hsize_t>& dims)
{
    e.remove(path);
    const detail::hdf5_handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
    const detail::hdf5_handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    std::vector<hsize_t> chunk(dims.size(), 1);
    chunk[0] = std::min<hsize_t>(dims[0], 1024);
    check(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()));
    const detail::hdf5_handle dataset(
        H5Dcreate2(e.file(), path.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
        H5Dclose);
    check(dataset.get());
}

/// An hp mesh on phase 0 (16 nodes): `interval_start_nodes` stored as @p type, `@points` unless empty.
void put_mesh(h5_edit& e, const std::vector<double>& starts, const std::string& points, hid_t type = H5T_STD_I64LE)
{
    e.create_group(p0 + "/mesh");
    e.put_dataset(p0 + "/mesh/interval_start_nodes", {starts.size()}, starts, type);
    if (!points.empty()) e.put_string(p0 + "/mesh", "points", points);
}

const std::string mesh_starts = p0 + "/mesh/interval_start_nodes";

std::vector<malformed_case> malformed_cases()
{
    using e_t = h5_edit&;
    return {
        // Root attributes.
        {"format_missing", false, [](e_t e) { e.remove_attribute("/", "format"); }, {"/@format", "no such attribute"}},
        {"format_wrong", false, [](e_t e) { e.put_string("/", "format", "netcdf"); }, {"/@format", "'netcdf'", "'ocpaudit-solution'"}},
        {"format_version_missing", false, [](e_t e) { e.remove_attribute("/", "format_version"); }, {"/@format_version", "no such attribute"}},
        {"format_version_2", false, [](e_t e) { e.put_number("/", "format_version", 2, H5T_STD_I32LE); },
         {"/@format_version", "found 2", "unsupported format version"}},
        {"format_version_string", false, [](e_t e) { e.put_string("/", "format_version", "1"); }, {"/@format_version", "found string"}},
        {"format_version_float", false, [](e_t e) { e.put_number("/", "format_version", 1.0); },
         {"/@format_version", "found float64", "expected an integer"}},
        {"model_unknown", false, [](e_t e) { e.put_string("/", "model", "sail9"); }, {"/@model", "'sail9'", "sail2d-polar"}},
        {"model_missing", false, [](e_t e) { e.remove_attribute("/", "model"); }, {"/@model", "no such attribute"}},
        {"model_not_string", false, [](e_t e) { e.put_number("/", "model", 3.0); }, {"/@model", "found float64"}},
        {"model_two_strings", false, [](e_t e) { e.put_fixed_string("/", "model", "sail2d-polar", 16, H5T_STR_NULLPAD, 2); },
         {"/@model", "found 2 values"}},
        {"cost_unknown", false, [](e_t e) { e.put_string("/", "cost", "fuel"); }, {"/@cost", "'fuel'", "'minimum-time' or 'mayer'"}},
        {"cost_missing", false, [](e_t e) { e.remove_attribute("/", "cost"); }, {"/@cost", "no such attribute"}},
        // Parameters.
        {"parameters_missing", false, [](e_t e) { e.remove("/parameters"); }, {"/parameters", "found nothing", "expected a group"}},
        {"parameter_string", false, [](e_t e) { e.put_string("/parameters", "beta", "0.17"); }, {"/parameters/@beta", "found string"}},
        {"parameter_absent", false, [](e_t e) { e.remove_attribute("/parameters", "beta"); }, {"/parameters/@beta", "no such attribute"}},
        {"parameter_unknown", false, [](e_t e) { e.put_number("/parameters", "gamma", 1.0); }, {"/parameters/@gamma", "unknown parameter"}},
        {"parameter_nan", false, [](e_t e) { e.put_number("/parameters", "beta", nan); }, {"/parameters/@beta", "found nan"}},
        {"static_parameter_string", false,
         [](e_t e) {
             e.create_group("/static_parameters");
             e.put_string("/static_parameters", "nu_mars", "0.5");
         },
         {"/static_parameters/@nu_mars", "found string"}},
        {"static_parameter_nan", false,
         [](e_t e) {
             e.create_group("/static_parameters");
             e.put_number("/static_parameters", "nu_mars", nan);
         },
         {"/static_parameters/@nu_mars", "found nan", "a finite number"}},
        {"static_parameter_not_a_name", false,
         [](e_t e) {
             e.create_group("/static_parameters");
             e.put_number("/static_parameters", "2nu", 0.5);
         },
         {"/static_parameters/@2nu", "the name '2nu'", "letters, digits and _"}},
        {"static_parameters_a_dataset", false,
         [](e_t e) { e.put_dataset("/static_parameters", {2}, {0.5, 1.0}); },
         {"/static_parameters", "found a dataset", "a group"}},
        // Phase groups.
        {"phases_missing", false, [](e_t e) { e.remove("/phases"); }, {"/phases", "found nothing", "expected a group"}},
        {"phases_empty", false, [](e_t e) { e.remove("/phases"); e.create_group("/phases"); }, {"/phases", "found no phases"}},
        {"phase_gap", true, [](e_t e) { check(H5Lmove(e.file(), "/phases/1", e.file(), "/phases/2", H5P_DEFAULT, H5P_DEFAULT)); },
         {"/phases/1", "found nothing (members: 0, 2)", "without gaps"}},
        {"phase_extra_member", false, [](e_t e) { e.create_group("/phases/extra"); }, {"/phases/extra", "unexpected member"}},
        {"phase_leading_zero", false, [](e_t e) { check(H5Lmove(e.file(), "/phases/0", e.file(), "/phases/00", H5P_DEFAULT, H5P_DEFAULT)); },
         {"/phases/00", "unexpected member"}},
        {"phase_is_dataset", false, [](e_t e) { e.remove(p0); e.put_dataset(p0, {2}, {0.0, 1.0}); }, {p0, "found a dataset, expected a group"}},
        // Missing datasets and wrong object kinds.
        {"time_missing", false, [](e_t e) { e.remove(p0 + "/time"); }, {p0 + "/time", "found nothing, expected a dataset"}},
        {"states_missing", false, [](e_t e) { e.remove(p0 + "/states"); }, {p0 + "/states", "found nothing, expected a dataset"}},
        {"controls_missing", false, [](e_t e) { e.remove(p0 + "/controls"); }, {p0 + "/controls", "found nothing"}},
        {"time_is_group", false, [](e_t e) { e.remove(p0 + "/time"); e.create_group(p0 + "/time"); },
         {p0 + "/time", "found a group, expected a dataset"}},
        // Rank and shape.
        {"time_rank_2", false, [](e_t e) { e.put_dataset(p0 + "/time", {16, 1}, iota(16)); },
         {p0 + "/time", "found rank 2 (16,1)", "expected rank 1 (N)"}},
        {"states_rank_1", false, [](e_t e) { e.put_dataset(p0 + "/states", {64}, iota(64), H5T_IEEE_F64LE, "r,theta,u,v"); },
         {p0 + "/states", "found rank 1 (64)", "expected rank 2 (N,nx)"}},
        {"states_scalar", false,
         [](e_t e) {
             e.remove(p0 + "/states");
             const detail::hdf5_handle space(H5Screate(H5S_SCALAR), H5Sclose);
             const detail::hdf5_handle d(H5Dcreate2(e.file(), (p0 + "/states").c_str(), H5T_IEEE_F64LE, space.get(),
                                                    H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
             check(d.get());
         },
         {p0 + "/states", "found a scalar or empty dataspace"}},
        {"states_columns", false, [](e_t e) { e.put_dataset(p0 + "/states", {16, 3}, iota(48), H5T_IEEE_F64LE, "r,theta,u"); },
         {p0 + "/states", "found (16,3), expected (16,4)"}},
        {"controls_rows", false, [](e_t e) { e.put_dataset(p0 + "/controls", {15, 1}, iota(15), H5T_IEEE_F64LE, "alpha"); },
         {p0 + "/controls", "found (15,1), expected (16,1)"}},
        {"costates_columns", false, [](e_t e) { e.put_dataset(p0 + "/costates", {16, 5}, iota(80)); },
         {p0 + "/costates", "found (16,5), expected (16,4)"}},
        {"hamiltonian_length", false, [](e_t e) { e.put_dataset(p0 + "/hamiltonian", {15}, iota(15)); },
         {p0 + "/hamiltonian", "found (15), expected (16)"}},
        {"multipliers_columns", false, [](e_t e) { e.put_dataset(p0 + "/control_multipliers", {16, 2}, iota(32)); },
         {p0 + "/control_multipliers", "found (16,2), expected (16,1)"}},
        // Element type.
        {"time_integer", false, [](e_t e) { e.put_dataset(p0 + "/time", {16}, iota(16), H5T_STD_I64LE); },
         {p0 + "/time", "found integer (64 bits), expected float64"}},
        {"time_long_double", false, [](e_t e) { e.put_dataset(p0 + "/time", {16}, iota(16), H5T_NATIVE_LDOUBLE); },
         {p0 + "/time", "found float128, expected float64"}},
        {"states_string", false,
         [](e_t e) {
             const detail::hdf5_handle type(H5Tcopy(H5T_C_S1), H5Tclose);
             check(H5Tset_size(type.get(), 8));
             e.put_dataset(p0 + "/states", {16, 4}, {}, type.get(), "r,theta,u,v");
         },
         {p0 + "/states", "found string, expected float64"}},
        // Values.
        {"states_nan", false, [](e_t e) { e.set_element(p0 + "/states", {5, 2}, nan); }, {p0 + "/states[5,2]", "found nan", "a finite number"}},
        {"controls_inf", false, [](e_t e) { e.set_element(p0 + "/controls", {7, 0}, -inf); }, {p0 + "/controls[7,0]", "found -inf"}},
        {"time_inf", false, [](e_t e) { e.set_element(p0 + "/time", {3}, inf); }, {p0 + "/time[3]", "found inf"}},
        {"costates_nan", false, [](e_t e) { e.set_element(p0 + "/costates", {15, 3}, nan); }, {p0 + "/costates[15,3]", "found nan"}},
        {"multipliers_nan", false, [](e_t e) { e.set_element(p0 + "/control_multipliers", {4, 0}, nan); },
         {p0 + "/control_multipliers[4,0]", "found nan"}},
        {"hamiltonian_nan", false, [](e_t e) { e.set_element(p0 + "/hamiltonian", {0}, nan); }, {p0 + "/hamiltonian[0]", "found nan"}},
        {"time_decreasing", false, [](e_t e) { e.set_element(p0 + "/time", {3}, 0.15); },
         {p0 + "/time[3]", "found 0.15 after 0.2", "expected strictly increasing times"}},
        {"time_repeated", false, [](e_t e) { e.set_element(p0 + "/time", {3}, 0.2); }, {p0 + "/time[3]", "found 0.2 after 0.2"}},
        {"time_one_node", false, [](e_t e) { e.put_dataset(p0 + "/time", {1}, {0.0}); }, {p0 + "/time", "found 1 node(s)", "at least 2 nodes"}},
        // Component names.
        {"states_names_wrong", false, [](e_t e) { e.put_string(p0 + "/states", "names", "r,theta,v,u"); },
         {p0 + "/states/@names", "found 'r,theta,v,u'", "'r,theta,u,v'"}},
        {"states_names_missing", false, [](e_t e) { e.remove_attribute(p0 + "/states", "names"); },
         {p0 + "/states/@names", "no such attribute", "'r,theta,u,v'"}},
        {"states_names_not_string", false, [](e_t e) { e.put_number(p0 + "/states", "names", 4.0); },
         {p0 + "/states/@names", "found float64"}},
        {"controls_names_missing", false, [](e_t e) { e.remove_attribute(p0 + "/controls", "names"); },
         {p0 + "/controls/@names", "no such attribute", "'alpha'"}},
        {"costates_names_missing", false, [](e_t e) { e.remove_attribute(p0 + "/costates", "names"); },
         {p0 + "/costates/@names", "no such attribute"}},
        {"controls_names_wrong", false, [](e_t e) { e.put_string(p0 + "/controls", "names", "beta"); },
         {p0 + "/controls/@names", "found 'beta'", "'alpha'"}},
        {"costates_names_wrong", false, [](e_t e) { e.put_string(p0 + "/costates", "names", "r,theta,u,v"); },
         {p0 + "/costates/@names", "'lambda_r,lambda_theta,lambda_u,lambda_v'"}},
        {"multipliers_names_wrong", false, [](e_t e) { e.put_string(p0 + "/control_multipliers", "names", "mu"); },
         {p0 + "/control_multipliers/@names", "found 'mu'"}},
        // hp mesh (a version 1 addition, /phases/k/mesh).
        {"mesh_is_dataset", false, [](e_t e) { e.put_dataset(p0 + "/mesh", {2}, {0.0, 8.0}); }, {p0 + "/mesh", "found a dataset, expected a group"}},
        {"mesh_points_missing", false, [](e_t e) { put_mesh(e, {0, 8}, ""); }, {p0 + "/mesh/@points", "no such attribute", "'lgl', 'lgr'"}},
        {"mesh_points_unknown", false, [](e_t e) { put_mesh(e, {0, 8}, "chebyshev"); },
         {p0 + "/mesh/@points", "found 'chebyshev'", "expected 'lgl', 'lgr', 'lg', 'cgl' or 'other'"}},
        {"mesh_starts_missing", false, [](e_t e) { e.create_group(p0 + "/mesh"); e.put_string(p0 + "/mesh", "points", "lgl"); },
         {mesh_starts, "found nothing, expected a dataset"}},
        {"mesh_starts_string", false,
         [](e_t e) {
             const detail::hdf5_handle type(H5Tcopy(H5T_C_S1), H5Tclose);
             check(H5Tset_size(type.get(), 8));
             e.create_group(p0 + "/mesh");
             e.put_string(p0 + "/mesh", "points", "lgl");
             e.put_dataset(mesh_starts, {2}, {}, type.get());
         },
         {mesh_starts, "found string", "integers"}},
        {"mesh_starts_rank_2", false, [](e_t e) { put_mesh(e, {0, 8}, "lgl"); e.put_dataset(mesh_starts, {1, 2}, {0, 8}, H5T_STD_I64LE); },
         {mesh_starts, "found rank 2 (1,2)", "expected rank 1 (K) integers"}},
        {"mesh_starts_empty", false, [](e_t e) { put_mesh(e, {}, "lgl"); }, {mesh_starts, "found (0)", "at least one interval start"}},
        {"mesh_first_not_0", false, [](e_t e) { put_mesh(e, {3, 8}, "lgl"); }, {mesh_starts + "[0]", "found 3", "expected 0"}},
        {"mesh_not_increasing", false, [](e_t e) { put_mesh(e, {0, 8, 8}, "lgr"); },
         {mesh_starts + "[2]", "found 8 after 8", "strictly increasing"}},
        {"mesh_start_at_last_node", false, [](e_t e) { put_mesh(e, {0, 7, 15}, "lgl"); },
         {mesh_starts + "[2]", "found 15", "expected below 15 (N - 1 for 16 nodes"}},
        {"mesh_start_fractional", false, [](e_t e) { put_mesh(e, {0, 7.5}, "lgl", H5T_IEEE_F64LE); },
         {mesh_starts + "[1]", "found 7.5", "a whole node index"}},
        {"mesh_starts_declared_1e9", false,
         [](e_t e) { put_mesh(e, {0}, "lgl"); put_huge_dataset(e, mesh_starts, {1'000'000'000}); },
         {mesh_starts, "found (1000000000)", "at most 1000000 entries"}},
        // Knots.
        {"knots_missing", true, [](e_t e) { e.remove("/knots"); }, {"/knots", "found nothing", "1 knot group(s)"}},
        {"knots_too_many", true, [](e_t e) { e.create_group("/knots/1"); e.put_string("/knots/1", "kind", "stay"); },
         {"/knots", "found 2 member(s)", "1 knot group(s)"}},
        {"knot_in_single_phase", false,
         [](e_t e) { e.create_group("/knots"); e.create_group("/knots/0"); e.put_string("/knots/0", "kind", "continuous"); },
         {"/knots", "found 1 member(s)", "0 knot group(s)"}},
        {"knot_misnamed", true, [](e_t e) { check(H5Lmove(e.file(), "/knots/0", e.file(), "/knots/first", H5P_DEFAULT, H5P_DEFAULT)); },
         {"/knots/first", "unexpected member"}},
        {"knot_kind_unknown", true, [](e_t e) { e.put_string("/knots/0", "kind", "warp"); }, {"/knots/0/@kind", "'warp'", "'swingby'"}},
        {"knot_kind_missing", true, [](e_t e) { e.remove_attribute("/knots/0", "kind"); }, {"/knots/0/@kind", "no such attribute"}},
        {"delta_v_length", true, [](e_t e) { e.put_dataset("/knots/0/delta_v", {3}, iota(3)); }, {"/knots/0/delta_v", "found (3), expected (4)"}},
        {"delta_v_nan", true, [](e_t e) { e.set_element("/knots/0/delta_v", {1}, nan); }, {"/knots/0/delta_v[1]", "found nan"}},
        // Data that is not in this file.
        {"external_link", false,
         [](e_t e) {
             e.remove(p0 + "/costates");
             check(H5Lcreate_external("elsewhere.h5", "/costates", e.file(), (p0 + "/costates").c_str(), H5P_DEFAULT, H5P_DEFAULT));
         },
         {p0 + "/costates", "found an external link"}},
        {"soft_link", false,
         [](e_t e) {
             e.remove(p0 + "/states");
             check(H5Lcreate_soft((p0 + "/costates").c_str(), e.file(), (p0 + "/states").c_str(), H5P_DEFAULT, H5P_DEFAULT));
         },
         {p0 + "/states", "found a soft link"}},
        {"soft_link_group", false,
         [](e_t e) {
             check(H5Lmove(e.file(), p0.c_str(), e.file(), "/real", H5P_DEFAULT, H5P_DEFAULT));
             check(H5Lcreate_soft("/real", e.file(), p0.c_str(), H5P_DEFAULT, H5P_DEFAULT));
         },
         {p0, "found a soft link"}},
        {"virtual_dataset", false,
         [](e_t e) {
             e.remove(p0 + "/hamiltonian");
             const hsize_t n = 16;
             const detail::hdf5_handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
             const detail::hdf5_handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
             check(H5Pset_virtual(dcpl.get(), space.get(), ".", (p0 + "/time").c_str(), space.get()));
             const detail::hdf5_handle d(H5Dcreate2(e.file(), (p0 + "/hamiltonian").c_str(), H5T_IEEE_F64LE, space.get(),
                                                    H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose);
             check(d.get());
         },
         {p0 + "/hamiltonian", "found a virtual dataset"}},
        {"external_storage", false,
         [](e_t e) {
             e.remove(p0 + "/hamiltonian");
             const hsize_t n = 16;
             const detail::hdf5_handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
             const detail::hdf5_handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
             check(H5Pset_external(dcpl.get(), "hamiltonian.raw", 0, n * sizeof(double)));
             const detail::hdf5_handle d(H5Dcreate2(e.file(), (p0 + "/hamiltonian").c_str(), H5T_IEEE_F64LE, space.get(),
                                                    H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose);
             check(d.get());
         },
         {p0 + "/hamiltonian", "found external storage in 1 raw file(s)"}},
        // Declared sizes beyond read_limits, refused before any allocation:
        // reading (10^9, 4) float64 values would take 32 GB.
        {"huge_states", false, [](e_t e) { put_huge_dataset(e, p0 + "/states", {1'000'000'000, 4}); },
         {p0 + "/states", "found (1000000000,4)", "at most 1000000 nodes"}},
        {"huge_time", false, [](e_t e) { put_huge_dataset(e, p0 + "/time", {1'000'000'000}); },
         {p0 + "/time", "found (1000000000)", "at most 1000000 nodes"}},
        {"string_beyond_the_limit", false, [](e_t e) { e.put_string("/", "producer", std::string(70'000, 'x')); },
         {"/@producer", "a string longer than the limit", "at most 65536 bytes"}},
        {"parameters_beyond_the_limit", false,
         [](e_t e) {
             for (int i = 0; i < 1025; ++i) e.put_number("/parameters", "p" + std::to_string(i), 1.0);
         },
         {"/parameters", "found more than 1024 attributes"}},
        {"huge_delta_v", true, [](e_t e) { put_huge_dataset(e, "/knots/0/delta_v", {100'000}); },
         {"/knots/0/delta_v", "found (100000)", "at most 64 entries"}},
        {"huge_columns", false, [](e_t e) { put_huge_dataset(e, p0 + "/costates", {16, 1'000'000}); },
         {p0 + "/costates", "found (16,1000000)", "at most 64 columns"}},
    };
}

void PrintTo(const malformed_case& c, std::ostream* os)
{
    *os << c.name;
}

class malformed_file : public ::testing::TestWithParam<std::tuple<named_reader, malformed_case>> {};

TEST_P(malformed_file, is_refused_naming_the_file_and_the_piece)
{
    const auto& [r, c] = GetParam();
    const temp_dir dir;
    const auto path = dir.file(std::string(c.name) + ".h5");
    write_edited(path, c.two_phases ? two_phase_solution() : one_phase_solution(), c.edit);
    const auto message = input_error_message([&] { (void)r.read(path, read_limits{}); });
    RecordProperty("message", message);
    EXPECT_THAT(message, StartsWith(path + ": "));
    for (const auto& piece : c.pieces) EXPECT_THAT(message, HasSubstr(piece));
    if (std::string(r.name) == "in_process") {
        EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << "an HDF5 object left open on the error path";
    }
}

INSTANTIATE_TEST_SUITE_P(every_defect, malformed_file,
                         ::testing::Combine(::testing::ValuesIn(both_readers()),
                                            ::testing::ValuesIn(malformed_cases())),
                         [](const auto& info) {
                             return std::string(std::get<0>(info.param).name) + "_" + std::get<1>(info.param).name;
                         });

class unreadable_file : public ::testing::TestWithParam<named_reader> {};

TEST_P(unreadable_file, missing_file_is_refused)
{
    const temp_dir dir;
    const auto path = dir.file("absent.h5");
    const auto message = input_error_message([&] { (void)GetParam().read(path, read_limits{}); });
    EXPECT_THAT(message, StartsWith(path + ": "));
    EXPECT_THAT(message, HasSubstr("No such file or directory"));
}

TEST_P(unreadable_file, directory_is_refused)
{
    const temp_dir dir;
    const auto path = dir.file("");
    const auto message = input_error_message([&] { (void)GetParam().read(path, read_limits{}); });
    EXPECT_THAT(message, StartsWith(path + ": "));
    EXPECT_THAT(message, HasSubstr("not a regular file"));
}

TEST_P(unreadable_file, text_file_is_refused)
{
    const temp_dir dir;
    const auto path = dir.file("solution.h5");
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("t;r;theta\n0;1;0\n", f);
    std::fclose(f);
    const auto message = input_error_message([&] { (void)GetParam().read(path, read_limits{}); });
    EXPECT_THAT(message, StartsWith(path + ": "));
    EXPECT_THAT(message, HasSubstr("without an HDF5 signature"));
}

TEST_P(unreadable_file, a_csv_file_named_h5_is_read_as_csv_by_its_signature)
{
    // The format is the file's signature (a header row naming `time`), never
    // its name: a CSV file states no model, so without one it is refused so.
    const temp_dir dir;
    const auto path = dir.file("solution.h5");
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("time,r,theta\n0,1,0\n", f);
    std::fclose(f);
    const auto message = input_error_message([&] { (void)GetParam().read(path, read_limits{}); });
    EXPECT_THAT(message, StartsWith(path + ": the model: found a csv file"));
    EXPECT_THAT(message, HasSubstr("expected them from --case CASE.json, or --model ID"));
}

TEST_P(unreadable_file, truncated_hdf5_file_is_refused)
{
    const temp_dir dir;
    const auto path = dir.file("cut.h5");
    write_edited(path, two_phase_solution(), [](h5_edit&) {});
    std::filesystem::resize_file(path, 1024);
    const auto message = input_error_message([&] { (void)GetParam().read(path, read_limits{}); });
    EXPECT_THAT(message, StartsWith(path + ": "));
}

TEST_P(unreadable_file, phase_count_beyond_the_limit_is_refused)
{
    const temp_dir dir;
    const auto path = dir.file("phases.h5");
    write_edited(path, two_phase_solution(), [](h5_edit&) {});
    read_limits limits;
    limits.max_phases = 1;
    const auto message = input_error_message([&] { (void)GetParam().read(path, limits); });
    EXPECT_THAT(message, StartsWith(path + ": /phases: found 2 members, expected at most 1"));
}

TEST_P(unreadable_file, node_count_beyond_the_limit_is_refused)
{
    const temp_dir dir;
    const auto path = dir.file("nodes.h5");
    write_edited(path, one_phase_solution(), [](h5_edit&) {});
    read_limits limits;
    limits.max_nodes = 15;
    const auto message = input_error_message([&] { (void)GetParam().read(path, limits); });
    EXPECT_THAT(message, StartsWith(path + ": /phases/0/time: found (16), expected at most 15 nodes"));
}

TEST_P(unreadable_file, component_count_beyond_the_limit_is_refused)
{
    const temp_dir dir;
    const auto path = dir.file("components.h5");
    write_edited(path, one_phase_solution(), [](h5_edit&) {});
    read_limits limits;
    limits.max_components = 3;
    const auto message = input_error_message([&] { (void)GetParam().read(path, limits); });
    EXPECT_THAT(message, StartsWith(path + ": /phases/0/states: found (16,4), expected at most 3 columns"));
}

INSTANTIATE_TEST_SUITE_P(both_readers, unreadable_file, ::testing::ValuesIn(both_readers()),
                         [](const auto& info) { return std::string(info.param.name); });

} // namespace
} // namespace ocpaudit::test
