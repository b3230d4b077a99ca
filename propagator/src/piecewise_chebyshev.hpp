#pragma once
// Internal: a phase_polynomial re-expanded on each node interval [t_i, t_(i+1)]
// in a Chebyshev series, so that an evaluation costs a short recurrence
// (Clenshaw's) instead of the barycentric formula's division per node.
//
// Contract: the same function as the phase_polynomial it is built from, to
// within about twice plateau_tolerance of each component's largest node
// magnitude (tests/propagator/test_piecewise_chebyshev.cpp holds it to 32 ulp
// of the exact polynomial); at a node time the node's values exactly. A series
// is sampled from the polynomial, so past the function's own coefficients come
// the samples' rounding: a series is taken once its tail is below
// plateau_tolerance and it meets the polynomial within that between its sample
// points, then cut while the cut coefficients sum to less. Where no series up to
// degree 32 meets it (node data with no smoothness) and on pieces below
// 24 nodes (short barycentric sums: the series do not pay), the polynomial
// itself answers. Outside [t0, tf] the end intervals extend (the callers clamp
// first). Making one samples the polynomial about 13 times per node interval,
// so it pays where one object is evaluated many times: the steering law's
// costates, made once per audit (interpolant_cache). Measurements:
// propagator/NOTES.md.

#include "ocpaudit/propagator/interpolant.hpp"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace ocpaudit::detail {

class piecewise_chebyshev {
public:
    /// NOTE: a coefficient below this fraction of its component's largest node
    /// magnitude is taken for the samples' rounding, not the function: 16 ulp,
    /// above the plateau the barycentric formula's rounding leaves in them.
    static constexpr double plateau_tolerance = 16.0 * 2.220446049250313e-16;

    /// @p time, @p values: the phase's node times (increasing) and node values (N x m);
    /// @p p: the polynomial through them (phase_polynomial of the same data), kept.
    piecewise_chebyshev(const Eigen::VectorXd& time, const Eigen::MatrixXd& values, phase_polynomial p);

    /// Hot path: no allocation. @pre out.size() == the values' column count.
    void evaluate(double t, std::span<double> out) const;

    /// Coefficients kept on node interval @p i (the truncated degree plus one);
    /// 0 where no series met the tolerance and the polynomial itself answers.
    [[nodiscard]] int terms(Eigen::Index i) const { return m_terms[static_cast<std::size_t>(i)]; }
    /// The polynomial it was built from.
    [[nodiscard]] const phase_polynomial& polynomial() const { return m_polynomial; }

private:
    phase_polynomial m_polynomial;      ///< the function; it answers where no series would
    std::vector<double> m_times;        ///< the node times
    std::vector<double> m_node_values;  ///< N x m, row-major: exact answers at the nodes
    std::vector<double> m_mid;          ///< per interval, (t_i + t_(i+1)) / 2
    std::vector<double> m_inv_half;     ///< per interval, 2 / (t_(i+1) - t_i)
    std::vector<std::size_t> m_offset;  ///< per interval, its first coefficient in m_coefficients
    std::vector<int> m_terms;           ///< per interval, coefficients kept
    std::vector<double> m_coefficients; ///< per interval, terms x m, row-major (a_0 first)
    std::size_t m_width = 0;            ///< m
    /// NOTE: the interval of the last evaluation (a mutable hint, so one object
    /// must not be evaluated from two threads at once, as its owners' memos).
    mutable std::size_t m_last = 0;
    bool m_any_series = false; ///< false: every interval is the polynomial's (no lookup)
};

} // namespace ocpaudit::detail
