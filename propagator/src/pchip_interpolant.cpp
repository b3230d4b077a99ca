#include "control_interpolants.hpp"

#include <cmath>

// NOTE: Boost 1.74's pchip.hpp calls isnan unqualified on a double without
// declaring it; ADL cannot find std::isnan for a fundamental type.
namespace boost::math::interpolators {
using std::isnan;
}
#include <boost/math/interpolators/pchip.hpp>

#include <vector>

namespace ocpaudit::detail {

namespace {

using pchip_type = boost::math::interpolators::pchip<std::vector<double>>;

class pchip_interpolant final : public control_interpolant {
public:
    explicit pchip_interpolant(const phase& ph) : m_t0(ph.t0()), m_tf(ph.tf())
    {
        const std::vector<double> times(ph.time.data(), ph.time.data() + ph.time.size());
        m_components.reserve(static_cast<std::size_t>(ph.controls.cols()));
        for (Eigen::Index k = 0; k < ph.controls.cols(); ++k) {
            std::vector<double> x = times;
            std::vector<double> y(static_cast<std::size_t>(ph.controls.rows()));
            for (Eigen::Index i = 0; i < ph.controls.rows(); ++i) y[static_cast<std::size_t>(i)] = ph.controls(i, k);
            m_components.emplace_back(std::move(x), std::move(y));
        }
    }
    [[nodiscard]] interpolant_kind kind() const override { return interpolant_kind::pchip; }
    void evaluate(double t, std::span<const double> /*x*/, std::span<double> u) const override
    {
        t = clamp_time(t, m_t0, m_tf);
        for (std::size_t k = 0; k < m_components.size(); ++k) u[k] = m_components[k](t);
    }

private:
    std::vector<pchip_type> m_components; ///< one per control component
    double m_t0;
    double m_tf;
};

} // namespace

std::unique_ptr<control_interpolant> make_pchip_interpolant(const phase& ph)
{
    return std::make_unique<pchip_interpolant>(ph);
}

} // namespace ocpaudit::detail
