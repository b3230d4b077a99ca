#include "ocpaudit/optimizer/control_jacobians.hpp"

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/core/sail2d_rate.hpp"

#include <string>
#include <utility>
#include <vector>

namespace ocpaudit::optimizer {

// One declaration per model's file (src/<model>_control_jacobian.cpp).
bool sail2d_polar_control_jacobian(const model& m, std::span<const double> x, std::span<const double> lambda,
                                   std::span<double> du_dx, std::span<double> du_dlambda);
bool sail2d_rate_control_jacobian(const model& m, std::span<const double> x, std::span<const double> lambda,
                                  std::span<double> du_dx, std::span<double> du_dlambda);

namespace {

// NOTE: one row per model with an analytic derivative of its steering law.
const std::vector<std::pair<std::string, control_jacobian>>& registry()
{
    static const std::vector<std::pair<std::string, control_jacobian>> rows{
        {sail2d_polar::model_id, &sail2d_polar_control_jacobian},
        {sail2d_rate::model_id, &sail2d_rate_control_jacobian},
    };
    return rows;
}

} // namespace

control_jacobian find_control_jacobian(std::string_view model_id)
{
    for (const auto& [id, jacobian] : registry())
        if (id == model_id) return jacobian;
    return nullptr;
}

bool optimal_control_jacobian(const model& m, std::span<const double> x, std::span<const double> lambda,
                              std::span<double> du_dx, std::span<double> du_dlambda)
{
    const auto jacobian = find_control_jacobian(m.id());
    return jacobian != nullptr && jacobian(m, x, lambda, du_dx, du_dlambda);
}

} // namespace ocpaudit::optimizer
