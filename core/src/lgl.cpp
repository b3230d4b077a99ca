#include "ocpaudit/core/lgl.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace ocpaudit {

double legendre(int k, double x)
{
    if (k == 0) return 1.0;
    double p0 = 1.0, p1 = x;
    for (int j = 2; j <= k; ++j) {
        const double p2 = ((2.0 * j - 1.0) * x * p1 - (j - 1.0) * p0) / j;
        p0 = p1;
        p1 = p2;
    }
    return p1;
}

Eigen::VectorXd lgl_nodes(int n)
{
    if (n < 2) throw std::invalid_argument("lgl_nodes: n must be >= 2");
    const int order = n - 1; // nodes are -1, 1 and the roots of P'_order
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i) {
        // Newton on (1 - x^2) P'_N(x) via the recurrence, from Chebyshev-Gauss-Lobatto guesses.
        double xi = -std::cos(M_PI * i / order);
        if (i == 0 || i == order) {
            x(i) = xi;
            continue;
        }
        for (int it = 0; it < 100; ++it) {
            const double pn = legendre(order, xi), pm = legendre(order - 1, xi);
            // P'_N = N (x P_N - P_{N-1}) / (x^2 - 1); P''_N from Legendre's equation.
            const double dp = order * (xi * pn - pm) / (xi * xi - 1.0);
            const double ddp = (2.0 * xi * dp - order * (order + 1.0) * pn) / (1.0 - xi * xi);
            const double step = dp / ddp;
            xi -= step;
            if (std::abs(step) < 1e-16) break;
        }
        x(i) = xi;
    }
    return x;
}

Eigen::VectorXd lgl_weights(int n)
{
    const Eigen::VectorXd x = lgl_nodes(n);
    Eigen::VectorXd w(n);
    for (int i = 0; i < n; ++i) {
        const double p = legendre(n - 1, x(i));
        w(i) = 2.0 / (n * (n - 1.0) * p * p);
    }
    return w;
}

Eigen::MatrixXd lgl_differentiation_matrix(int n)
{
    const Eigen::VectorXd x = lgl_nodes(n);
    const int order = n - 1;
    Eigen::MatrixXd d(n, n);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            if (i != j)
                d(i, j) = legendre(order, x(i)) / (legendre(order, x(j)) * (x(i) - x(j)));
            else
                d(i, j) = 0.0;
        }
    }
    d(0, 0) = -order * (order + 1.0) / 4.0;
    d(order, order) = order * (order + 1.0) / 4.0;
    return d;
}

Eigen::VectorXd lgl_times(int n, double t0, double tf)
{
    return (lgl_nodes(n).array() + 1.0) * (0.5 * (tf - t0)) + t0;
}

namespace {

Eigen::VectorXd compute_barycentric_weights(const Eigen::VectorXd& nodes)
{
    const Eigen::Index n = nodes.size();
    const double a = nodes(0), b = nodes(n - 1);
    const double scale = (b > a) ? 2.0 / (b - a) : 1.0;
    // NOTE: the products prod_k (x_j - x_k) over- or underflow beyond ~700 LGL
    // nodes, so they are summed as logarithms and the weights scaled to a
    // largest magnitude of 1: the barycentric formula is unchanged by a common factor.
    Eigen::VectorXd log_w(n);
    Eigen::VectorXi negative = Eigen::VectorXi::Zero(n);
    for (Eigen::Index j = 0; j < n; ++j) {
        double sum = 0.0;
        for (Eigen::Index k = 0; k < n; ++k) {
            if (k == j) continue;
            const double d = (nodes(j) - nodes(k)) * scale;
            sum -= std::log(std::abs(d));
            negative(j) ^= d < 0.0 ? 1 : 0;
        }
        log_w(j) = sum;
    }
    const double top = log_w.maxCoeff();
    Eigen::VectorXd w(n);
    for (Eigen::Index j = 0; j < n; ++j) w(j) = (negative(j) ? -1.0 : 1.0) * std::exp(log_w(j) - top);
    return w;
}

/// NOTE: one audit builds a phase's polynomials a dozen times (states, costates
/// of every propagation's steering law, the checks), each with the same nodes,
/// and the weights cost n^2 logarithms (30 us at 40 nodes, 0.5 s at 5000):
/// the last few node sets of this thread and their weights are kept, and a
/// node set equal to one of them, element for element, gets the same weights.
struct weights_cache {
    static constexpr std::size_t entries = 16;
    struct entry {
        Eigen::VectorXd nodes;
        Eigen::VectorXd weights;
    };
    std::array<entry, entries> kept;
    std::size_t next = 0;

    const Eigen::VectorXd* find(const Eigen::VectorXd& nodes) const
    {
        for (const auto& e : kept)
            if (e.nodes.size() == nodes.size() && e.nodes.size() > 0 && e.nodes == nodes) return &e.weights;
        return nullptr;
    }
    const Eigen::VectorXd& add(const Eigen::VectorXd& nodes, Eigen::VectorXd weights)
    {
        entry& e = kept[next];
        next = (next + 1) % entries;
        e.nodes = nodes;
        e.weights = std::move(weights);
        return e.weights;
    }
};

} // namespace

Eigen::VectorXd barycentric_weights(const Eigen::VectorXd& nodes)
{
    thread_local weights_cache cache;
    if (const Eigen::VectorXd* w = cache.find(nodes)) return *w;
    return cache.add(nodes, compute_barycentric_weights(nodes));
}

} // namespace ocpaudit
