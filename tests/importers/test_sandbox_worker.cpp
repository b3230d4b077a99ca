// The kept reader process of a batch: one child serves many requests, and no
// request's result depends on what the child did before (sandbox_worker.hpp).

#include "sandbox_worker.hpp"
#include "solution_codec.hpp"
#include "test_files.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/importers/solution_writer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace ocpaudit::detail {
namespace {

using ::testing::HasSubstr;
using kind = child_result::kind;

sandbox_limits short_limits()
{
    sandbox_limits limits;
    limits.timeout_seconds = 1.0;
    limits.memory_bytes = std::size_t{1} << 30;
    return limits;
}

double cpu_seconds()
{
    rusage r{};
    getrusage(RUSAGE_SELF, &r);
    return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec)
           + 1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

// NOTE: a state that lives in the child between requests, as a library's does.
bool poisoned = false;

std::string serve(const std::string& request)
{
    if (request == "crash") std::raise(SIGSEGV);
    if (request == "input error") throw input_error("f.h5: /x: found a, expected b");
    if (request == "hang") for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    if (request == "poison") {
        poisoned = true; // answers cleanly, yet the next request in this child crashes
        return "poisoned";
    }
    if (poisoned) std::raise(SIGSEGV);
    if (request == "pid") return std::to_string(::getpid());
    if (request == "busy") {
        // NOTE: 0.3 s of CPU, so that the CPU this child has used grows.
        const double start = cpu_seconds();
        volatile double x = 0.0;
        while (cpu_seconds() - start < 0.3) x = x + 1.0;
        return "done";
    }
    if (request == "rlimit") {
        rlimit r{};
        getrlimit(RLIMIT_CPU, &r);
        return std::to_string(r.rlim_cur) + " " + std::to_string(r.rlim_max) + " " + std::to_string(cpu_seconds());
    }
    if (request == "big") return std::string(std::size_t{1} << 20, 'x');
    return "echo " + request;
}

TEST(sandbox_worker, one_child_answers_many_requests)
{
    sandbox_worker worker(serve, short_limits());
    std::string pid;
    for (int i = 0; i < 20; ++i) {
        const auto r = worker.run(std::to_string(i));
        ASSERT_EQ(r.status, kind::ok) << r.payload;
        EXPECT_EQ(r.payload, "echo " + std::to_string(i));
    }
    const auto p1 = worker.run("pid"), p2 = worker.run("pid");
    EXPECT_EQ(p1.payload, p2.payload);
    EXPECT_NE(p1.payload, std::to_string(::getpid())); // a child, not this process
    EXPECT_EQ(worker.children_started(), 1U);
}

TEST(sandbox_worker, an_input_error_is_answered_and_the_child_replaced)
{
    sandbox_worker worker(serve, short_limits());
    ASSERT_EQ(worker.run("a").status, kind::ok);
    const auto r = worker.run("input error");
    EXPECT_EQ(r.status, kind::input_error);
    EXPECT_EQ(r.payload, "f.h5: /x: found a, expected b");
    // NOTE: a used child's error is run again in a fresh one: two children so
    // far, and a third for the next request.
    EXPECT_EQ(worker.children_started(), 2U);
    EXPECT_EQ(worker.run("b").payload, "echo b");
    EXPECT_EQ(worker.children_started(), 3U);
}

TEST(sandbox_worker, a_crash_is_the_requests_own_after_a_fresh_child_crashes_too)
{
    sandbox_worker worker(serve, short_limits());
    ASSERT_EQ(worker.run("a").status, kind::ok);
    const auto r = worker.run("crash");
    EXPECT_EQ(r.status, kind::failure);
    EXPECT_EQ(r.payload, "crashed: signal 11 (SIGSEGV)");
    EXPECT_EQ(worker.run("b").payload, "echo b");
}

TEST(sandbox_worker, a_fresh_childs_failure_is_not_run_twice)
{
    sandbox_worker worker(serve, short_limits());
    const auto r = worker.run("crash");
    EXPECT_EQ(r.payload, "crashed: signal 11 (SIGSEGV)");
    EXPECT_EQ(worker.children_started(), 1U);
}

TEST(sandbox_worker, a_request_that_follows_damage_left_by_a_clean_answer_gets_its_own_result)
{
    sandbox_worker worker(serve, short_limits());
    ASSERT_EQ(worker.run("poison").payload, "poisoned");
    const auto r = worker.run("good");
    ASSERT_EQ(r.status, kind::ok) << r.payload;
    EXPECT_EQ(r.payload, "echo good");
}

TEST(sandbox_worker, a_hang_times_out_and_the_next_request_is_served)
{
    sandbox_worker worker(serve, short_limits());
    const auto r = worker.run("hang");
    EXPECT_EQ(r.status, kind::failure);
    EXPECT_EQ(r.payload, "did not finish within 1 s");
    // NOTE: a fresh child's timeout is final: it is not run again.
    EXPECT_EQ(worker.children_started(), 1U);
    EXPECT_EQ(worker.run("b").payload, "echo b");
    EXPECT_EQ(worker.children_started(), 2U);
}

// The CPU limit of a kept child moves with each request: its soft limit is the
// timeout (and a margin) above the CPU the child had used when the request
// came, and its hard limit is left as it was, so a long-lived child is never
// killed for the sum of its requests. Read from inside the child, so that the
// test does not depend on how loaded the machine is.
TEST(sandbox_worker, the_cpu_limit_counts_from_each_requests_start)
{
    sandbox_limits limits = short_limits();
    limits.timeout_seconds = 20.0; // NOTE: no request here comes near it
    sandbox_worker worker(serve, limits);
    const auto limit_now = [&] {
        const auto r = worker.run("rlimit");
        EXPECT_EQ(r.status, kind::ok) << r.payload;
        std::istringstream in(r.payload);
        double soft = 0, hard = 0, used = 0;
        in >> soft >> hard >> used;
        return std::array<double, 3>{soft, hard, used};
    };
    rlimit parent{};
    getrlimit(RLIMIT_CPU, &parent);
    const auto first = limit_now();
    EXPECT_EQ(first[0], 21.0) << "ceil(20 s) + the 1 s margin, for a fresh child";
    for (int i = 0; i < 5; ++i) ASSERT_EQ(worker.run("busy").status, kind::ok);
    const auto later = limit_now();
    EXPECT_GE(later[2], 1.5) << "the child used the CPU of five busy requests";
    EXPECT_GE(later[0], later[2] + 20.0) << "the soft limit is counted from this request's start";
    EXPECT_LE(later[0], later[2] + 22.0);
    EXPECT_EQ(later[1], static_cast<double>(parent.rlim_max)) << "the hard limit is not lowered";
    EXPECT_EQ(worker.children_started(), 1U);
}

TEST(sandbox_worker, a_result_over_the_limit_is_refused)
{
    sandbox_limits limits = short_limits();
    limits.max_result_bytes = 1000;
    sandbox_worker worker(serve, limits);
    const auto r = worker.run("big");
    EXPECT_EQ(r.status, kind::failure);
    EXPECT_THAT(r.payload, HasSubstr("larger than the limit of 1000 bytes"));
    EXPECT_EQ(worker.run("b").payload, "echo b");
}

TEST(sandbox_worker, a_child_killed_between_requests_is_replaced)
{
    sandbox_worker worker(serve, short_limits());
    const auto pid = std::stoi(worker.run("pid").payload);
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto r = worker.run("b");
    ASSERT_EQ(r.status, kind::ok) << r.payload;
    EXPECT_EQ(r.payload, "echo b");
}

} // namespace
} // namespace ocpaudit::detail

