// The sandbox the reader runs HDF5 in: every way a child can go wrong comes
// back to the parent as a child_result, and the limits are really set.

#include "sandbox.hpp"
#include "solution_codec.hpp"
#include "test_files.hpp"

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/core/validate_solution.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <new>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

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

TEST(sandbox, returns_the_payload_larger_than_a_pipe_buffer)
{
    const std::string big(std::size_t{10} << 20, 'x');
    const auto result = run_sandboxed([&] { return big; }, short_limits());
    EXPECT_EQ(result.status, kind::ok);
    EXPECT_EQ(result.payload, big);
}

TEST(sandbox, passes_an_input_error_back)
{
    const auto result = run_sandboxed([]() -> std::string { throw input_error("f.h5: /x: found a, expected b"); },
                                      short_limits());
    EXPECT_EQ(result.status, kind::input_error);
    EXPECT_EQ(result.payload, "f.h5: /x: found a, expected b");
}

TEST(sandbox, reports_a_segfault_by_its_signal)
{
    const auto result = run_sandboxed([]() -> std::string { std::raise(SIGSEGV); return "survived"; }, short_limits());
    EXPECT_EQ(result.status, kind::failure);
    EXPECT_EQ(result.payload, "crashed: signal 11 (SIGSEGV)");
}

TEST(sandbox, reports_an_abort_by_its_signal)
{
    const auto result = run_sandboxed([]() -> std::string { std::abort(); }, short_limits());
    EXPECT_EQ(result.status, kind::failure);
    EXPECT_EQ(result.payload, "crashed: signal 6 (SIGABRT)");
}

TEST(sandbox, kills_a_child_that_hangs)
{
    auto limits = short_limits();
    limits.timeout_seconds = 0.5;
    const auto result = run_sandboxed(
        []() -> std::string {
            for (;;) ::pause();
        },
        limits);
    EXPECT_EQ(result.status, kind::failure);
    EXPECT_EQ(result.payload, "did not finish within 0.5 s");
}

/// Allocates and touches @p bytes, as a std::vector<char> would, but through
/// malloc: std::bad_alloc when the allocation is refused.
/// NOTE: under AddressSanitizer a throwing operator new never throws: ASan
/// reports "out of memory" and ends the process. malloc returns null under
/// ASAN_OPTIONS=allocator_may_return_null=1 (tools/sanitize.sh), so the limit
/// itself is tested the same way with and without ASan.
char allocate_and_touch(std::size_t bytes)
{
    auto* p = static_cast<char*>(std::malloc(bytes));
    if (p == nullptr) throw std::bad_alloc();
    std::memset(p, 'x', bytes);
    const char last = p[bytes - 1];
    std::free(p);
    return last;
}

TEST(sandbox, reports_an_exhausted_memory_limit)
{
    auto limits = short_limits();
    limits.memory_bytes = std::size_t{512} << 20;
    const auto result = run_sandboxed(
        [] { return std::string(1, allocate_and_touch(std::size_t{4} << 30)); },
        limits);
    EXPECT_EQ(result.status, kind::failure);
    EXPECT_EQ(result.payload, "ran out of memory (limit 512 MiB)");
}

