#include "ocpaudit/core/node_sets.hpp"

#include "ocpaudit/core/lgl.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <utility>
#include <stdexcept>

namespace ocpaudit {

namespace {

/// P_k and P'_k at x (|x| < 1 for the derivative).
std::pair<double, double> legendre_and_derivative(int k, double x)
{
    const double p = legendre(k, x);
    if (k == 0) return {p, 0.0};
    return {p, k * (x * p - legendre(k - 1, x)) / (x * x - 1.0)};
}

/// Newton from @p guess on f = P_a + P_b (b = -1: P_a alone).
double newton_root(int a, int b, double guess)
{
    double x = guess;
    for (int it = 0; it < 100; ++it) {
        auto [f, df] = legendre_and_derivative(a, x);
        if (b >= 0) {
            const auto [g, dg] = legendre_and_derivative(b, x);
            f += g;
            df += dg;
        }
        const double step = f / df;
        x -= step;
        if (std::abs(step) < 1e-16) break;
    }
    return x;
}

/// The m Legendre-Gauss points (roots of P_m), ascending.
Eigen::VectorXd gauss_points(int m)
{
    Eigen::VectorXd x(m);
    for (int i = 0; i < m; ++i) x(i) = newton_root(m, -1, -std::cos(M_PI * (i + 0.75) / (m + 0.5)));
    return x;
}

/// The m Legendre-Gauss-Radau points: -1 and the roots of P_(m-1) + P_m, ascending.
Eigen::VectorXd radau_points(int m)
{
    Eigen::VectorXd x(m);
    x(0) = -1.0;
    for (int i = 1; i < m; ++i) x(i) = newton_root(m - 1, m, -std::cos(2.0 * M_PI * i / (2.0 * m - 1.0)));
    return x;
}

const char* set_name(mesh_points p)
{
    switch (p) {
    case mesh_points::lgl: return "LGL";
    case mesh_points::lgr: return "LGR";
    case mesh_points::lg: return "LG";
    case mesh_points::cgl: return "CGL";
    case mesh_points::other: return "other";
    }
    return "?";
}

constexpr mesh_points known_sets[] = {mesh_points::lgl, mesh_points::lgr, mesh_points::lg, mesh_points::cgl};

/// A mesh of @p points intervals covering every node, or an empty one.
phase_mesh detect(const Eigen::VectorXd& t, mesh_points points)
{
    phase_mesh mesh;
    mesh.points = points;
    const Eigen::Index last = t.size() - 1;
    Eigen::Index s = 0;
    while (s < last) {
        Eigen::Index found = -1;
        for (int n = min_detected_interval_nodes; n <= max_detected_interval_nodes && s + n - 1 <= last; ++n)
            if (is_node_set(t, s, s + n - 1, points)) {
                found = s + n - 1;
                break;
            }
        if (found < 0) return {};
        mesh.interval_start_nodes.push_back(s);
        s = found;
    }
    return mesh;
}

Eigen::VectorXd compute_interval_nodes(mesh_points points, int n);

} // namespace

Eigen::VectorXd interval_nodes(mesh_points points, int n)
{
    if (n < 2) throw std::invalid_argument("interval_nodes: n must be >= 2");
    // NOTE: every recognition computes the sets it compares with (Newton, O(n^2)
    // each), and an audit recognises each phase once per interpolant it builds;
    // the sets are fixed numbers, so each thread keeps the ones it has made.
    thread_local std::map<std::pair<mesh_points, int>, Eigen::VectorXd> made;
    const auto key = std::make_pair(points, n);
    if (const auto it = made.find(key); it != made.end()) return it->second;
    return made.emplace(key, compute_interval_nodes(points, n)).first->second;
}

namespace {

Eigen::VectorXd compute_interval_nodes(mesh_points points, int n)
{
    Eigen::VectorXd x(n);
    switch (points) {
    case mesh_points::lgl:
        return lgl_nodes(n);
    case mesh_points::lgr:
        x.head(n - 1) = radau_points(n - 1);
        x(n - 1) = 1.0;
        return x;
    case mesh_points::lg:
        x(0) = -1.0;
        if (n > 2) x.segment(1, n - 2) = gauss_points(n - 2);
        x(n - 1) = 1.0;
        return x;
    case mesh_points::cgl:
        for (int j = 0; j < n; ++j) x(j) = -std::cos(M_PI * j / (n - 1));
        return x;
    case mesh_points::other:
        break;
    }
    throw std::invalid_argument("interval_nodes: 'other' is no node set");
}

} // namespace

meshed_times mesh_times(mesh_points points, int intervals, int n, double t0, double tf)
{
    if (intervals < 1) throw std::invalid_argument("mesh_times: intervals must be >= 1");
    const Eigen::VectorXd x = interval_nodes(points, n);
    meshed_times out;
    out.mesh.points = points;
    out.time.resize(static_cast<Eigen::Index>(intervals) * (n - 1) + 1);
    const double h = (tf - t0) / intervals;
    for (int j = 0; j < intervals; ++j) {
        const double a = t0 + j * h;
        out.mesh.interval_start_nodes.push_back(static_cast<Eigen::Index>(j) * (n - 1));
        for (int i = 0; i < n; ++i)
            out.time(static_cast<Eigen::Index>(j) * (n - 1) + i) = a + 0.5 * (x(i) + 1.0) * h;
    }
    out.time(out.time.size() - 1) = tf;
    return out;
}

bool is_node_set(const Eigen::VectorXd& times, Eigen::Index first, Eigen::Index last, mesh_points points)
{
    const Eigen::Index n = last - first + 1;
    if (n < 2 || points == mesh_points::other) return false;
    const Eigen::VectorXd set = interval_nodes(points, static_cast<int>(n));
    const double t0 = times(first), span = times(last) - times(first);
    for (Eigen::Index i = 1; i + 1 < n; ++i)
        if (!(std::abs(2.0 * (times(first + i) - t0) / span - 1.0 - set(i)) <= node_set_tolerance)) return false;
    return true;
}

std::string phase_representation::describe() const
{
    switch (from) {
    case source::single_set:
        return fmt::format("one polynomial through the phase's {} nodes", set_name(points));
    case source::declared_mesh:
        return fmt::format("{} intervals of {} nodes (declared mesh), a polynomial per interval", mesh.intervals(),
                           set_name(points));
    case source::detected_mesh:
        return fmt::format("{} intervals of {} nodes (mesh detected in the nodes), a polynomial per interval",
                           mesh.intervals(), set_name(points));
    case source::none:
        return "no known node set and no mesh recognised: no polynomial through all the nodes, local cubics "
               "through the four nearest nodes instead";
    }
    return "?";
}

phase_representation represent(const phase& ph)
{
    phase_representation r;
    const Eigen::Index n = ph.nodes();
    if (ph.mesh) {
        r.from = phase_representation::source::declared_mesh;
        r.points = ph.mesh->points;
        r.mesh = *ph.mesh;
        return r;
    }
    for (auto p : known_sets)
        if (is_node_set(ph.time, 0, n - 1, p)) {
            r.from = phase_representation::source::single_set;
            r.points = p;
            r.mesh.points = p;
            r.mesh.interval_start_nodes = {0};
            return r;
        }
    for (auto p : known_sets) {
        phase_mesh m = detect(ph.time, p);
        if (m.intervals() >= 2) {
            r.from = phase_representation::source::detected_mesh;
            r.points = p;
            r.mesh = std::move(m);
            return r;
        }
    }
    return r;
}

} // namespace ocpaudit
