// The supervisor process between a threaded caller and its sandboxed children:
// every child is forked by a process of one thread, and every result is the
// one a sandbox_worker in the caller would have given (sandbox_supervisor.hpp).

#include "sandbox_supervisor.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <fstream>
#include <mutex>
#include <thread>

namespace ocpaudit::detail {
namespace {

using ::testing::HasSubstr;
using kind = child_result::kind;

sandbox_limits limits_of(double timeout_seconds)
{
    sandbox_limits limits;
    limits.timeout_seconds = timeout_seconds;
    limits.memory_bytes = std::size_t{1} << 30;
    return limits;
}

// NOTE: a lock as a library keeps one (an allocator's, HDF5's): held by
// another thread of the caller while a child is needed.
std::mutex library_lock;

std::string serve(const std::string& request)
{
    if (request == "crash") std::raise(SIGSEGV);
    if (request == "input error") throw input_error("f.h5: /x: found a, expected b");
    if (request == "hang") for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    if (request == "pid") return std::to_string(::getpid());
    if (request == "parent") return std::to_string(::getppid());
    if (request == "lock") {
        const std::lock_guard<std::mutex> hold(library_lock);
        return "locked";
    }
    return "echo " + request;
}

/// Holds library_lock on a thread of its own from construction to destruction.
class lock_holder {
public:
    lock_holder()
        : m_thread([this] {
              const std::lock_guard<std::mutex> hold(library_lock);
              std::unique_lock<std::mutex> lock(m_mutex);
              m_held = true;
              m_changed.notify_all();
              m_changed.wait(lock, [this] { return m_release; });
          })
    {
        std::unique_lock<std::mutex> lock(m_mutex);
        m_changed.wait(lock, [this] { return m_held; });
    }
    ~lock_holder()
    {
        {
            const std::lock_guard<std::mutex> lock(m_mutex);
            m_release = true;
        }
        m_changed.notify_all();
        m_thread.join();
    }

private:
    std::mutex m_mutex;
    std::condition_variable m_changed;
    bool m_held = false;
    bool m_release = false;
    std::thread m_thread;
};

bool process_exists(int pid)
{
    return ::kill(pid, 0) == 0 || errno != ESRCH;
}

TEST(sandbox_supervisor, every_child_is_forked_by_the_supervisor_not_by_the_caller)
{
    sandbox_supervisor supervisor(serve, limits_of(5.0));
    supervisor.start_now();
    ASSERT_GT(supervisor.supervisor_pid(), 0);
    EXPECT_NE(supervisor.supervisor_pid(), ::getpid());
    for (const char* request : {"parent", "input error", "parent"}) {
        const auto r = supervisor.run(request);
        if (std::string(request) == "parent") {
            EXPECT_EQ(r.payload, std::to_string(supervisor.supervisor_pid()));
        }
    }
    // NOTE: the input error, in a used child, is read again in a fresh one.
    EXPECT_EQ(supervisor.children_started(), 3U);
}

// The defect this class exists for. A lock another thread holds while a child
// is forked stays held in the child for ever; a child forked by the supervisor
// (forked while the caller had one thread) finds it free.
TEST(sandbox_supervisor, a_lock_held_by_another_thread_when_a_child_is_replaced_is_free_in_the_child)
{
    sandbox_supervisor supervisor(serve, limits_of(2.0));
    supervisor.start_now();
    ASSERT_EQ(supervisor.run("lock").status, kind::ok);
    const lock_holder held;
    // NOTE: the input error replaces the child: the next one is forked now,
    // while library_lock is held here.
    EXPECT_EQ(supervisor.run("input error").status, kind::input_error);
    const auto r = supervisor.run("lock");
    EXPECT_EQ(r.status, kind::ok) << r.payload;
    EXPECT_EQ(r.payload, "locked");
    EXPECT_EQ(supervisor.children_started(), 3U);

    // NOTE: the control: a sandbox_worker forks its child from this process,
    // and that child inherits the held lock, as the batch's replacement readers
    // did before the supervisor.
    sandbox_worker direct(serve, limits_of(0.5));
    const auto stuck = direct.run("lock");
    EXPECT_EQ(stuck.status, kind::failure);
    EXPECT_EQ(stuck.payload, "did not finish within 0.5 s");
}

TEST(sandbox_supervisor, answers_as_a_sandbox_worker_in_the_caller_would)
{
    sandbox_worker direct(serve, limits_of(1.0));
    sandbox_supervisor supervisor(serve, limits_of(1.0));
    for (const char* request : {"a", "input error", "b", "crash", "c", "hang", "d", "e"}) {
        const auto expected = direct.run(request);
        const auto r = supervisor.run(request);
        EXPECT_EQ(r.status, expected.status) << request;
        EXPECT_EQ(r.payload, expected.payload) << request;
        EXPECT_EQ(supervisor.children_started(), direct.children_started()) << request;
    }
}

TEST(sandbox_supervisor, fresh_per_request_gives_each_request_a_child_of_its_own)
{
    sandbox_supervisor supervisor(serve, limits_of(5.0), child_reuse::fresh_per_request);
    const auto a = supervisor.run("pid"), b = supervisor.run("pid"), c = supervisor.run("input error"),
               d = supervisor.run("pid");
    ASSERT_EQ(a.status, kind::ok);
    EXPECT_NE(a.payload, b.payload);
    EXPECT_NE(b.payload, d.payload);
    EXPECT_EQ(c.status, kind::input_error);
    EXPECT_EQ(supervisor.children_started(), 4U);
}

TEST(sandbox_supervisor, a_supervisor_killed_between_requests_is_replaced)
{
    sandbox_supervisor supervisor(serve, limits_of(5.0));
    ASSERT_EQ(supervisor.run("a").status, kind::ok);
    const int first = supervisor.supervisor_pid();
    ASSERT_EQ(::kill(first, SIGKILL), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto r = supervisor.run("b");
    ASSERT_EQ(r.status, kind::ok) << r.payload;
    EXPECT_EQ(r.payload, "echo b");
    EXPECT_NE(supervisor.supervisor_pid(), first);
    EXPECT_EQ(supervisor.children_started(), 2U);
}

TEST(sandbox_supervisor, a_supervisor_killed_during_a_request_fails_that_request_only)
{
    sandbox_supervisor supervisor(serve, limits_of(5.0));
    supervisor.start_now();
    const int pid = supervisor.supervisor_pid();
    int child = 0;
    std::thread killer([pid, &child] {
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        // NOTE: the supervisor's one child (the kernel lists a task's children here).
        std::ifstream(fmt::format("/proc/{}/task/{}/children", pid, pid)) >> child;
        ::kill(pid, SIGKILL);
    });
    const auto start = std::chrono::steady_clock::now();
    const auto r = supervisor.run("hang");
    killer.join();
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(4)); // not the 5 s timeout
    EXPECT_EQ(r.status, kind::failure);
    EXPECT_THAT(r.payload, HasSubstr("its supervisor process ended before answering"));
    // NOTE: the hanging child (asleep: no CPU limit would end it) dies with its supervisor.
    ASSERT_GT(child, 0);
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (process_exists(child) && std::chrono::steady_clock::now() < give_up)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_FALSE(process_exists(child));
    EXPECT_EQ(supervisor.run("b").payload, "echo b");
}

TEST(sandbox_supervisor, destruction_ends_the_supervisor_and_its_child)
{
    int supervisor_pid = 0, child_pid = 0;
    {
        sandbox_supervisor supervisor(serve, limits_of(5.0));
        child_pid = std::stoi(supervisor.run("pid").payload);
        supervisor_pid = supervisor.supervisor_pid();
        ASSERT_TRUE(process_exists(child_pid));
    }
    EXPECT_FALSE(process_exists(supervisor_pid));
    // NOTE: the supervisor reaped its child before it exited.
    EXPECT_FALSE(process_exists(child_pid));
}

} // namespace
} // namespace ocpaudit::detail