namespace ocpaudit::test {
namespace {

namespace fs = std::filesystem;

/// read_solution's answer for @p path: the encoded solution, or the message.
std::string answer(const std::function<solution()>& read)
{
    try {
        return "ok " + detail::encode_solution(read());
    } catch (const input_error& e) {
        return std::string("input error ") + e.what();
    }
}

TEST(solution_reader_process, reads_as_read_solution_does_good_and_bad_files_interleaved)
{
    const temp_dir dir;
    const std::string good = dir.file("good.h5"), bad = dir.file("bad.h5"), missing = dir.file("missing.h5");
    write_solution(good, two_phase_solution());
    write_solution(bad, two_phase_solution());
    {
        h5_edit e(bad);
        e.put_string("/", "format", "netcdf");
    }
    solution_reader_process reader(read_limits{}, problem_statement{});
    for (const auto& path : {good, bad, good, missing, good, good}) {
        const std::string expected = answer([&] { return read_solution(path); });
        EXPECT_EQ(answer([&] { return reader.read(path); }), expected) << path;
    }
    // NOTE: good, then bad (a used process: the error is read again in a fresh
    // one, which leaves), good in a third; missing is refused before any read.
    EXPECT_EQ(reader.processes_started(), 3U);
}

/// @p answer without HDF5's own reason in parentheses: "... found an unreadable
/// group (HDF5: invalid entry size), expected ..." keeps all but "(HDF5: ...)".
std::string without_hdf5_reason(std::string answer)
{
    const auto open = answer.find(" (HDF5: ");
    const auto close = open == std::string::npos ? open : answer.find(')', open);
    if (close != std::string::npos) answer.erase(open, close + 1 - open);
    return answer;
}

// Every public malformed file, each followed by a good one, through one kept
// reader: each answer is read_solution's, and the good file always reads.
TEST(solution_reader_process, hostile_files_change_no_other_files_result)
{
    // NOTE: on these three HDF5 1.10.8 reads memory it never wrote (the CVE is a
    // heap overread), so its own reason depends on what the reading process's
    // heap held: a child of read_solution, forked from this test's heap as it
    // is now, and a child of the reader's supervisor, forked from it as it was,
    // give "invalid entry size" or "memory allocation failed for on disk image
    // buffer". The kind, the file, the piece and our message must still agree.
    // (-3 differed in about one run of ten, and in every run once the format's
    // signature was read without a std::ifstream, which moved what the heap held.)
    const std::set<std::string> heap_dependent_reason{"cve-2025-6269-1.h5", "cve-2025-6269-2.h5",
                                                      "cve-2025-6269-3.h5"};
    const fs::path hostile = fs::path(OCPAUDIT_SHARED_DIR) / "hostile-hdf5";
    if (!fs::is_directory(hostile)) GTEST_SKIP() << "no hostile files at " << hostile;
    const temp_dir dir;
    const std::string good = dir.file("good.h5");
    write_solution(good, two_phase_solution());
    const std::string good_answer = answer([&] { return read_solution(good); });
    read_limits limits;
    limits.timeout_seconds = 5.0;
    solution_reader_process reader(limits, problem_statement{});
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(hostile)) {
        const auto name = entry.path().filename().string();
        if (!entry.is_regular_file() || name == "README.md" || name == "COPYING") continue;
        const auto path = entry.path().string();
        const std::string kept = answer([&] { return reader.read(path); });
        const std::string fresh = answer([&] { return read_solution(path, limits); });
        if (heap_dependent_reason.count(name) != 0) {
            EXPECT_EQ(without_hdf5_reason(kept), without_hdf5_reason(fresh)) << name;
        } else {
            EXPECT_EQ(kept, fresh) << name;
        }
        EXPECT_EQ(answer([&] { return reader.read(good); }), good_answer) << "after " << name;
        ++files;
    }
    EXPECT_GT(files, 100U);
}

} // namespace
} // namespace ocpaudit::test
