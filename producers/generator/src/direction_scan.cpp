#include "ocpaudit/generator/direction_scan.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace ocpaudit::generator {

namespace odeint = boost::numeric::odeint;

namespace {

constexpr double pi = 3.14159265358979323846;

struct abandon {};

/// The three conditions other than H(tf) = 0, as a Euclidean norm.
double miss(const transfer_problem& problem, const extremal_state& y)
{
    if (problem.terminal == terminal_kind::flyby)
        return std::sqrt((y[0] - problem.r_target) * (y[0] - problem.r_target) + y[6] * y[6] + y[7] * y[7]);
    const double dv = y[3] - circular_speed(problem.r_target);
    return std::sqrt((y[0] - problem.r_target) * (y[0] - problem.r_target) + y[2] * y[2] + dv * dv);
}

} // namespace

std::vector<scan_candidate> scan_directions(const transfer_problem& problem, const sail2d_polar& model,
                                            const scan_settings& settings)
{
    const int na = settings.azimuth_steps, ne = settings.elevation_steps;
    std::vector<scan_candidate> grid(static_cast<std::size_t>(na) * ne);
    const extremal_system system(model);
    for (int ia = 0; ia < na; ++ia) {
        for (int ie = 0; ie < ne; ++ie) {
            scan_candidate& cell = grid[static_cast<std::size_t>(ia) * ne + ie];
            cell.azimuth_index = ia;
            cell.elevation_index = ie;
            cell.miss = std::numeric_limits<double>::infinity();
            const double az = 2.0 * pi * ia / na, el = -0.5 * pi + pi * (ie + 0.5) / ne;
            const std::array<double, 3> d{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
            // H(0) = 1 + k (d . f(x0, alpha(d))) with the theta component of lambda zero.
            extremal_state y = initial_extremal_state(problem, {d[0], d[1], d[2], 1.0});
            const double lambda_f = minimum_time_hamiltonian(model, y) - 1.0;
            if (!(lambda_f < 0.0)) continue; // no positive scale gives H = 0
            const double k = -1.0 / lambda_f;
            const shooting_unknowns z0{k * d[0], k * d[1], k * d[2], 0.0};
            y = initial_extremal_state(problem, z0);
            auto stepper = odeint::make_dense_output(settings.tolerance, settings.tolerance,
                                                     odeint::runge_kutta_dopri5<extremal_state>());
            try {
                odeint::integrate_const(stepper, system, y, 0.0, settings.t_max, settings.sample_step,
                                        [&](const extremal_state& s, double t) {
                                            if (s[0] < settings.r_min || s[0] > settings.r_max) throw abandon{};
                                            const double m = miss(problem, s);
                                            if (t > 0.0 && m < cell.miss) {
                                                cell.miss = m;
                                                cell.z = {z0[0], z0[1], z0[2], t};
                                            }
                                        });
            } catch (...) {
                // NOTE: an abandoned or failed trajectory keeps the best miss it reached so far.
            }
        }
    }
    std::vector<scan_candidate> sorted = grid;
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.miss < b.miss; });
    std::vector<scan_candidate> picked;
    for (const auto& c : sorted) {
        if (!std::isfinite(c.miss) || static_cast<int>(picked.size()) >= settings.candidates) break;
        const bool near_better = std::any_of(picked.begin(), picked.end(), [&](const scan_candidate& p) {
            const int da = std::abs(p.azimuth_index - c.azimuth_index);
            const int wrapped = std::min(da, na - da);
            return wrapped <= 2 && std::abs(p.elevation_index - c.elevation_index) <= 2;
        });
        if (!near_better) picked.push_back(c);
    }
    return picked;
}

} // namespace ocpaudit::generator
