#include "control_interpolants.hpp"

#include <algorithm>
#include <vector>

namespace ocpaudit::detail {

namespace {

class linear_interpolant final : public control_interpolant {
public:
    explicit linear_interpolant(const phase& ph)
        : m_times(ph.time.data(), ph.time.data() + ph.time.size()), m_values_by_node(ph.controls.transpose()),
          m_nu(ph.controls.cols())
    {
    }
    [[nodiscard]] interpolant_kind kind() const override { return interpolant_kind::linear; }
    void evaluate(double t, std::span<const double> /*x*/, std::span<double> u) const override
    {
        t = clamp_time(t, m_times.front(), m_times.back());
        // Interval [t_i, t_{i+1}) holding t; the last node belongs to the last interval.
        const auto upper = std::upper_bound(m_times.begin(), m_times.end() - 1, t);
        const auto i = static_cast<Eigen::Index>(std::max<std::ptrdiff_t>(upper - m_times.begin() - 1, 0));
        const double t0 = m_times[static_cast<std::size_t>(i)], t1 = m_times[static_cast<std::size_t>(i) + 1];
        const double theta = (t - t0) / (t1 - t0);
        const double* v0 = m_values_by_node.data() + i * m_nu;
        const double* v1 = v0 + m_nu;
        for (Eigen::Index k = 0; k < m_nu; ++k)
            u[static_cast<std::size_t>(k)] = (1.0 - theta) * v0[k] + theta * v1[k];
    }

private:
    std::vector<double> m_times;
    Eigen::MatrixXd m_values_by_node; ///< nu x N
    Eigen::Index m_nu;
};

} // namespace

std::unique_ptr<control_interpolant> make_linear_interpolant(const phase& ph)
{
    return std::make_unique<linear_interpolant>(ph);
}

} // namespace ocpaudit::detail
