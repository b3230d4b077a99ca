// Files the reader must accept: what write_solution writes (read back bit for
// bit), the shared sample, and the variations real producers write (MATLAB's
// fixed-length strings, ASCII strings, integer attributes, float32 data,
// compressed chunks, blanks in @names, members a later format may add).

#include "test_files.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/importers/solution_reader.hpp"
#include "ocpaudit/importers/solution_writer.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

namespace ocpaudit::test {
namespace {

class valid_file : public ::testing::TestWithParam<named_reader> {
protected:
    [[nodiscard]] solution read(const std::string& path) const { return GetParam().read(path, read_limits{}); }
};

template <class T>
void expect_same_optional(const std::optional<T>& a, const std::optional<T>& b, const char* what)
{
    ASSERT_EQ(a.has_value(), b.has_value()) << what;
    if (a) {
        ASSERT_EQ(a->rows(), b->rows()) << what;
        ASSERT_EQ(a->cols(), b->cols()) << what;
        EXPECT_TRUE(*a == *b) << what << " differs";
    }
}

/// Exact equality: a round trip through float64 storage loses nothing.
void expect_same(const solution& a, const solution& b)
{
    EXPECT_EQ(a.format_version, b.format_version);
    EXPECT_EQ(a.model, b.model);
    EXPECT_EQ(a.cost, b.cost);
    EXPECT_EQ(a.producer, b.producer);
    EXPECT_EQ(a.parameters, b.parameters);
    EXPECT_EQ(a.static_parameters, b.static_parameters);
    ASSERT_EQ(a.phases.size(), b.phases.size());
    for (std::size_t k = 0; k < a.phases.size(); ++k) {
        const auto& p = a.phases[k];
        const auto& q = b.phases[k];
        EXPECT_EQ(p.name, q.name);
        ASSERT_EQ(p.time.size(), q.time.size());
        EXPECT_TRUE(p.time == q.time) << "time of phase " << k;
        ASSERT_EQ(p.states.rows(), q.states.rows());
        ASSERT_EQ(p.states.cols(), q.states.cols());
        EXPECT_TRUE(p.states == q.states) << "states of phase " << k;
        ASSERT_EQ(p.controls.cols(), q.controls.cols());
        EXPECT_TRUE(p.controls == q.controls) << "controls of phase " << k;
        expect_same_optional(p.costates, q.costates, "costates");
        expect_same_optional(p.hamiltonian, q.hamiltonian, "hamiltonian");
        expect_same_optional(p.control_multipliers, q.control_multipliers, "control_multipliers");
        ASSERT_EQ(p.mesh.has_value(), q.mesh.has_value()) << "mesh of phase " << k;
        if (p.mesh) {
            EXPECT_EQ(p.mesh->interval_start_nodes, q.mesh->interval_start_nodes);
            EXPECT_EQ(p.mesh->points, q.mesh->points);
        }
    }
    ASSERT_EQ(a.knots.size(), b.knots.size());
    for (std::size_t k = 0; k < a.knots.size(); ++k) {
        EXPECT_EQ(a.knots[k].kind, b.knots[k].kind);
        EXPECT_EQ(a.knots[k].body, b.knots[k].body);
        expect_same_optional(a.knots[k].delta_v, b.knots[k].delta_v, "delta_v");
    }
}

TEST_P(valid_file, round_trip_of_two_phases_is_exact)
{
    const temp_dir dir;
    const auto path = dir.file("two.h5");
    const auto written = two_phase_solution();
    write_solution(path, written);
    const auto back = read(path);
    EXPECT_EQ(back.source, path);
    expect_same(written, back);
}

TEST_P(valid_file, round_trip_of_static_parameters_is_exact)
{
    const temp_dir dir;
    const auto path = dir.file("statics.h5");
    auto written = one_phase_solution();
    written.static_parameters = {{"nu_earth", -0.3 + 1e-16}, {"nu_mars", 2.0 + 4e-16}, {"_k2", 7.0}};
    write_solution(path, written);
    expect_same(written, read(path));
    written.static_parameters.clear();
    write_solution(path, written);
    EXPECT_TRUE(read(path).static_parameters.empty()) << "a file without /static_parameters has none";
}

TEST_P(valid_file, round_trip_of_hp_meshes_is_exact)
{
    // Phase 0: 16 nodes in intervals starting at 0, 5, 10 (three intervals of
    // LGR points, the shared boundary listed once); phase 1 keeps no mesh.
    const temp_dir dir;
    const auto path = dir.file("mesh.h5");
    auto written = two_phase_solution();
    written.phases[0].mesh = phase_mesh{{0, 5, 10}, mesh_points::lgr};
    write_solution(path, written);
    const auto back = read(path);
    expect_same(written, back);
    ASSERT_TRUE(back.phases[0].mesh.has_value());
    EXPECT_EQ(back.phases[0].mesh->interval_start_nodes, (std::vector<Eigen::Index>{0, 5, 10}));
    EXPECT_EQ(back.phases[0].mesh->points, mesh_points::lgr);
    EXPECT_FALSE(back.phases[1].mesh.has_value()) << "a phase without /mesh reads as before";
    for (const auto points : {mesh_points::lgl, mesh_points::lg, mesh_points::cgl, mesh_points::other}) {
        written.phases[0].mesh = phase_mesh{{0}, points};
        write_solution(path, written);
        EXPECT_EQ(read(path).phases[0].mesh->points, points) << to_string(points);
    }
}

TEST_P(valid_file, a_mesh_written_as_doubles_by_matlab_is_read)
{
    // MATLAB's h5create writes double unless told 'Datatype','int64'.
    const temp_dir dir;
    const auto path = dir.file("mesh_double.h5");
    write_edited(path, one_phase_solution(), [](h5_edit& e) {
        e.create_group("/phases/0/mesh");
        e.put_dataset("/phases/0/mesh/interval_start_nodes", {2}, {0.0, 8.0});
        e.put_fixed_string("/phases/0/mesh", "points", "lgl", 8, H5T_STR_SPACEPAD);
    });
    const auto sol = read(path);
    ASSERT_TRUE(sol.phases[0].mesh.has_value());
    EXPECT_EQ(sol.phases[0].mesh->interval_start_nodes, (std::vector<Eigen::Index>{0, 8}));
    EXPECT_EQ(sol.phases[0].mesh->points, mesh_points::lgl);
}

TEST_P(valid_file, round_trip_without_optional_members_is_exact)
{
    const temp_dir dir;
    const auto path = dir.file("bare.h5");
    auto written = one_phase_solution();
    written.producer.clear();
    written.phases[0].name.clear();
    written.phases[0].costates.reset();
    written.phases[0].hamiltonian.reset();
    written.phases[0].control_multipliers.reset();
    write_solution(path, written);
    expect_same(written, read(path));
}

TEST_P(valid_file, shared_sample_reads)
{
    const std::filesystem::path sample = std::filesystem::path(OCPAUDIT_SHARED_DIR) / "samples" / "flyby_sample.h5";
    if (!std::filesystem::exists(sample)) GTEST_SKIP() << "no shared sample at " << sample;
    const auto sol = read(sample.string());
    EXPECT_EQ(sol.model, "sail2d-polar");
    EXPECT_EQ(sol.cost, cost_kind::minimum_time);
    EXPECT_EQ(sol.parameters.at("beta"), 0.17) << "solution-format.md: beta = 0.17";
    ASSERT_EQ(sol.phases.size(), 1U);
    EXPECT_TRUE(sol.knots.empty());
    const auto& p = sol.phases[0];
    EXPECT_EQ(p.nodes(), 16) << "16 LGL nodes";
    EXPECT_NEAR(p.tf(), 2.8494, 1e-4) << "final time 2.8494 TU given to 4 decimals";
    ASSERT_TRUE(p.costates.has_value());
    EXPECT_EQ(p.costates->cols(), 4);
    EXPECT_TRUE(p.hamiltonian.has_value());
}

TEST_P(valid_file, matlab_fixed_length_strings_are_accepted)
{
    const temp_dir dir;
    for (const auto pad : {H5T_STR_NULLPAD, H5T_STR_NULLTERM, H5T_STR_SPACEPAD}) {
        const auto path = dir.file(fmt::format("matlab{}.h5", static_cast<int>(pad)));
        write_edited(path, two_phase_solution(), [pad](h5_edit& e) {
            e.put_fixed_string("/", "format", "ocpaudit-solution", 32, pad);
            e.put_fixed_string("/", "model", "sail2d-polar", 12, pad); // exactly the length: no padding at all
            e.put_fixed_string("/", "cost", "mayer", 8, pad, 1);       // 1-element dataspace
            e.put_fixed_string("/", "producer", "MATLAB R2023a", 40, pad);
            e.put_fixed_string("/phases/0", "name", "outbound", 9, pad);
            e.put_fixed_string("/phases/0/states", "names", "r,theta,u,v", 20, pad);
            e.put_fixed_string("/phases/0/controls", "names", "alpha", 5, pad);
            e.put_fixed_string("/knots/0", "kind", "swingby", 10, pad);
            e.put_fixed_string("/knots/0", "body", "mars", 7, pad);
        });
        const auto sol = read(path);
        EXPECT_EQ(sol.model, "sail2d-polar") << "pad " << pad;
        EXPECT_EQ(sol.cost, cost_kind::mayer);
        EXPECT_EQ(sol.producer, "MATLAB R2023a");
        EXPECT_EQ(sol.phases[0].name, "outbound");
        EXPECT_EQ(sol.knots[0].kind, knot_kind::swingby);
        EXPECT_EQ(sol.knots[0].body, "mars");
    }
}

TEST_P(valid_file, ascii_strings_blanks_in_names_and_integer_attributes_are_accepted)
{
    const temp_dir dir;
    const auto path = dir.file("variants.h5");
    write_edited(path, one_phase_solution(), [](h5_edit& e) {
        e.put_string("/", "model", "sail2d-polar", H5T_CSET_ASCII);
        e.put_number("/", "format_version", 1, H5T_STD_U8LE);
        e.put_number("/parameters", "mu", 1, H5T_STD_I64LE);
        e.put_string("/phases/0/states", "names", "r, theta, u, v");
        e.put_string("/phases/0/costates", "names", " lambda_r,lambda_theta ,lambda_u,lambda_v ");
    });
    const auto sol = read(path);
    EXPECT_EQ(sol.model, "sail2d-polar");
    EXPECT_EQ(sol.parameters.at("mu"), 1.0);
    EXPECT_EQ(sol.phases[0].states.cols(), 4);
    const std::vector<std::string> states{"r", "theta", "u", "v"};
    EXPECT_EQ(sol.phases[0].names.states, states) << "the names as declared, blanks removed";
    EXPECT_FALSE(sol.phases[0].names.control_multipliers.has_value()) << "write_solution gives the multipliers none";
}

TEST_P(valid_file, float32_and_compressed_data_are_accepted)
{
    const temp_dir dir;
    const auto path = dir.file("float32.h5");
    const auto written = one_phase_solution();
    write_edited(path, written, [&](h5_edit& e) {
        std::vector<double> time(written.phases[0].time.data(), written.phases[0].time.data() + 16);
        e.put_dataset("/phases/0/time", {16}, time, H5T_IEEE_F32LE);
        e.remove("/phases/0/states");
        const hsize_t dims[2] = {16, 4};
        const hsize_t chunk[2] = {4, 4};
        const detail::hdf5_handle space(H5Screate_simple(2, dims, nullptr), H5Sclose);
        const detail::hdf5_handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        ASSERT_GE(H5Pset_chunk(dcpl.get(), 2, chunk), 0);
        ASSERT_GE(H5Pset_deflate(dcpl.get(), 6), 0);
        const detail::hdf5_handle d(H5Dcreate2(e.file(), "/phases/0/states", H5T_IEEE_F64BE, space.get(), H5P_DEFAULT,
                                               dcpl.get(), H5P_DEFAULT),
                                    H5Dclose);
        ASSERT_GE(d.get(), 0);
        const auto values = row_major_values(written.phases[0].states);
        ASSERT_GE(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
        e.put_string("/phases/0/states", "names", "r,theta,u,v");
    });
    const auto sol = read(path);
    for (int i = 0; i < 16; ++i)
        EXPECT_EQ(sol.phases[0].time(i), static_cast<double>(static_cast<float>(written.phases[0].time(i))))
            << "float32 widens exactly; node " << i;
    EXPECT_TRUE(sol.phases[0].states == written.phases[0].states) << "big-endian, deflated float64 is exact";
}

TEST_P(valid_file, members_a_later_version_may_add_are_ignored)
{
    const temp_dir dir;
    const auto path = dir.file("later.h5");
    const auto written = one_phase_solution();
    write_edited(path, written, [](h5_edit& e) {
        e.put_string("/", "created", "2024-01-01");
        e.put_dataset("/phases/0/path_constraints", {16}, std::vector<double>(16, 0.0));
        e.create_group("/provenance");
    });
    expect_same(written, read(path));
}

INSTANTIATE_TEST_SUITE_P(both_readers, valid_file,
                         ::testing::ValuesIn(both_readers()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(write_solution, refuses_inconsistent_shapes)
{
    const temp_dir dir;
    const auto path = dir.file("bad.h5");
    auto sol = one_phase_solution();
    sol.phases[0].states.conservativeResize(16, 3);
    const auto message = input_error_message([&] { write_solution(path, sol); });
    EXPECT_THAT(message, ::testing::StartsWith(path + ": /phases/0/states: found (16,3), expected (16,4)"));
}

TEST(write_solution, refuses_an_unknown_model)
{
    const temp_dir dir;
    const auto path = dir.file("bad.h5");
    auto sol = one_phase_solution();
    sol.model = "sail9";
    const auto message = input_error_message([&] { write_solution(path, sol); });
    EXPECT_THAT(message, ::testing::StartsWith(path + ": /@model: found 'sail9'"));
}

TEST(write_solution, reports_an_unwritable_path)
{
    const temp_dir dir;
    try {
        write_solution(dir.file("no/such/dir/x.h5"), one_phase_solution());
        ADD_FAILURE() << "nothing thrown";
    } catch (const input_error& e) {
        ADD_FAILURE() << "not a defect of the input: " << e.what();
    } catch (const std::runtime_error& e) {
        EXPECT_THAT(e.what(), ::testing::HasSubstr("cannot write"));
    }
}

} // namespace
} // namespace ocpaudit::test
