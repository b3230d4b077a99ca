#include "control_interpolants.hpp"
#include "piecewise_chebyshev.hpp"
#include "time_memo.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace ocpaudit::detail {

namespace {

/// NOTE: where |d2H/du2| falls below this fraction of its largest node value,
/// H barely depends on the control and the law is undefined: a flyby's
/// transversality gives lambda_u(tf) = lambda_v(tf) = 0, where the law's root
/// is the ratio of two rounding errors. Such a window at either end of the
/// phase is steered by its limit: the costates are held at the window's edge.
constexpr double flat_hamiltonian_fraction = 1e-6;
/// Bisection steps locating a window edge: 2^-60 of the node interval.
constexpr int edge_bisections = 60;

class steering_interpolant final : public control_interpolant {
public:
    steering_interpolant(const phase& ph, const model& m)
        : m_costates(ph.time, *ph.costates, phase_polynomial(ph, *ph.costates)), m_model(&m), m_t0(ph.t0()),
          m_tf(ph.tf()), m_nx(static_cast<std::size_t>(m.nx())), m_nu(static_cast<std::size_t>(m.nu())),
          m_hold_start(m_t0), m_hold_end(m_tf), m_memo(m_nx)
    {
        const phase_polynomial states(ph, ph.states);
        const Eigen::Index n = ph.nodes();
        Eigen::VectorXd c(n);
        for (Eigen::Index i = 0; i < n; ++i) c(i) = curvature_at(states, ph.time(i));
        const double flat = flat_hamiltonian_fraction * c.maxCoeff();
        // Last non-flat node from each end; the window edge lies in the interval beyond it.
        Eigen::Index first = 0, last = n - 1;
        while (first < n && c(first) < flat) ++first;
        while (last >= 0 && c(last) < flat) --last;
        if (first >= n) return; // flat everywhere: nothing to hold on to, the law as it comes
        if (first > 0) m_hold_start = edge(states, ph.time(first - 1), ph.time(first), flat);
        if (last < n - 1) m_hold_end = edge(states, ph.time(last + 1), ph.time(last), flat);
    }
    [[nodiscard]] interpolant_kind kind() const override { return interpolant_kind::steering; }
    void evaluate(double t, std::span<const double> x, std::span<double> u) const override
    {
        std::array<double, max_stack_components> lambda; // the first nx entries are written
        const std::span<double> lambda_view(lambda.data(), m_nx);
        costates_at(t, lambda_view);
        m_model->optimal_control(x, lambda_view, u);
    }
    void dynamics(const model& /*m: m_model*/, double t, std::span<const double> x,
                  std::span<double> dxdt) const override
    {
        std::array<double, max_stack_components> lambda; // the first nx entries are written
        const std::span<double> lambda_view(lambda.data(), m_nx);
        costates_at(t, lambda_view);
        m_model->dynamics_under_law(x, lambda_view, dxdt);
    }

private:
    /// The steering costates at @p t (held outside the flat windows).
    /// NOTE: they depend on t alone and are memoised; the law reads x too, so it runs every time.
    void costates_at(double t, std::span<double> lambda) const
    {
        t = std::clamp(t, m_hold_start, m_hold_end);
        if (!m_memo.recall(t, lambda)) {
            m_costates.evaluate(t, lambda);
            m_memo.store(t, lambda);
        }
    }
    /// |d2H/du2| (Frobenius) of the law's control at time t, states from @p states.
    double curvature_at(const phase_polynomial& states, double t) const
    {
        std::array<double, max_stack_components> x{}, l{}, u{}, h{};
        const std::span<double> xs(x.data(), m_nx), ls(l.data(), m_nx), us(u.data(), m_nu), hs(h.data(), m_nu * m_nu);
        states.evaluate(t, xs);
        m_costates.polynomial().evaluate(t, ls);
        m_model->optimal_control(xs, ls, us);
        m_model->hamiltonian_hessian_u(xs, us, ls, hs);
        double sum = 0.0;
        for (double v : hs) sum += v * v;
        return std::sqrt(sum);
    }
    /// The time between a flat node and a non-flat one where the curvature crosses @p flat.
    double edge(const phase_polynomial& states, double flat_time, double steep_time, double flat) const
    {
        double a = flat_time, b = steep_time;
        for (int i = 0; i < edge_bisections; ++i) {
            const double mid = 0.5 * (a + b);
            // NOTE: mid equal to an end means a and b are adjacent doubles; the
            // step would store mid where it already is (a stays flat and b steep
            // throughout), and so would every step after it.
            if (mid == a || mid == b) break;
            (curvature_at(states, mid) < flat ? a : b) = mid;
        }
        return b;
    }

    /// The costates per interval of the phase's representation, re-expanded per
    /// node interval for the hot path; the window edges use the polynomial itself.
    piecewise_chebyshev m_costates;
    const model* m_model;
    double m_t0;
    double m_tf;
    std::size_t m_nx;
    std::size_t m_nu;
    double m_hold_start; ///< before it, the costates of m_hold_start steer
    double m_hold_end;   ///< after it, those of m_hold_end
    mutable time_memo m_memo; ///< the costates at the last times asked
};

} // namespace

std::unique_ptr<control_interpolant> make_steering_interpolant(const phase& ph, const model& m)
{
    return std::make_unique<steering_interpolant>(ph, m);
}

} // namespace ocpaudit::detail
