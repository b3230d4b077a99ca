// sail2d_polar::dynamics_jacobian against central finite differences of
// dynamics() (an oracle that does not share the Jacobian's algebra), and the
// default of the model interface (no analytic Jacobian).

#include "ocpaudit/core/sail2d_polar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using ocpaudit::sail2d_polar;

constexpr double half_pi = 1.57079632679489661923;
constexpr int samples = 200;
// NOTE: central differences err by h^2/6 |f'''| (|f'''| <~ 50 for r >= 0.5,
// so ~1e-9 at h = 1e-5) plus rounding eps |f| / h (~1e-11 with |f| <~ 5);
// 1e-8 absolute, relative to max(1, |J_ij|), leaves a factor ~10 of margin.
constexpr double fd_step = 1e-5;
constexpr double fd_tol = 1e-8;

TEST(dynamics_jacobian, matches_central_differences_of_the_dynamics)
{
    std::mt19937_64 rng(20261213);
    std::uniform_real_distribution<double> r(0.5, 2.0), th(0.0, 6.283), vr(-0.3, 0.3), vt(0.5, 1.5),
        alpha(-half_pi, half_pi);
    for (const double beta : {0.0, 0.17}) {
        const sail2d_polar m(beta, 1.0);
        double worst = 0.0;
        for (int n = 0; n < samples; ++n) {
            const std::array<double, 4> x{r(rng), th(rng), vr(rng), vt(rng)};
            const std::array<double, 1> u{alpha(rng)};
            std::array<double, 16> jac{};
            ASSERT_TRUE(m.dynamics_jacobian(x, u, jac));
            for (int j = 0; j < 4; ++j) {
                std::array<double, 4> xp = x, xm = x, fp{}, fm{};
                xp[j] += fd_step;
                xm[j] -= fd_step;
                m.dynamics(xp, u, fp);
                m.dynamics(xm, u, fm);
                for (int i = 0; i < 4; ++i) {
                    const double fd = (fp[i] - fm[i]) / (2.0 * fd_step);
                    const double err = std::abs(jac[i * 4 + j] - fd) / std::max(1.0, std::abs(fd));
                    worst = std::max(worst, err);
                    EXPECT_LT(err, fd_tol) << "beta " << beta << " df" << i << "/dx" << j << " at sample " << n;
                }
            }
        }
        std::printf("[dynamics_jacobian] beta %.2f: worst relative difference %.2e\n", beta, worst);
    }
}

// NOTE: the trace of df/dx is -u/r whatever beta and alpha (the sail terms do
// not depend on the velocity): the divergence that makes det Phi = r0 / r(t)
// along the flow (Abel-Jacobi-Liouville), used by the STM tests.
TEST(dynamics_jacobian, trace_is_minus_radial_velocity_over_radius)
{
    const sail2d_polar m(0.17, 1.0);
    const std::array<double, 4> x{1.3, 0.4, 0.21, 0.8};
    const std::array<double, 1> u{0.3};
    std::array<double, 16> jac{};
    ASSERT_TRUE(m.dynamics_jacobian(x, u, jac));
    EXPECT_DOUBLE_EQ(jac[0] + jac[5] + jac[10] + jac[15], -x[2] / x[0]);
}

} // namespace
