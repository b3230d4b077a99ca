// The node sets of pseudospectral producers (core/node_sets.hpp) against their
// definitions, and the recognition of a phase's representation: one set over
// the phase, an hp mesh in the nodes, or none.

#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/node_sets.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ocpaudit {
namespace {

using source = phase_representation::source;

/// NOTE: Newton to a step of 1e-16 on polynomials of degree <= 60, whose
/// values near a root are ~1 times the distance: residuals of 1e-13 at most.
constexpr double root_residual = 1e-13;

phase at_times(const Eigen::VectorXd& t)
{
    phase ph;
    ph.time = t;
    ph.states = Eigen::MatrixXd::Zero(t.size(), 4);
    ph.controls = Eigen::MatrixXd::Zero(t.size(), 1);
    return ph;
}

TEST(node_sets, each_set_is_its_definition)
{
    for (int n : {3, 4, 8, 12, 30}) {
        EXPECT_LT((interval_nodes(mesh_points::lgl, n) - lgl_nodes(n)).cwiseAbs().maxCoeff(), 1e-15);
        // LG: -1, the n - 2 roots of P_(n-2), 1.
        const Eigen::VectorXd lg = interval_nodes(mesh_points::lg, n);
        EXPECT_EQ(lg(0), -1.0);
        EXPECT_EQ(lg(n - 1), 1.0);
        for (int i = 1; i + 1 < n; ++i) EXPECT_LT(std::abs(legendre(n - 2, lg(i))), root_residual) << n << " " << i;
        // LGR: -1 and the roots of P_(m-1) + P_m for m = n - 1 points, closed by 1.
        const Eigen::VectorXd lgr = interval_nodes(mesh_points::lgr, n);
        const int m = n - 1;
        EXPECT_EQ(lgr(0), -1.0);
        EXPECT_EQ(lgr(n - 1), 1.0);
        for (int i = 0; i < m; ++i)
            EXPECT_LT(std::abs(legendre(m - 1, lgr(i)) + legendre(m, lgr(i))), root_residual) << n << " " << i;
        const Eigen::VectorXd cgl = interval_nodes(mesh_points::cgl, n);
        for (int j = 0; j < n; ++j) EXPECT_NEAR(cgl(j), -std::cos(M_PI * j / (n - 1)), 1e-15);
        for (auto set : {lg, lgr, cgl})
            for (int i = 1; i < n; ++i) EXPECT_GT(set(i), set(i - 1)) << "ascending, distinct";
    }
    // The LGR points of m = 3: -1 and (1 -+ sqrt 6) / 5.
    const Eigen::VectorXd r = interval_nodes(mesh_points::lgr, 4);
    EXPECT_NEAR(r(1), (1.0 - std::sqrt(6.0)) / 5.0, 1e-15);
    EXPECT_NEAR(r(2), (1.0 + std::sqrt(6.0)) / 5.0, 1e-15);
}

TEST(node_sets, a_phase_that_is_one_set_is_one_polynomial)
{
    const phase_representation r = represent(at_times(lgl_times(40, 0.0, 3.1)));
    EXPECT_EQ(r.from, source::single_set);
    EXPECT_EQ(r.points, mesh_points::lgl);
    ASSERT_EQ(r.mesh.intervals(), 1u);
    const auto cgl = mesh_times(mesh_points::cgl, 1, 25, 1.0, 2.0);
    EXPECT_EQ(represent(at_times(cgl.time)).points, mesh_points::cgl);
}

TEST(node_sets, an_hp_mesh_is_recognised_in_its_nodes)
{
    // GPOPS-II, Dymos and PSOPT lay a phase out as 10 intervals of 8 points, the
    // shared boundaries listed once: 71 nodes that are no single set.
    for (auto points : {mesh_points::lgl, mesh_points::lgr, mesh_points::lg, mesh_points::cgl}) {
        const meshed_times m = mesh_times(points, 10, 8, 0.0, 4.6);
        ASSERT_EQ(m.time.size(), 71);
        const phase_representation r = represent(at_times(m.time));
        EXPECT_EQ(r.from, source::detected_mesh) << to_string(points);
        EXPECT_EQ(r.points, points);
        EXPECT_EQ(r.mesh.interval_start_nodes, m.mesh.interval_start_nodes) << to_string(points);
    }
    // Intervals of different sizes and lengths (an hp refinement).
    Eigen::VectorXd t(5 + 8 + 6);
    const Eigen::VectorXd a = lgl_times(6, 0.0, 1.0), b = lgl_times(9, 1.0, 1.3), c = lgl_times(6, 1.3, 4.0);
    t << a, b.tail(8), c.tail(5);
    const phase_representation r = represent(at_times(t));
    EXPECT_EQ(r.from, source::detected_mesh);
    EXPECT_EQ(r.mesh.interval_start_nodes, (std::vector<Eigen::Index>{0, 5, 13}));
}

TEST(node_sets, uniform_or_random_nodes_are_no_set)
{
    Eigen::VectorXd uniform = Eigen::VectorXd::LinSpaced(71, 0.0, 4.6);
    EXPECT_EQ(represent(at_times(uniform)).from, source::none);
    // A declared mesh is the file's word, whatever its nodes.
    phase ph = at_times(uniform);
    ph.mesh = phase_mesh{{0, 35}, mesh_points::other};
    const phase_representation d = represent(ph);
    EXPECT_EQ(d.from, source::declared_mesh);
    EXPECT_EQ(d.mesh.intervals(), 2u);
    EXPECT_NE(d.describe().find("declared"), std::string::npos);
}

TEST(node_sets, a_perturbed_node_breaks_the_match)
{
    // node_set_tolerance is 1e-9 on [-1, 1]: a node moved by 1e-7 of the phase is no LGL set.
    Eigen::VectorXd t = lgl_times(20, 0.0, 1.0);
    EXPECT_TRUE(is_node_set(t, 0, 19, mesh_points::lgl));
    t(7) += 1e-7;
    EXPECT_FALSE(is_node_set(t, 0, 19, mesh_points::lgl));
}

} // namespace
} // namespace ocpaudit