/// This process's address space in bytes (/proc/self/statm, first field in pages).
std::size_t address_space_bytes()
{
    std::ifstream statm("/proc/self/statm");
    std::size_t pages = 0;
    statm >> pages;
    return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

TEST(sandbox, sets_the_resource_limits_in_the_child)
{
    auto limits = short_limits();
    limits.memory_bytes = std::size_t{768} << 20;
    rlimit parent_before{};
    getrlimit(RLIMIT_FSIZE, &parent_before);
    const auto result = run_sandboxed(
        [] {
            const auto current = [](int resource) {
                rlimit r{};
                getrlimit(resource, &r);
                return std::to_string(r.rlim_cur);
            };
            return current(RLIMIT_AS) + " " + std::to_string(address_space_bytes()) + " " + current(RLIMIT_CORE) + " " +
                   current(RLIMIT_FSIZE) + " " + current(RLIMIT_CPU);
        },
        limits);
    ASSERT_EQ(result.status, kind::ok);
    std::istringstream fields(result.payload);
    std::size_t as_limit = 0;
    std::size_t address_space = 0;
    std::string rest;
    fields >> as_limit >> address_space;
    std::getline(fields >> std::ws, rest);
    ASSERT_GT(as_limit, address_space);
    // NOTE: the child mapped a little since the fork (the work's strings, the
    // limit reading itself); 64 MiB bounds that with a wide margin.
    EXPECT_LE(as_limit - address_space, std::size_t{768} << 20) << "RLIMIT_AS: 768 MiB above the address space at fork";
    EXPECT_GE(as_limit - address_space, std::size_t{704} << 20) << "RLIMIT_AS: 768 MiB above the address space at fork";
    EXPECT_EQ(rest, "0 0 2") << "CPU: the 1 s timeout rounded up plus a 1 s margin";
    rlimit parent_after{};
    getrlimit(RLIMIT_FSIZE, &parent_after);
    EXPECT_EQ(parent_after.rlim_cur, parent_before.rlim_cur) << "the parent keeps its own limits";
}

TEST(sandbox, memory_limit_is_the_childs_own_budget_however_large_the_parent)
{
    // NOTE: 3 GiB of address space reserved in the parent (no memory behind it),
    // more than the 512 MiB budget: an absolute RLIMIT_AS would leave the child
    // no room at all (as AddressSanitizer's shadow reservation does); the child
    // still gets its 512 MiB, and no more.
    constexpr std::size_t reserved = std::size_t{3} << 30;
    void* reservation = ::mmap(nullptr, reserved, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    ASSERT_NE(reservation, MAP_FAILED);
    auto limits = short_limits();
    limits.memory_bytes = std::size_t{512} << 20;
    // NOTE: touching 128 MiB takes far below a second on an idle machine; the
    // timeout is generous for a loaded one, the limit being what is tested.
    limits.timeout_seconds = 10.0;
    const auto within = run_sandboxed(
        [] { return std::string(1, allocate_and_touch(std::size_t{128} << 20)); },
        limits);
    const auto beyond = run_sandboxed(
        [] { return std::string(1, allocate_and_touch(std::size_t{1} << 30)); },
        limits);
    ::munmap(reservation, reserved);
    EXPECT_EQ(within.status, kind::ok) << within.payload;
    EXPECT_EQ(within.payload, "x");
    EXPECT_EQ(beyond.status, kind::failure);
    EXPECT_EQ(beyond.payload, "ran out of memory (limit 512 MiB)");
}

TEST(sandbox, child_cannot_write_files)
{
    const test::temp_dir dir;
    const auto path = dir.file("written-by-child");
    const auto result = run_sandboxed(
        [&] {
            std::FILE* f = std::fopen(path.c_str(), "w");
            if (f == nullptr) return std::string("no open");
            std::fputs("data", f);
            std::fflush(f);
            std::fclose(f);
            return std::string("wrote");
        },
        short_limits());
    EXPECT_EQ(result.status, kind::failure);
    EXPECT_EQ(result.payload, "crashed: signal 25 (SIGXFSZ)") << "RLIMIT_FSIZE = 0";
}

TEST(sandbox, reports_a_child_that_exits_without_a_result)
{
    const auto result = run_sandboxed([]() -> std::string { ::_exit(0); }, short_limits());
    EXPECT_EQ(result.status, kind::failure);
    EXPECT_EQ(result.payload, "sent a truncated result (0 of 9 header bytes)");
}

TEST(sandbox, reports_a_child_that_exits_with_a_status)
{
    const auto result = run_sandboxed([]() -> std::string { ::_exit(7); }, short_limits());
    EXPECT_EQ(result.status, kind::failure);
    EXPECT_EQ(result.payload, "exited with status 7 without a complete result");
}

TEST(sandbox, refuses_a_result_beyond_the_limit)
{
    auto limits = short_limits();
    limits.max_result_bytes = 1000;
    const auto result = run_sandboxed([] { return std::string(100'000, 'x'); }, limits);
    EXPECT_EQ(result.status, kind::failure);
    EXPECT_EQ(result.payload, "sent a result larger than the limit of 1000 bytes");
}

TEST(sandbox, runs_from_several_threads_at_once)
{
    std::vector<std::thread> threads;
    std::vector<child_result> results(4);
    for (std::size_t i = 0; i < results.size(); ++i)
        threads.emplace_back([&, i] { results[i] = run_sandboxed([i] { return std::to_string(i); }, short_limits()); });
    for (auto& t : threads) t.join();
    for (std::size_t i = 0; i < results.size(); ++i) {
        EXPECT_EQ(results[i].status, kind::ok);
        EXPECT_EQ(results[i].payload, std::to_string(i));
    }
}

TEST(solution_codec, decodes_what_it_encodes_exactly)
{
    const auto sol = test::two_phase_solution();
    const auto back = decode_solution(encode_solution(sol), read_limits{});
    ASSERT_EQ(back.phases.size(), 2U);
    EXPECT_TRUE(back.phases[0].states == sol.phases[0].states);
    EXPECT_TRUE(*back.phases[0].costates == *sol.phases[0].costates);
    EXPECT_FALSE(back.phases[1].costates.has_value());
    EXPECT_TRUE(*back.knots[0].delta_v == *sol.knots[0].delta_v);
    EXPECT_EQ(back.knots[0].body, "mars");
    EXPECT_EQ(back.parameters, sol.parameters);
}

TEST(solution_codec, carries_raw_data_as_the_reader_read_it)
{
    // NOTE: the child sends what the file holds; shapes that do not fit one
    // another and names unlike the model's are validate_solution's to refuse,
    // in the parent, so the codec must carry them unchanged.
    auto sol = test::two_phase_solution();
    sol.phases[1].states = Eigen::MatrixXd::Constant(3, 5, 0.25);
    sol.phases[1].hamiltonian = Eigen::VectorXd::Zero(7);
    sol.phases[0].names.states = std::vector<std::string>{"a", "b"};
    sol.phases[0].names.control_multipliers = std::vector<std::string>{};
    sol.knots.push_back(knot{});
    sol.knots[1].delta_v = Eigen::VectorXd::Ones(2);
    const auto back = decode_solution(encode_solution(sol), read_limits{});
    EXPECT_TRUE(back.phases[1].states == sol.phases[1].states);
    EXPECT_EQ(back.phases[1].hamiltonian->size(), 7);
    EXPECT_EQ(back.phases[0].names.states, sol.phases[0].names.states);
    EXPECT_EQ(back.phases[0].names.control_multipliers, sol.phases[0].names.control_multipliers);
    EXPECT_FALSE(back.phases[0].names.controls.has_value());
    ASSERT_EQ(back.knots.size(), 2U);
    EXPECT_TRUE(*back.knots[1].delta_v == *sol.knots[1].delta_v);
    sol.phases.clear();
    sol.knots.clear();
    EXPECT_TRUE(decode_solution(encode_solution(sol), read_limits{}).phases.empty());
}

TEST(solution_codec, carries_a_mesh_and_the_parent_refuses_a_bad_one)
{
    // The codec carries the mesh as the reader read it; its rules are
    // validate_solution's, applied in the parent to what it decoded.
    auto sol = test::two_phase_solution();
    sol.phases[0].mesh = phase_mesh{{0, 5, 10}, mesh_points::lgr};
    auto back = decode_solution(encode_solution(sol), read_limits{});
    ASSERT_TRUE(back.phases[0].mesh.has_value());
    EXPECT_EQ(back.phases[0].mesh->interval_start_nodes, sol.phases[0].mesh->interval_start_nodes);
    EXPECT_EQ(back.phases[0].mesh->points, mesh_points::lgr);
    EXPECT_FALSE(back.phases[1].mesh.has_value());
    const auto m = make_model(back.model, back.parameters);
    EXPECT_NO_THROW(validate_phase(back.phases[0], *m, "sol.h5: /phases/0"));

    sol.phases[0].mesh = phase_mesh{{0, 10, 5}, mesh_points::lgl};
    back = decode_solution(encode_solution(sol), read_limits{});
    EXPECT_EQ(back.phases[0].mesh->interval_start_nodes, sol.phases[0].mesh->interval_start_nodes);
    const auto message = test::input_error_message([&] { validate_phase(back.phases[0], *m, "sol.h5: /phases/0"); });
    EXPECT_NE(message.find("/phases/0/mesh/interval_start_nodes[2]: found 5 after 10"), std::string::npos) << message;
}

TEST(solution_codec, refuses_a_malformed_mesh_in_the_reply)
{
    auto sol = test::one_phase_solution();
    sol.phases[0].mesh = phase_mesh{{0, 5}, mesh_points::lgl};
    const auto bytes = encode_solution(sol);
    const auto reply = nlohmann::json::from_cbor(bytes.begin(), bytes.end());
    const auto with = [&](const char* key, const nlohmann::json& value) {
        auto j = reply;
        j["phases"][0]["mesh"][key] = value;
        const auto raw = nlohmann::json::to_cbor(j);
        return std::string(raw.begin(), raw.end());
    };
    EXPECT_THROW((void)decode_solution(with("points", "chebyshev"), read_limits{}), std::invalid_argument);
    EXPECT_THROW((void)decode_solution(with("points", 3), read_limits{}), std::invalid_argument);
    EXPECT_THROW((void)decode_solution(with("interval_start_nodes", {0, 2.5}), read_limits{}), std::invalid_argument);
    EXPECT_THROW((void)decode_solution(with("interval_start_nodes", "0,5"), read_limits{}), std::invalid_argument);
    EXPECT_THROW((void)decode_solution(with("interval_start_nodes", {0, std::uint64_t{1} << 63}), read_limits{}),
                 std::invalid_argument);
    read_limits limits;
    limits.max_nodes = 16;
    EXPECT_THROW((void)decode_solution(with("interval_start_nodes", std::vector<int>(17, 0)), limits),
                 std::invalid_argument);
    auto j = reply;
    j["phases"][0].erase("mesh");
    const auto raw = nlohmann::json::to_cbor(j);
    EXPECT_THROW((void)decode_solution(std::string(raw.begin(), raw.end()), read_limits{}), std::invalid_argument)
        << "every member of a phase must be in the reply";
}

TEST(solution_codec, refuses_every_truncation)
{
    const auto bytes = encode_solution(test::one_phase_solution());
    for (std::size_t n = 0; n < bytes.size(); n += 97)
        EXPECT_THROW((void)decode_solution(bytes.substr(0, n), read_limits{}), std::invalid_argument) << n << " bytes";
}

TEST(solution_codec, refuses_sizes_beyond_the_limits)
{
    const auto bytes = encode_solution(test::one_phase_solution());
    read_limits limits;
    limits.max_nodes = 15;
    EXPECT_THROW((void)decode_solution(bytes, limits), std::invalid_argument);
    limits = {};
    limits.max_components = 3;
    EXPECT_THROW((void)decode_solution(bytes, limits), std::invalid_argument);
}

} // namespace
} // namespace ocpaudit::detail
