// The public reproducers of HDF5 CVEs (shared/hostile-hdf5, see its README):
// several crash or hang HDF5 1.10.8 before any check of ours can run. Every
// one must come back from read_solution as an input_error naming the file,
// and the test process must neither crash nor hang.

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <set>

namespace ocpaudit {
namespace {

namespace fs = std::filesystem;

// NOTE: a hang costs the whole timeout; 5 s is ample for a file of a few
// hundred kilobytes (a well-formed one reads in milliseconds).
constexpr double hostile_timeout_seconds = 5.0;

/// Files of whose crash in HDF5 1.10.8 the README of hostile-hdf5 is sure:
/// a bare H5Fopen + H5Fclose segfaults on them.
bool crashes_hdf5_on_open(const std::string& name)
{
    return name == "cve-2020-10812.h5" || name.rfind("cve-2025-6269-", 0) == 0 || name == "cve-2025-6516.h5";
}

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
        if (crashes_hdf5_on_open(name)) {
            EXPECT_THAT(message, ::testing::HasSubstr("signal")) << name << " crashes HDF5 (README)";
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::string summary = fmt::format("{} hostile files, all refused in {:.1f} s:", files.size(), seconds);
    for (const auto& [reason, count] : by_reason) summary += fmt::format(" {} {},", count, reason);
    for (const auto& [reason, names] : signals_and_timeouts)
        for (const auto& n : names) summary += fmt::format("\n  [{}] {}", reason, n);
    std::cout << summary << '\n';
    RecordProperty("summary", summary);
}

} // namespace
} // namespace ocpaudit
