#pragma once
// Pieces shared by the integrator families: the counting rhs wrapper, the
// NaN-filled result and the limits every family applies the same way.

#include "ocpaudit/propagator/integrator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>

namespace ocpaudit::detail {

// NOTE: a guard against runaway integrations (a singular rhs, a step size
// collapsing towards a blow-up). A Kepler period at rel_tol 1e-13 takes a few
// thousand steps in the lowest-order family (dopri5), so 1e5 accepted steps
// between two output times is far beyond any healthy re-propagation.
constexpr long max_steps_per_interval = 100'000;

// NOTE: first trial step as a fraction of the first output interval; the
// controllers shrink it on the first rejected step and grow it after the first
// accepted one, so it only needs to be sane. Given to the families whose own
// first-step estimate is not sane on these problems: ARKODE's estimator gives
// 5.5e-14 on the 40-node flyby (first interval 6.7e-3), and 16 of its 105 steps
// went into growing out of it.
constexpr double initial_step_fraction = 1e-3;

/// The first trial step: initial_step_fraction of the first output interval,
/// at most settings.max_step (when set).
/// @pre times.size() >= 2
[[nodiscard]] inline double first_step(const integrator_settings& s, std::span<const double> times)
{
    double dt = initial_step_fraction * (times[1] - times[0]);
    if (s.max_step > 0.0) dt = std::min(dt, s.max_step);
    return dt;
}

/// Counts every evaluation of the user's rhs (the integrators' own counters
/// miss difference-quotient Jacobian evaluations or count stages differently).
class counting_rhs {
public:
    explicit counting_rhs(const rhs_function& rhs) : m_rhs(&rhs) {}
    void operator()(double t, std::span<const double> y, std::span<double> dydt)
    {
        ++m_calls;
        (*m_rhs)(t, y, dydt);
    }
    [[nodiscard]] long calls() const { return m_calls; }

private:
    const rhs_function* m_rhs;
    long m_calls = 0;
};

[[nodiscard]] inline bool all_finite(std::span<const double> y)
{
    for (const double v : y)
        if (!std::isfinite(v)) return false;
    return true;
}

/// Result with every row NaN and the first row set to y0.
[[nodiscard]] inline integration_result start_result(std::span<const double> y0, std::size_t n_times)
{
    integration_result result;
    result.y = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(n_times), static_cast<Eigen::Index>(y0.size()),
                                         std::numeric_limits<double>::quiet_NaN());
    if (n_times > 0)
        for (std::size_t j = 0; j < y0.size(); ++j) result.y(0, static_cast<Eigen::Index>(j)) = y0[j];
    return result;
}

inline void store_row(integration_result& result, std::size_t row, std::span<const double> y)
{
    for (std::size_t j = 0; j < y.size(); ++j)
        result.y(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(j)) = y[j];
}

/// Marks the result failed; rows from @p first_bad_row on stay (or become) NaN.
inline void fail(integration_result& result, std::size_t first_bad_row, std::string message)
{
    result.success = false;
    result.message = std::move(message);
    for (Eigen::Index i = static_cast<Eigen::Index>(first_bad_row); i < result.y.rows(); ++i)
        result.y.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
}

/// Checks shared by every family before integrating: ascending times, sizes.
/// @return an empty string when the request is well formed.
[[nodiscard]] inline std::string check_request(std::span<const double> y0, std::span<const double> times)
{
    if (times.empty()) return "no output times";
    if (y0.empty()) return "empty initial state";
    for (std::size_t i = 1; i < times.size(); ++i)
        if (!(times[i] > times[i - 1]))
            return fmt::format("output times not strictly ascending at index {} ({:.17g} after {:.17g})", i,
                               times[i], times[i - 1]);
    if (!all_finite(y0)) return "non-finite initial state";
    return {};
}

/// The start every family's integrate() shares: @p result NaN-filled with y0 in
/// its first row, then the request checked. A malformed request fails the result
/// ("<family>: <what is wrong>"); a single output time succeeds at once.
/// @return true when there is an integration to run from times[0].
[[nodiscard]] inline bool begin_integration(integration_result& result, std::span<const double> y0,
                                            std::span<const double> times, const std::string& family)
{
    result = start_result(y0, times.size());
    if (std::string problem = check_request(y0, times); !problem.empty()) {
        fail(result, 0, fmt::format("{}: {}", family, problem));
        return false;
    }
    if (times.size() == 1) {
        result.success = true;
        return false;
    }
    return true;
}

} // namespace ocpaudit::detail
