// phase_polynomial: a polynomial per interval of a phase's representation.
// Oracles: exactness on the function class each representation must reproduce,
// and Runge's function, which a global polynomial through 71 nodes that are no
// single set cannot follow and the per-interval one does.

#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/node_sets.hpp"
#include "ocpaudit/propagator/interpolant.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ocpaudit {
namespace {

phase_representation of(const Eigen::VectorXd& t)
{
    phase ph;
    ph.time = t;
    ph.states = Eigen::MatrixXd::Zero(t.size(), 1);
    ph.controls = Eigen::MatrixXd::Zero(t.size(), 1);
    return represent(ph);
}

double largest_error(const phase_polynomial& p, double (*f)(double), double t0, double tf)
{
    double worst = 0.0;
    for (int i = 0; i <= 2000; ++i) {
        const double t = t0 + (tf - t0) * i / 2000.0;
        double v = 0.0;
        p.evaluate(t, {&v, 1});
        worst = std::max(worst, std::abs(v - f(t)));
    }
    return worst;
}

Eigen::MatrixXd sampled(const Eigen::VectorXd& t, double (*f)(double))
{
    Eigen::MatrixXd v(t.size(), 1);
    for (Eigen::Index i = 0; i < t.size(); ++i) v(i, 0) = f(t(i));
    return v;
}

double runge(double t) { return 1.0 / (1.0 + 25.0 * t * t); }
/// Zero before 0.2, then a cubic: a polynomial on each interval of a mesh with a boundary at 0.2.
double kink(double t) { return t < 0.2 ? 0.0 : std::pow(t - 0.2, 3); }

TEST(phase_polynomial, one_polynomial_per_interval_is_exact_for_a_piecewise_polynomial)
{
    // 5 LGL intervals of 6 nodes on [-1, 1]: boundaries at -1, -0.6, -0.2, 0.2, 0.6, 1.
    const meshed_times m = mesh_times(mesh_points::lgl, 5, 6, -1.0, 1.0);
    const phase_polynomial p(m.time, sampled(m.time, kink), of(m.time));
    EXPECT_EQ(p.pieces(), 5u);
    EXPECT_LT(largest_error(p, kink, -1.0, 1.0), 1e-14) << "degree 3 on intervals of 6 nodes, to rounding";
    // One polynomial through the same 26 nodes is no such thing.
    const phase_representation global{phase_representation::source::single_set, mesh_points::other,
                                      phase_mesh{{0}, mesh_points::other}};
    EXPECT_GT(largest_error(phase_polynomial(m.time, sampled(m.time, kink), global), kink, -1.0, 1.0), 1e-5);
}

TEST(phase_polynomial, runge_function_on_an_hp_mesh)
{
    // 10 intervals of 8 LGL nodes (71 nodes): per interval the error of a degree-7
    // fit of 1 / (1 + 25 t^2) over a 0.2-wide interval, about 1e-5 at most; one
    // polynomial through all 71 (nearly equispaced at the interval scale) diverges.
    const meshed_times m = mesh_times(mesh_points::lgl, 10, 8, -1.0, 1.0);
    const Eigen::MatrixXd v = sampled(m.time, runge);
    const double hp = largest_error(phase_polynomial(m.time, v, of(m.time)), runge, -1.0, 1.0);
    const phase_representation global{phase_representation::source::single_set, mesh_points::other,
                                      phase_mesh{{0}, mesh_points::other}};
    const double one = largest_error(phase_polynomial(m.time, v, global), runge, -1.0, 1.0);
    std::printf("[runge] hp 10x8: %.3e, one polynomial through the 71 nodes: %.3e\n", hp, one);
    EXPECT_LT(hp, 1e-4);
    EXPECT_GT(one, 1e3 * hp);
}

TEST(phase_polynomial, nodes_that_are_no_set_get_local_cubics)
{
    // Uniform nodes: a cubic through the four nearest nodes on each node interval,
    // exact for cubics, and no Runge divergence.
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(41, -1.0, 1.0);
    EXPECT_EQ(of(t).from, phase_representation::source::none);
    const auto cubic = [](double x) { return 2.0 * x * x * x - x + 0.5; };
    Eigen::MatrixXd v(t.size(), 1);
    for (Eigen::Index i = 0; i < t.size(); ++i) v(i, 0) = cubic(t(i));
    const phase_polynomial p(t, v, of(t));
    double worst = 0.0;
    for (int i = 0; i <= 1000; ++i) {
        const double x = -1.0 + 2.0 * i / 1000.0;
        double y = 0.0;
        p.evaluate(x, {&y, 1});
        worst = std::max(worst, std::abs(y - cubic(x)));
    }
    EXPECT_LT(worst, 1e-13);
    // Runge's function: O(h^4) with h = 0.05 (measured 1.5e-3, where its fourth
    // derivative peaks at t = 0), against 1e3 and more for one polynomial.
    const double local = largest_error(phase_polynomial(t, sampled(t, runge), of(t)), runge, -1.0, 1.0);
    const phase_representation global{phase_representation::source::single_set, mesh_points::other,
                                      phase_mesh{{0}, mesh_points::other}};
    EXPECT_LT(local, 1e-2);
    EXPECT_GT(largest_error(phase_polynomial(t, sampled(t, runge), global), runge, -1.0, 1.0), 1e3 * local);
}

TEST(phase_polynomial, exact_at_every_node_and_at_the_shared_boundaries)
{
    const meshed_times m = mesh_times(mesh_points::lgr, 4, 7, 0.0, 2.0);
    const Eigen::MatrixXd v = sampled(m.time, runge);
    const phase_polynomial p(m.time, v, of(m.time));
    for (Eigen::Index i = 0; i < m.time.size(); ++i) {
        double y = 0.0;
        p.evaluate(m.time(i), {&y, 1});
        EXPECT_EQ(y, v(i, 0)) << "node " << i;
    }
}

} // namespace
} // namespace ocpaudit
