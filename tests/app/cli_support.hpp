#pragma once
// Running the ocpaudit executable as a CI does: its exit status, stdout and
// stderr, in a fresh directory per test.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ocpaudit::test {

struct run_result {
    int status = -1;
    std::string out;
    std::string err;
};

inline std::string slurp(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// A test with its own directory m_dir, removed afterwards, and run(ARGS).
class cli_fixture : public ::testing::Test {
protected:
    void SetUp() override
    {
        auto name = std::string(::testing::UnitTest::GetInstance()->current_test_info()->name());
        for (auto& c : name)
            if (c == '/') c = '_';
        m_dir = std::filesystem::temp_directory_path() / ("ocpaudit_cli_" + std::to_string(::getpid()) + "_" + name);
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }

    /// Runs `ocpaudit ARGS` through the shell (@p args is shell text).
    [[nodiscard]] run_result run(const std::string& args) const
    {
        const auto out = m_dir / "stdout.txt", err = m_dir / "stderr.txt";
        const std::string cmd = std::string("'") + OCPAUDIT_EXE + "' " + args + " >'" + out.string() + "' 2>'" +
                                err.string() + "'";
        const int raw = std::system(cmd.c_str());
        return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
    }
    [[nodiscard]] static std::string source(const std::string& rel) { return std::string(OCPAUDIT_SOURCE_DIR) + "/" + rel; }

    std::filesystem::path m_dir;
};

} // namespace ocpaudit::test
