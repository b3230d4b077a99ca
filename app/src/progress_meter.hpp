#pragma once
// A progress meter for a terminal: "LABEL: done/total, rate/s, ETA", on stderr,
// redrawn in place ("\r" then erase to the end of the line), from a second after
// it starts (a shorter run prints nothing), a few times a second; silent when
// stderr is not a terminal. Cleared when done.
//
// One call runs a parallel job with it:
//   for_each_with_progress(files.size(), workers, "files audited", [&](std::size_t i, std::size_t worker) { ... });

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <mutex>
#include <string>
#include <thread>

namespace ocpaudit::app {

class progress_meter {
public:
    /// On stderr, shown when it is a terminal. NOTE: the environment variable
    /// OCPAUDIT_PROGRESS_DELAY (seconds, default 1) sets when it first shows; the
    /// tests set it to 0 to see it on a short run.
    progress_meter(std::string label, std::size_t total);
    /// On @p out, shown when @p enabled, first after @p delay.
    progress_meter(std::string label, std::size_t total, std::ostream& out, bool enabled,
                   std::chrono::duration<double> delay);
    progress_meter(const progress_meter&) = delete;
    progress_meter& operator=(const progress_meter&) = delete;
    ~progress_meter();

    /// @p n more items done (thread-safe).
    void advance(std::size_t n = 1);
    /// Stops redrawing and clears the line (also done by the destructor).
    void finish();

    /// Whether it draws at all.
    [[nodiscard]] bool enabled() const { return m_enabled; }

    /// The line for @p done of @p total after @p elapsed seconds, e.g.
    /// "ocpaudit: files audited 3/10, 1.5/s, ETA 5 s" (no rate or ETA before the first item).
    [[nodiscard]] static std::string line(const std::string& label, std::size_t done, std::size_t total, double elapsed);

private:
    void run();
    void draw(); ///< with m_mutex held

    std::string m_label;
    std::size_t m_total = 0;
    std::size_t m_done = 0;
    std::ostream& m_out;
    bool m_enabled = false;
    bool m_stop = false;
    bool m_drawn = false;
    std::chrono::duration<double> m_delay;
    std::chrono::steady_clock::time_point m_start;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::thread m_thread;
};

/// Runs work(0, w) .. work(count - 1, w) on min(@p workers, @p count) threads
/// (this one included), a progress_meter labelled @p label counting them. w is
/// the worker running the item, 0 <= w < workers: what a worker keeps from item
/// to item (a reader process) is indexed by it and touched by that thread only.
/// The first exception a work item throws is rethrown once every thread has stopped.
void for_each_with_progress(std::size_t count, std::size_t workers, const std::string& label,
                            const std::function<void(std::size_t item, std::size_t worker)>& work);

} // namespace ocpaudit::app
