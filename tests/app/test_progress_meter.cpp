// The progress meter (app/src/progress_meter.hpp) on a stream: its line, what it
// draws when enabled (redrawn from column 0, erased to the end, cleared when done)
// and that it draws nothing when disabled (stderr not a terminal) or before its
// delay. The terminal itself: tests/app/test_cli_converge.cpp, through `script`.

#include "progress_meter.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace ocpaudit::app {
namespace {

using namespace std::chrono_literals;

TEST(progress_meter, the_line_counts_rates_and_estimates_the_rest)
{
    EXPECT_EQ(progress_meter::line("files audited", 0, 10, 0.5), "ocpaudit: files audited 0/10, 0 s elapsed");
    // 3 done in 2 s: 1.5 per second, 7 to go: 4.67 s, printed "5 s".
    EXPECT_EQ(progress_meter::line("files audited", 3, 10, 2.0), "ocpaudit: files audited 3/10, 1.5/s, ETA 5 s");
    EXPECT_EQ(progress_meter::line("files audited", 10, 10, 4.0), "ocpaudit: files audited 10/10, 2.5/s");
    EXPECT_EQ(progress_meter::line("x", 1, 1001, 1.0), "ocpaudit: x 1/1001, 1/s, ETA 16 min 40 s");
}

TEST(progress_meter, enabled_it_redraws_in_place_and_clears_the_line)
{
    std::ostringstream out;
    {
        progress_meter meter("items", 4, out, true, 0s);
        meter.advance(2);
        // NOTE: 0.5 s is two redraw intervals (0.2 s): at least one redraw after the advance.
        std::this_thread::sleep_for(500ms);
        meter.advance(2);
    }
    const std::string text = out.str();
    EXPECT_NE(text.find("\rocpaudit: items 2/4"), std::string::npos) << text;
    EXPECT_NE(text.find("\033[K"), std::string::npos);
    EXPECT_EQ(text.substr(text.size() - 4), "\r\033[K") << "cleared at the end";
}

TEST(progress_meter, disabled_or_before_its_delay_it_writes_nothing)
{
    std::ostringstream off, early;
    {
        progress_meter meter("items", 2, off, false, 0s);
        meter.advance(2);
    }
    {
        progress_meter meter("items", 2, early, true, 10s);
        meter.advance(2);
    }
    EXPECT_EQ(off.str(), "");
    EXPECT_EQ(early.str(), "") << "a run shorter than the delay prints nothing";
}

TEST(progress_meter, one_call_runs_every_item_and_rethrows_the_first_failure)
{
    std::atomic<int> sum{0};
    std::array<std::atomic<int>, 4> per_worker{};
    for_each_with_progress(100, 4, "items", [&](std::size_t i, std::size_t worker) {
        sum += static_cast<int>(i);
        ASSERT_LT(worker, 4u);
        ++per_worker[worker];
    });
    EXPECT_EQ(sum.load(), 4950);
    int items = 0;
    for (const auto& n : per_worker) items += n.load();
    EXPECT_EQ(items, 100) << "every item ran on exactly one worker of the four";
    std::atomic<int> ran{0};
    EXPECT_THROW(for_each_with_progress(10, 2, "items",
                                        [&](std::size_t i, std::size_t /*worker*/) {
                                            ++ran;
                                            if (i == 3) throw std::runtime_error("item 3");
                                        }),
                 std::runtime_error);
    EXPECT_EQ(ran.load(), 10) << "the other items still run";
}

} // namespace
} // namespace ocpaudit::app
