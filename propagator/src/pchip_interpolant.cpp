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

} // namespace

std::unique_ptr<control_interpolant> make_pchip_interpolant(const phase& ph)
{
    const std::vector<double> times(ph.time.data(), ph.time.data() + ph.time.size());
    std::vector<pchip_type> components;
    components.reserve(static_cast<std::size_t>(ph.controls.cols()));
    for (Eigen::Index k = 0; k < ph.controls.cols(); ++k) {
        std::vector<double> x = times;
        std::vector<double> y(static_cast<std::size_t>(ph.controls.rows()));
        for (Eigen::Index i = 0; i < ph.controls.rows(); ++i) y[static_cast<std::size_t>(i)] = ph.controls(i, k);
        components.emplace_back(std::move(x), std::move(y));
    }
    return std::make_unique<per_component_interpolant<pchip_type>>(interpolant_kind::pchip, ph, std::move(components));
}

} // namespace ocpaudit::detail
