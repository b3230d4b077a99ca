#pragma once
// Running ocpaudit and the tools that read its report files (tests/reports only).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ocpaudit::testing {

namespace fs = std::filesystem;

struct run_result {
    int status = -1;
    std::string out;
    std::string err;
};

inline std::string slurp(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The directory of the current test's files, under the build tree (kept, so
/// the pages, screenshots and XML can be looked at after the run).
inline fs::path report_dir()
{
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::path(OCPAUDIT_REPORT_DIR) / (std::string(info->test_suite_name()) + "." + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

/// @p command run by the shell, its stdout and stderr captured through files in @p dir.
inline run_result run_shell(const std::string& command, const fs::path& dir)
{
    const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
    const std::string cmd = command + " >'" + out.string() + "' 2>'" + err.string() + "'";
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

inline run_result run_ocpaudit(const std::string& args, const fs::path& dir)
{
    return run_shell(std::string("'") + OCPAUDIT_EXE + "' " + args, dir);
}

inline std::string source(const std::string& rel) { return std::string(OCPAUDIT_SOURCE_DIR) + "/" + rel; }

} // namespace ocpaudit::testing
