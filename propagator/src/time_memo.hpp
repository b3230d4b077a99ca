#pragma once
// Internal: the values of a function of time alone at its last few times, so a
// propagation that asks again at a time it asked before (the stages of one
// Runge-Kutta step share times: rkf78's 13 stages fall on 10 distinct times,
// the first of a step on the last of the one before) reads them back instead of
// evaluating again. Recalled values are the stored ones, bit for bit.
//
// NOTE: a time_memo is written by const evaluations of the object that owns it
// (a mutable member), so that object must not be evaluated from two threads at
// once (interpolant.hpp states it for the control interpolants).

#include "control_interpolants.hpp"

#include <array>
#include <cstddef>
#include <limits>
#include <span>

namespace ocpaudit::detail {

class time_memo {
public:
    /// Entries kept. NOTE: rkf78's repeated stage times lie up to 11
    /// evaluations apart within a step (c = 0 at stages 1 and 12); 16 covers
    /// them with the step before's last.
    static constexpr std::size_t capacity = 16;

    /// @pre width <= max_stack_components (the values stored per time)
    explicit time_memo(std::size_t width) : m_width(width) { m_times.fill(std::numeric_limits<double>::quiet_NaN()); }

    /// Writes the values stored for time @p t into @p out and returns true, or
    /// returns false. NaN is never stored, so a NaN time is always evaluated.
    bool recall(double t, std::span<double> out) const
    {
        for (std::size_t i = 0; i < capacity; ++i) {
            if (m_times[i] != t) continue;
            for (std::size_t k = 0; k < m_width; ++k) out[k] = m_values[i][k];
            return true;
        }
        return false;
    }
    /// Keeps @p values (width entries) for time @p t, over the oldest entry.
    void store(double t, std::span<const double> values)
    {
        m_times[m_next] = t;
        for (std::size_t k = 0; k < m_width; ++k) m_values[m_next][k] = values[k];
        m_next = (m_next + 1) % capacity;
    }

private:
    std::size_t m_width;
    std::size_t m_next = 0;
    std::array<double, capacity> m_times;
    // NOTE: not zero-filled: an entry is read only once its time is stored, and
    // the times start as NaN, which matches no time.
    std::array<std::array<double, max_stack_components>, capacity> m_values;
};

} // namespace ocpaudit::detail
