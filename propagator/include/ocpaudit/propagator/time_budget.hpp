#pragma once
/// @file
/// An audit's wall-clock budget. While a time_budget_scope lives on a thread,
/// every integration on that thread stops once its deadline has passed (odeint
/// looks every 1024 steps and at every output time; SUNDIALS at every output
/// time, where its per-interval step cap bounds the overshoot), failing with
/// time_budget_message. Whoever made the scope then reports the audit as
/// inconclusive (audit/src/audit.cpp): a propagation cut short proves nothing.

#include <chrono>
#include <string>

namespace ocpaudit {

class time_budget_scope {
public:
    /// @p seconds > 0; 0 or less: no budget (nothing stops).
    explicit time_budget_scope(double seconds);
    time_budget_scope(const time_budget_scope&) = delete;
    time_budget_scope& operator=(const time_budget_scope&) = delete;
    ~time_budget_scope(); ///< the thread's previous scope, if any, is in force again

    /// Whether an integration on this thread was stopped by this budget.
    [[nodiscard]] bool ran_out() const;
    [[nodiscard]] double seconds() const { return m_seconds; }

private:
    double m_seconds;
    std::chrono::steady_clock::time_point m_deadline;
    bool m_ran_out = false;
    time_budget_scope* m_previous = nullptr;

    friend bool time_budget_ran_out();
};

/// For the integrators: whether the innermost budget of this thread has passed
/// its deadline (and, if so, records that it stopped something). No scope: false.
[[nodiscard]] bool time_budget_ran_out();

/// What a stopped integration says, e.g. "stopped: the audit's time budget of 300 s ran out".
[[nodiscard]] std::string time_budget_message();

} // namespace ocpaudit
