#include "progress_meter.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <vector>

namespace ocpaudit::app {

namespace {

std::chrono::duration<double> default_delay()
{
    if (const char* s = std::getenv("OCPAUDIT_PROGRESS_DELAY")) {
        char* end = nullptr;
        const double v = std::strtod(s, &end);
        if (end != s && v >= 0.0) return std::chrono::duration<double>(v);
    }
    return std::chrono::duration<double>(1.0);
}

std::string duration_text(double seconds)
{
    if (seconds < 60.0) return fmt::format("{:.0f} s", seconds);
    if (seconds < 3600.0) return fmt::format("{:.0f} min {:02.0f} s", std::floor(seconds / 60.0), std::fmod(seconds, 60.0));
    return fmt::format("{:.0f} h {:02.0f} min", std::floor(seconds / 3600.0), std::fmod(seconds, 3600.0) / 60.0);
}

// NOTE: a redraw every 0.2 s: fast enough to look alive, slow enough to cost nothing.
constexpr std::chrono::milliseconds redraw_interval{200};

} // namespace

progress_meter::progress_meter(std::string label, std::size_t total)
    : progress_meter(std::move(label), total, std::cerr, ::isatty(STDERR_FILENO) == 1, default_delay())
{
}

progress_meter::progress_meter(std::string label, std::size_t total, std::ostream& out, bool enabled,
                               std::chrono::duration<double> delay)
    : m_label(std::move(label)), m_total(total), m_out(out), m_enabled(enabled), m_delay(delay),
      m_start(std::chrono::steady_clock::now())
{
    if (m_enabled) m_thread = std::thread([this] { run(); });
}

progress_meter::~progress_meter() { finish(); }

void progress_meter::advance(std::size_t n)
{
    const std::lock_guard lock(m_mutex);
    m_done += n;
}

void progress_meter::finish()
{
    {
        const std::lock_guard lock(m_mutex);
        if (m_stop) return;
        m_stop = true;
    }
    m_wake.notify_all();
    if (m_thread.joinable()) m_thread.join();
    if (m_drawn) m_out << "\r\033[K" << std::flush;
}

std::string progress_meter::line(const std::string& label, std::size_t done, std::size_t total, double elapsed)
{
    std::string text = fmt::format("ocpaudit: {} {}/{}", label, done, total);
    if (done > 0 && elapsed > 0.0) {
        const double rate = static_cast<double>(done) / elapsed;
        text += fmt::format(", {:.3g}/s", rate);
        if (done < total) text += ", ETA " + duration_text(static_cast<double>(total - done) / rate);
    } else {
        text += fmt::format(", {} elapsed", duration_text(elapsed));
    }
    return text;
}

void progress_meter::draw()
{
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    m_out << '\r' << line(m_label, m_done, m_total, elapsed) << "\033[K" << std::flush;
    m_drawn = true;
}

void progress_meter::run()
{
    std::unique_lock lock(m_mutex);
    const auto shown = m_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(m_delay);
    // NOTE: with no delay (the tests' OCPAUDIT_PROGRESS_DELAY=0) it draws at least once, however short the run.
    if (m_wake.wait_until(lock, shown, [this] { return m_stop; }) && m_delay.count() > 0.0) return;
    draw();
    while (!m_wake.wait_for(lock, redraw_interval, [this] { return m_stop; })) draw();
}

void for_each_with_progress(std::size_t count, std::size_t workers, const std::string& label,
                            const std::function<void(std::size_t item, std::size_t worker)>& work)
{
    progress_meter meter(label, count);
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    const auto loop = [&](std::size_t worker) {
        for (std::size_t i = next++; i < count; i = next++) {
            try {
                work(i, worker);
            } catch (...) {
                const std::lock_guard lock(failure_mutex);
                if (!failure) failure = std::current_exception();
            }
            meter.advance();
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t w = 1; w < std::min(workers, count); ++w) pool.emplace_back(loop, w);
    loop(0);
    for (auto& t : pool) t.join();
    meter.finish();
    if (failure) std::rethrow_exception(failure);
}

} // namespace ocpaudit::app
