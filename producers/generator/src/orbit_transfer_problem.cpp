#include "ocpaudit/generator/orbit_transfer_problem.hpp"

#include "ocpaudit/core/orbit.hpp"

#include <cmath>

namespace ocpaudit::generator {

namespace {

std::vector<orbit_transfer_problem> make_table()
{
    std::vector<orbit_transfer_problem> table;
    table.push_back({
        .id = "earth-mars-rendezvous-3d",
        .description = "3-D Earth-Mars minimum-time rendezvous, beta = 0.17, Table 9 orbits, free departure and "
                       "arrival anomalies",
        .thesis_reference = "Stevens 2002, chapter IV (3-D Earth-Mars rendezvous, tf = 1.01 years)",
        .departure = "earth",
        .arrival = "mars",
        .terminal = terminal_kind::rendezvous,
        .planar_seed = "earth-mars-rendezvous",
        .departure_anomaly_name = "nu_earth",
        .arrival_anomaly_name = "nu_mars",
    });
    table.push_back({
        .id = "mars-earth-rendezvous-3d",
        .description = "3-D Mars-Earth minimum-time rendezvous, beta = 0.17, Table 9 orbits, free departure and "
                       "arrival anomalies (the double rendezvous's inbound leg alone, its oracle)",
        .thesis_reference = "Stevens 2002, chapter IV (the 3-D double rendezvous's inbound leg, 1.39 years there)",
        .departure = "mars",
        .arrival = "earth",
        .terminal = terminal_kind::rendezvous,
        .planar_seed = "mars-earth-rendezvous",
        .departure_anomaly_name = "nu_mars",
        .arrival_anomaly_name = "nu_earth",
    });
    table.push_back({
        .id = "earth-mars-flyby-3d",
        .description = "3-D Earth-Mars minimum-time flyby, beta = 0.17, Table 9 orbits, free departure and "
                       "arrival anomalies, arrival velocity free",
        .thesis_reference = "Stevens 2002, chapter IV (3-D Earth-Mars flyby, tf = 138 days)",
        .departure = "earth",
        .arrival = "mars",
        .terminal = terminal_kind::flyby,
        .planar_seed = "earth-mars-flyby",
        .departure_anomaly_name = "nu_earth",
        .arrival_anomaly_name = "nu_mars",
    });
    return table;
}

double dot(const std::array<double, 6>& a, const double* b, std::size_t n)
{
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) s += a[i] * b[i];
    return s;
}

} // namespace

const std::vector<orbit_transfer_problem>& orbit_transfer_problems()
{
    static const std::vector<orbit_transfer_problem> table = make_table();
    return table;
}

const orbit_transfer_problem* find_orbit_transfer_problem(std::string_view id)
{
    for (const auto& p : orbit_transfer_problems())
        if (p.id == id) return &p;
    return nullptr;
}

body orbit_at_fraction(const body& b, double fraction)
{
    body out = b;
    out.e = b.e * fraction;
    out.inclination = b.inclination * fraction;
    return out;
}

orbit_pair orbits_of(const orbit_transfer_problem& problem, double fraction)
{
    return {orbit_at_fraction(builtin_body_named(problem.departure), fraction),
            orbit_at_fraction(builtin_body_named(problem.arrival), fraction)};
}

std::array<double, 6> spherical_state_on_orbit(const body& b, double nu, double theta_reference)
{
    // NOTE: beta does not enter the geometry; any sail3d-spherical converts.
    const sail3d_spherical geometry(0.0, 1.0);
    const std::array<double, 6> reference{0.0, theta_reference, 0.0, 0.0, 0.0, 0.0};
    std::array<double, 6> x{};
    geometry.from_cartesian(state_at_true_anomaly(b, nu), reference, x);
    return x;
}

std::array<double, 6> orbit_tangent(const body& b, const std::array<double, 6>& x)
{
    // NOTE: sail3d-spherical at beta = 0 is the Kepler problem; its f is the
    // body's d/dt in these coordinates, and dt/dnu = r^2 / h.
    const sail3d_spherical kepler(0.0, 1.0);
    const std::array<double, 2> no_sail{0.0, 0.0};
    std::array<double, 6> dxdt{};
    kepler.dynamics(x, no_sail, dxdt);
    const double dt_dnu = x[0] * x[0] / std::sqrt(b.a * (1.0 - b.e * b.e));
    for (double& v : dxdt) v *= dt_dnu;
    return dxdt;
}

spherical_extremal_state initial_orbit_state(const orbit_pair& orbits, const std::vector<double>& z)
{
    const body& dep = orbits.departure;
    const double nu = z[z_nu_departure];
    const auto x0 = spherical_state_on_orbit(dep, nu, dep.raan + dep.arg_periapsis + nu);
    spherical_extremal_state y{};
    for (std::size_t i = 0; i < 6; ++i) {
        y[i] = x0[i];
        y[i + 6] = z[i];
    }
    return y;
}

orbit_residual_evaluation evaluate_orbit_residual(const orbit_transfer_problem& problem,
                                                  const sail3d_spherical& model, const orbit_pair& orbits,
                                                  const std::vector<double>& z, const integration_settings& settings)
{
    orbit_residual_evaluation e;
    const double tf = z[z_tf];
    if (!(tf > 0.0)) return e;
    const spherical_extremal_state y0 = initial_orbit_state(orbits, z);
    const std::array<double, 2> times{0.0, tf};
    const auto p = propagate_spherical_extremal(model, y0, times, settings);
    if (!p.ok) return e;
    const spherical_extremal_state& y = p.samples.back();
    e.final_state = y;

    std::array<double, 6> x0{};
    std::copy(y0.begin(), y0.begin() + 6, x0.begin());
    const auto departure_tangent = orbit_tangent(orbits.departure, x0);
    const auto xa = spherical_state_on_orbit(orbits.arrival, z[z_nu_arrival], y[1]);
    const auto arrival_tangent = orbit_tangent(orbits.arrival, xa);

    e.residual.resize(orbit_unknowns);
    if (problem.terminal == terminal_kind::rendezvous) {
        for (std::size_t i = 0; i < 6; ++i) e.residual[i] = y[i] - xa[i];
        e.residual[7] = dot(arrival_tangent, y.data() + 6, 6);
    } else {
        for (std::size_t i = 0; i < 3; ++i) {
            e.residual[i] = y[i] - xa[i];
            e.residual[i + 3] = y[i + 9];
        }
        e.residual[7] = dot(arrival_tangent, y.data() + 6, 3);
    }
    e.residual[6] = dot(departure_tangent, y0.data() + 6, 6);
    e.residual[8] = spherical_hamiltonian(model, y0);
    e.ok = true;
    return e;
}

} // namespace ocpaudit::generator
