#include "ocpaudit/propagator/time_budget.hpp"

#include <fmt/format.h>

namespace ocpaudit {

namespace {

thread_local time_budget_scope* innermost = nullptr;

} // namespace

time_budget_scope::time_budget_scope(double seconds)
    : m_seconds(seconds),
      m_deadline(std::chrono::steady_clock::now()
                 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(seconds > 0.0 ? seconds : 0.0))),
      m_previous(innermost)
{
    innermost = this;
}

time_budget_scope::~time_budget_scope()
{
    innermost = m_previous;
}

bool time_budget_scope::ran_out() const
{
    return m_ran_out;
}

bool time_budget_ran_out()
{
    time_budget_scope* b = innermost;
    if (b == nullptr || !(b->m_seconds > 0.0)) return false;
    if (b->m_ran_out) return true;
    if (std::chrono::steady_clock::now() < b->m_deadline) return false;
    b->m_ran_out = true;
    return true;
}

std::string time_budget_message()
{
    const time_budget_scope* b = innermost;
    return b == nullptr ? std::string("stopped: the audit's time budget ran out")
                        : fmt::format("stopped: the audit's time budget of {:g} s ran out", b->seconds());
}

} // namespace ocpaudit
