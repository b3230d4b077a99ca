// The public reproducers of HDF5 CVEs (shared/hostile-hdf5, see its README):
// several crash or hang HDF5 1.10.8 before any check of ours can run. Every
// one must come back from read_solution as an input_error naming the file,
// and the test process must neither crash nor hang.

#include "sandbox.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <cstdlib>
#include <iostream>

#include <hdf5.h>

namespace ocpaudit {
namespace {

namespace fs = std::filesystem;

// NOTE: a hang costs the whole timeout; 5 s is ample for a file of a few
// hundred kilobytes (a well-formed one reads in milliseconds).
constexpr double hostile_timeout_seconds = 5.0;

/// Files on which, says the README of hostile-hdf5, a bare H5Fopen + H5Fclose
/// segfaults HDF5 1.10.8.
const std::vector<std::string> readme_crashers{"cve-2020-10812.h5", "cve-2025-6269-1.h5", "cve-2025-6269-2.h5",
                                              "cve-2025-6269-3.h5", "cve-2025-6269-4.h5", "cve-2025-6516.h5"};

std::string refusal_reason(const std::string& message)
{
    if (message.find("HDF5 crashed: signal") != std::string::npos) return "crash signal";
    if (message.find("did not finish within") != std::string::npos) return "timeout";
    if (message.find("ran out of memory") != std::string::npos ||
        message.find("exceeded its CPU time limit") != std::string::npos)
        return "resource limit";
    return "format check";
}

TEST(hostile_files, every_one_is_refused_as_an_input_error)
{
    const fs::path dir = fs::path(OCPAUDIT_SHARED_DIR) / "hostile-hdf5";
    if (!fs::is_directory(dir)) GTEST_SKIP() << "no hostile files at " << dir;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const auto name = entry.path().filename().string();
        // NOTE: a few reproducers lack the .h5 suffix; all but the two documents are read.
        if (entry.is_regular_file() && name != "README.md" && name != "COPYING") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    ASSERT_FALSE(files.empty());

    read_limits limits;
    limits.timeout_seconds = hostile_timeout_seconds;
    std::map<std::string, int> by_reason;
    std::map<std::string, std::vector<std::string>> signals_and_timeouts;
    const auto start = std::chrono::steady_clock::now();
    for (const auto& file : files) {
        const auto name = file.filename().string();
        std::string message;
        try {
            (void)read_solution(file.string(), limits);
            ADD_FAILURE() << name << " was read as a valid solution";
            continue;
        } catch (const input_error& e) {
            message = e.what();
        } catch (const std::exception& e) {
            ADD_FAILURE() << name << ": not an input_error: " << e.what();
            continue;
        }
        EXPECT_THAT(message, ::testing::StartsWith(file.string() + ": ")) << name;
        const auto reason = refusal_reason(message);
        ++by_reason[reason];
        if (reason != "format check") signals_and_timeouts[reason].push_back(name + " -> " + message.substr(file.string().size() + 2));
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::string summary = fmt::format("{} hostile files, all refused in {:.1f} s:", files.size(), seconds);
    for (const auto& [reason, count] : by_reason) summary += fmt::format(" {} {},", count, reason);
    for (const auto& [reason, names] : signals_and_timeouts)
        for (const auto& n : names) summary += fmt::format("\n  [{}] {}", reason, n);
    std::cout << summary << '\n';
    RecordProperty("summary", summary);
}

// The README's crashers do crash HDF5, and the sandbox turns that into a
// result. (read_solution refuses them before: H5Fopen succeeds, opening the
// root group fails, and the crash waits in the library's teardown at exit(),
// which the reader child skips with _exit(); the test above shows they are
// refused as format errors.)
TEST(hostile_files, readme_crashers_crash_a_bare_open_and_close_only_inside_the_sandbox)
{
    const fs::path dir = fs::path(OCPAUDIT_SHARED_DIR) / "hostile-hdf5";
    if (!fs::is_directory(dir)) GTEST_SKIP() << "no hostile files at " << dir;
    detail::sandbox_limits limits;
    limits.timeout_seconds = hostile_timeout_seconds;
    for (const auto& name : readme_crashers) {
        const auto path = (dir / name).string();
        if (!fs::exists(path)) {
            ADD_FAILURE() << name << " listed by the README is missing";
            continue;
        }
        const auto result = detail::run_sandboxed(
            [&]() -> std::string {
                H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
                const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
                if (file >= 0) H5Fclose(file);
                std::exit(0); // runs HDF5's teardown, as any program ending normally would
            },
            limits);
        EXPECT_EQ(result.status, detail::child_result::kind::failure) << name;
#ifdef __SANITIZE_ADDRESS__
        // NOTE: under ASan (tools/sanitize.sh) its memcpy interceptor stops some
        // of libhdf5's overflows before they become a SIGSEGV, and ASan exits with 1.
        EXPECT_THAT(result.payload, ::testing::AnyOf("crashed: signal 11 (SIGSEGV)",
                                                     "exited with status 1 without a complete result"))
            << name;
#else
        EXPECT_EQ(result.payload, "crashed: signal 11 (SIGSEGV)") << name;
#endif
    }
}

// NOTE: a cap on the bytes the walk reads from one dataset or attribute, so
// that the walk stays a test of crashes and hangs, not of memory.
constexpr hssize_t walk_max_bytes = 64 << 20;

void walk_read(hid_t type, hid_t space, const std::function<herr_t(hid_t, void*)>& read)
{
    const hssize_t points = H5Sget_simple_extent_npoints(space);
    const std::size_t size = H5Tget_size(type);
    if (points <= 0 || size == 0 || points > walk_max_bytes / static_cast<hssize_t>(size)) return;
    std::vector<char> buffer(static_cast<std::size_t>(points) * size);
    read(type, buffer.data());
}

herr_t walk_attribute(hid_t object, const char* name, const H5A_info_t* /*info*/, void* /*data*/)
{
    const hid_t attr = H5Aopen(object, name, H5P_DEFAULT);
    if (attr < 0) return 0;
    const hid_t type = H5Aget_type(attr);
    const hid_t space = H5Aget_space(attr);
    // NOTE: variable-length data would need reclaiming; the walk reads fixed-size data only.
    if (type >= 0 && space >= 0 && H5Tdetect_class(type, H5T_VLEN) <= 0 && H5Tis_variable_str(type) <= 0)
        walk_read(type, space, [&](hid_t t, void* b) { return H5Aread(attr, t, b); });
    H5Sclose(space);
    H5Tclose(type);
    H5Aclose(attr);
    return 0;
}

herr_t walk_link(hid_t group, const char* name, const H5L_info_t* /*info*/, void* /*data*/)
{
    const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
    if (object < 0) return 0;
    hsize_t position = 0;
    H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &position, walk_attribute, nullptr);
    if (H5Iget_type(object) == H5I_DATASET) {
        const hid_t type = H5Dget_type(object);
        const hid_t space = H5Dget_space(object);
        if (type >= 0 && space >= 0 && H5Tdetect_class(type, H5T_VLEN) <= 0 && H5Tis_variable_str(type) <= 0)
            walk_read(type, space, [&](hid_t t, void* b) { return H5Dread(object, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, b); });
        H5Sclose(space);
        H5Tclose(type);
    }
    H5Oclose(object);
    return 0;
}

// What the sandbox is for: a reader that goes as deep as h5dump does (every
// object, attribute and dataset) crashes and hangs HDF5 on some of these
// files. Run in the sandbox, every such crash and hang comes back to this
// process as a result, and this process carries on.
TEST(hostile_files, a_walk_through_everything_crashes_or_hangs_only_the_child)
{
    const fs::path dir = fs::path(OCPAUDIT_SHARED_DIR) / "hostile-hdf5";
    if (!fs::is_directory(dir)) GTEST_SKIP() << "no hostile files at " << dir;
    detail::sandbox_limits limits;
    limits.timeout_seconds = hostile_timeout_seconds;
    limits.memory_bytes = std::size_t{1} << 30;
    std::map<std::string, int> outcomes;
    std::string failures;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const auto name = entry.path().filename().string();
        if (!entry.is_regular_file() || name == "README.md" || name == "COPYING") continue;
        const auto path = entry.path().string();
        const auto result = detail::run_sandboxed(
            [&]() -> std::string {
                H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
                const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
                if (file < 0) return "not opened";
                H5Lvisit(file, H5_INDEX_NAME, H5_ITER_INC, walk_link, nullptr);
                H5Fclose(file);
                return "walked";
            },
            limits);
        ++outcomes[result.payload];
        if (result.status != detail::child_result::kind::ok) failures += fmt::format("\n  {}: {}", name, result.payload);
    }
    std::string summary = "walk outcomes:";
    for (const auto& [outcome, count] : outcomes) summary += fmt::format(" {} x '{}',", count, outcome);
    std::cout << summary << failures << '\n';
    RecordProperty("summary", summary);
    int crashes = 0;
    for (const auto& [outcome, count] : outcomes)
        if (outcome.rfind("crashed: signal", 0) == 0) crashes += count;
    EXPECT_GT(crashes, 0) << "the README reports crashes of HDF5 1.10.8 on these files";
}

} // namespace
} // namespace ocpaudit
