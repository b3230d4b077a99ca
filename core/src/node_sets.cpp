#include "ocpaudit/core/node_sets.hpp"

#include "ocpaudit/core/lgl.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <limits>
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
    // NOTE: the sets are fixed numbers (Newton, O(n^2) each): each thread keeps
    // the ones it has made, for callers that build many meshes (mesh_times).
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

namespace {

/// NOTE: each node is checked against the set's defining polynomial by one
/// Newton step (its distance to the nearest root, to first order), O(n) per node;
/// computing the sets instead (every root by Newton, O(n^2) per set) took 22 ms
/// for a first detection at 71 nodes and 6.8 s for a 5000-node phase.
/// The Newton step f/f' at x of the polynomial whose roots are the interior
/// nodes of @p points with n listed nodes.
double newton_step(mesh_points points, int n, double x)
{
    switch (points) {
    case mesh_points::lgl: { // roots of P'_(n-1)
        const int k = n - 1;
        const double p = legendre(k, x), pm = legendre(k - 1, x);
        const double dp = k * (x * p - pm) / (x * x - 1.0);
        const double ddp = (2.0 * x * dp - k * (k + 1.0) * p) / (1.0 - x * x);
        return dp / ddp;
    }
    case mesh_points::lg: { // roots of P_(n-2)
        const auto [f, df] = legendre_and_derivative(n - 2, x);
        return f / df;
    }
    case mesh_points::lgr: { // roots of P_(m-1) + P_m, m = n - 1
        const auto [f, df] = legendre_and_derivative(n - 1, x);
        const auto [g, dg] = legendre_and_derivative(n - 2, x);
        return (f + g) / (df + dg);
    }
    case mesh_points::cgl: {
        return 0.0; // compared in closed form
    }
    case mesh_points::other:
        break;
    }
    return std::numeric_limits<double>::infinity();
}

} // namespace

bool is_node_set(const Eigen::VectorXd& times, Eigen::Index first, Eigen::Index last, mesh_points points)
{
    const Eigen::Index n = last - first + 1;
    if (n < 2 || points == mesh_points::other) return false;
    const double t0 = times(first), span = times(last) - times(first);
    const auto tau = [&](Eigen::Index i) { return 2.0 * (times(first + i) - t0) / span - 1.0; };
    // NOTE: every node within the tolerance of a root, the nodes strictly
    // increasing and as many as the roots: one node per root, as long as no two
    // nodes fit one root, which the spacing check rules out.
    for (Eigen::Index i = 1; i + 1 < n; ++i) {
        const double x = tau(i);
        if (!(tau(i) - tau(i - 1) > 2.0 * node_set_tolerance)) return false;
        const double miss = points == mesh_points::cgl
                                ? x + std::cos(M_PI * static_cast<double>(i) / static_cast<double>(n - 1))
                                : newton_step(points, static_cast<int>(n), x);
        if (!(std::abs(miss) <= node_set_tolerance)) return false;
    }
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

namespace {

phase_representation recognise(const phase& ph);

/// A 64-bit FNV-1a hash of the phase's times and declared mesh.
std::uint64_t fingerprint(const phase& ph)
{
    std::uint64_t h = 1469598103934665603ull;
    const auto mix = [&](const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
    };
    const Eigen::Index n = ph.time.size();
    mix(&n, sizeof n);
    mix(ph.time.data(), static_cast<std::size_t>(n) * sizeof(double));
    if (ph.mesh) {
        const int points = static_cast<int>(ph.mesh->points);
        mix(&points, sizeof points);
        mix(ph.mesh->interval_start_nodes.data(), ph.mesh->interval_start_nodes.size() * sizeof(Eigen::Index));
    }
    return h;
}

} // namespace

phase_representation represent(const phase& ph)
{
    // NOTE: an audit asks for a phase's representation once per interpolant it
    // builds; each thread keeps the last ones by a fingerprint of the times and
    // the mesh (a hash: O(N), against the O(N^2) of recognising a large phase).
    constexpr std::size_t kept = 32;
    thread_local std::map<std::uint64_t, phase_representation> known;
    const std::uint64_t key = fingerprint(ph);
    if (const auto it = known.find(key); it != known.end()) return it->second;
    if (known.size() >= kept) known.clear();
    return known.emplace(key, recognise(ph)).first->second;
}

namespace {

phase_representation recognise(const phase& ph)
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

} // namespace

} // namespace ocpaudit
