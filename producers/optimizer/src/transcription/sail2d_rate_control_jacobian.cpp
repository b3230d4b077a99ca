// The derivative of the sail2d-rate steering law (core/sail2d_rate.hpp), for the
// optimizer's registry (control_jacobians.hpp). The law is bang-bang,
// alpha_dot* = -alpha_dot_max sign(lambda_alpha): piecewise constant in (x, lambda), so
// du*/dx = du*/dlambda = 0 wherever it is differentiable, i.e. off the switching surface
// lambda_alpha = 0. False on it (|lambda_alpha| within the model's singular-arc
// tolerance): there the law jumps between the bounds, and on a singular arc it returns
// a placeholder (0) rather than the singular control, which the minimum principle does
// not give pointwise, so no derivative of it exists to be had.
//
// NOTE: what this is for, and what not. The registry serves steering-line segments (a
// primer bracket's controls on the law of a costate line, pseudospectral.hpp); on a bang
// arc such a line holds the control on its bound, which the zero derivative states
// exactly. The costate closure (costate_closure.hpp) does not use it: it is
// model-generic, and a control on its bound (a bang node) drops that node's
// stationarity row dH/du = lambda_alpha = 0 as for any active bound, while an interior
// node (a singular arc) keeps it, which is the singular arc's own condition.

#include "ocpaudit/core/model.hpp"
#include "ocpaudit/core/sail2d_rate.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace ocpaudit::optimizer {

bool sail2d_rate_control_jacobian(const model& /*m*/, std::span<const double> /*x*/, std::span<const double> lambda,
                                  std::span<double> du_dx, std::span<double> du_dlambda)
{
    double scale = 0.0;
    for (std::size_t i = 0; i < 5; ++i) scale = std::max(scale, std::abs(lambda[i]));
    if (std::abs(lambda[4]) <= sail2d_rate::singular_arc_tolerance * scale) return false;
    std::fill(du_dx.begin(), du_dx.begin() + 5, 0.0);
    std::fill(du_dlambda.begin(), du_dlambda.begin() + 5, 0.0);
    return true;
}

} // namespace ocpaudit::optimizer
