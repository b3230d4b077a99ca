// The derivative of the sail2d-polar steering law (core/sail2d_polar.hpp), for the
// optimizer's registry (control_jacobians.hpp). du*/dx = 0 (the law sees only
// lambda_u and lambda_v); du*/dlambda by implicit differentiation of dH/dalpha = 0
// written without the cos(alpha) factor (smooth through edge-on, where the law passes
// from -pi/2 to pi/2 continuously modulo pi). False where lambda_u = lambda_v = 0 (the
// law is undefined there).

#include "ocpaudit/core/model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

namespace ocpaudit::optimizer {

bool sail2d_polar_control_jacobian(const model& m, std::span<const double> x, std::span<const double> lambda,
                                   std::span<double> du_dx, std::span<double> du_dlambda)
{
    const double lu = lambda[2], lv = lambda[3];
    std::array<double, 1> u{};
    m.optimal_control(x, lambda, u);
    // NOTE: dH/dalpha = (beta mu / r^2) (-cos(alpha)) F with
    // F = 2 lv sin^2 + 3 lu sin cos - lv cos^2, so the law is F(alpha*, lambda) = 0 also
    // at edge-on (cos = 0), where dH/dalpha's own alpha derivative vanishes with lv.
    // Implicitly, dalpha*/dlambda = -dF/dlambda / dF/dalpha, with
    // dF/dalpha = 3 (lu cos 2 alpha + lv sin 2 alpha): at edge-on -3 lu, so there
    // dalpha*/dlv = 2 / (3 lu) (the law's slope through the wrap).
    const double c = std::cos(u[0]), s = std::sin(u[0]);
    const double f_alpha = 3.0 * (lu * (c * c - s * s) + lv * 2.0 * s * c);
    if (f_alpha == 0.0 || (lu == 0.0 && lv == 0.0)) return false;
    std::fill(du_dx.begin(), du_dx.begin() + 4, 0.0);
    du_dlambda[0] = 0.0;
    du_dlambda[1] = 0.0;
    du_dlambda[2] = -3.0 * s * c / f_alpha;
    du_dlambda[3] = -(2.0 * s * s - c * c) / f_alpha;
    return true;
}

} // namespace ocpaudit::optimizer
