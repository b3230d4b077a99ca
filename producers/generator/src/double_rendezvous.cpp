#include "ocpaudit/generator/double_rendezvous.hpp"

#include "ocpaudit/core/lgl.hpp"
#include "ocpaudit/core/orbit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ocpaudit::generator {

namespace {

constexpr double pi = 3.14159265358979323846;

double dot6(const std::array<double, 6>& a, const double* b)
{
    double s = 0.0;
    for (std::size_t i = 0; i < 6; ++i) s += a[i] * b[i];
    return s;
}

std::array<double, 6> state_part(const spherical_extremal_state& y)
{
    std::array<double, 6> x{};
    std::copy(y.begin(), y.begin() + 6, x.begin());
    return x;
}

double orbit_radius(const body& b, double nu) { return b.a * (1.0 - b.e * b.e) / (1.0 + b.e * std::cos(nu)); }

double reduced_angle(double a)
{
    const double r = std::fmod(a, 2.0 * pi);
    return r < 0.0 ? r + 2.0 * pi : r;
}

std::vector<double> constraints(const double_rendezvous_options& options)
{
    // NOTE: 2 = kept > 0: a phase of negative duration is no answer.
    std::vector<double> c(options.unknowns(), 0.0);
    c[dr::t1] = 2.0;
    c[dr::t2] = 2.0;
    return c;
}

spherical_extremal_state initial_state(const body& earth, const std::vector<double>& z)
{
    const double nu = z[dr::nu_earth];
    const auto x0 = spherical_state_on_orbit(earth, nu, earth.raan + earth.arg_periapsis + nu);
    spherical_extremal_state y0{};
    std::copy(x0.begin(), x0.end(), y0.begin());
    std::copy(z.begin() + dr::lambda0, z.begin() + dr::lambda0 + 6, y0.begin() + 6);
    return y0;
}

} // namespace

/// One KINSOL solve of solve_double_rendezvous_at (which restarts it).
newton_result solve_double_rendezvous_once(const sail3d_spherical& model, const orbit_pair& orbits,
                                           const std::vector<double>& guess, const double_rendezvous_options& options,
                                           bool fixed_nu_earth, const shooting_settings& settings);

spherical_extremal_state initial_double_rendezvous_state(const std::vector<double>& z, double fraction)
{
    return initial_state(double_rendezvous_orbits(fraction).departure, z);
}

shooting_settings double_rendezvous_shooting()
{
    shooting_settings s;
    s.jacobian_step = 1e-6;
    s.accept_tolerance = 1e-8;
    return s;
}

orbit_pair double_rendezvous_orbits(double fraction)
{
    return {orbit_at_fraction(builtin_body_named("earth"), fraction),
            orbit_at_fraction(builtin_body_named("mars"), fraction)};
}

return_anomaly double_rendezvous_return_anomaly(const body& earth, double nu_earth, double tf,
                                                const double_rendezvous_options& options)
{
    const double kepler = true_anomaly_after(earth, nu_earth, tf);
    const double r0 = orbit_radius(earth, nu_earth), rk = orbit_radius(earth, kepler);
    const double h = std::sqrt(earth.a * (1.0 - earth.e * earth.e));
    return_anomaly n;
    n.nu = kepler + options.return_offset;
    n.d_nu_earth = r0 * r0 / (rk * rk);
    n.d_tf = h / (rk * rk);
    return n;
}

double_rendezvous_evaluation evaluate_double_rendezvous(const sail3d_spherical& model, const orbit_pair& orbits,
                                                        const std::vector<double>& z,
                                                        const double_rendezvous_options& options,
                                                        const integration_settings& settings)
{
    double_rendezvous_evaluation e;
    const double t1 = z[dr::t1], t2 = z[dr::t2];
    if (!(t1 > 0.0) || !(t2 > 0.0)) return e;
    const body& earth = orbits.departure;
    const body& mars = orbits.arrival;

    const double nu_e = z[dr::nu_earth];
    const spherical_extremal_state y0 = initial_state(earth, z);
    const auto x0 = state_part(y0);
    const std::array<double, 2> times1{0.0, t1};
    const auto p1 = propagate_spherical_extremal(model, y0, times1, settings);
    if (!p1.ok) return e;
    const spherical_extremal_state& y1 = p1.samples.back();

    const auto xm = spherical_state_on_orbit(mars, z[dr::nu_mars], y1[1]);
    spherical_extremal_state y2{};
    if (options.separate_junction || options.junction_offset != 0.0) {
        const double nu_depart = options.separate_junction ? z[dr::nu_mars_depart]
                                                           : z[dr::nu_mars] + options.junction_offset;
        const auto xm2 = spherical_state_on_orbit(mars, nu_depart, y1[1]);
        std::copy(xm2.begin(), xm2.end(), y2.begin());
    } else {
        std::copy(y1.begin(), y1.begin() + 6, y2.begin());
    }
    std::copy(z.begin() + dr::lambda1, z.begin() + dr::lambda1 + 6, y2.begin() + 6);
    const std::array<double, 2> times2{t1, t1 + t2};
    const auto p2 = propagate_spherical_extremal(model, y2, times2, settings);
    if (!p2.ok) return e;
    const spherical_extremal_state& yf = p2.samples.back();

    e.junction_before = y1;
    e.junction_after = y2;
    e.final_state = yf;
    e.residual.assign(options.unknowns(), 0.0);
    auto& r = e.residual;
    for (std::size_t i = 0; i < 6; ++i) r[i] = y1[i] - xm[i];

    const auto departure_tangent = orbit_tangent(earth, x0);
    const auto mars_tangent = orbit_tangent(mars, xm);
    const double h1_before = spherical_hamiltonian(model, y1);
    const double h1_after = spherical_hamiltonian(model, y2);
    const double hf = spherical_hamiltonian(model, yf);
    if (options.free_return) {
        const auto xe = spherical_state_on_orbit(earth, z[dr::nu_return], yf[1]);
        for (std::size_t i = 0; i < 6; ++i) r[6 + i] = yf[i] - xe[i];
        r[dr::nu_earth_condition] = dot6(departure_tangent, y0.data() + 6);
        r[15] = hf;
        r[dr::nu_return] = dot6(orbit_tangent(earth, xe), yf.data() + 6);
    } else {
        const auto n = double_rendezvous_return_anomaly(earth, nu_e, t1 + t2, options);
        const auto xe = spherical_state_on_orbit(earth, n.nu, yf[1]);
        for (std::size_t i = 0; i < 6; ++i) r[6 + i] = yf[i] - xe[i];
        const double lambda_dot_tangent = dot6(orbit_tangent(earth, xe), yf.data() + 6);
        r[dr::nu_earth_condition] = dot6(departure_tangent, y0.data() + 6) - lambda_dot_tangent * n.d_nu_earth;
        r[15] = hf - lambda_dot_tangent * n.d_tf;
    }
    if (options.separate_junction) {
        r[12] = dot6(mars_tangent, y1.data() + 6);
        const auto xm2 = state_part(y2);
        r[dr::nu_mars_depart] = dot6(orbit_tangent(mars, xm2), y2.data() + 6);
        r[14] = h1_before;
    } else if (options.junction_offset != 0.0) {
        r[12] = dot6(mars_tangent, y1.data() + 6) - dot6(orbit_tangent(mars, state_part(y2)), y2.data() + 6);
        r[14] = h1_before - h1_after;
    } else {
        double jump[6];
        for (std::size_t i = 0; i < 6; ++i) jump[i] = y1[6 + i] - y2[6 + i];
        r[12] = dot6(mars_tangent, jump);
        r[14] = h1_before - h1_after;
    }
    e.ok = true;
    return e;
}

newton_result solve_double_rendezvous_at(const sail3d_spherical& model, double fraction,
                                         const std::vector<double>& guess, const double_rendezvous_options& options,
                                         bool fixed_nu_earth, const shooting_settings& settings)
{
    return solve_double_rendezvous_on(model, double_rendezvous_orbits(fraction), guess, options, fixed_nu_earth,
                                      settings);
}

newton_result solve_double_rendezvous_on(const sail3d_spherical& model, const orbit_pair& orbits,
                                         const std::vector<double>& guess, const double_rendezvous_options& options,
                                         bool fixed_nu_earth, const shooting_settings& settings)
{
    // NOTE: KINSOL's line search stalls on these noisy, ill-conditioned
    // conditions (double_rendezvous_shooting); a fresh solve from the stalled
    // iterate (new Jacobian, new line search) goes on from there. At most
    // restarts more solves, and only while each lowers the residual.
    constexpr int restarts = 4;
    newton_result best = solve_double_rendezvous_once(model, orbits, guess, options, fixed_nu_earth, settings);
    for (int k = 0; k < restarts && !best.converged && !best.residual.empty(); ++k) {
        newton_result next = solve_double_rendezvous_once(model, orbits, best.z, options, fixed_nu_earth, settings);
        if (next.residual.empty() || !(next.residual_norm < best.residual_norm)) break;
        next.iterations += best.iterations;
        next.residual_evaluations += best.residual_evaluations;
        best = std::move(next);
    }
    return best;
}

newton_result solve_double_rendezvous_once(const sail3d_spherical& model, const orbit_pair& orbits,
                                           const std::vector<double>& guess, const double_rendezvous_options& options,
                                           bool fixed_nu_earth, const shooting_settings& settings)
{
    if (!fixed_nu_earth) {
        const residual_function f = [&](const std::vector<double>& z) -> std::optional<std::vector<double>> {
            auto e = evaluate_double_rendezvous(model, orbits, z, options, settings.integration);
            if (!e.ok) return std::nullopt;
            return std::move(e.residual);
        };
        return solve_newton(f, guess, constraints(options), settings);
    }
    // NOTE: nu_E out of the unknowns (position dr::nu_earth of z) and its
    // condition out of the residual (position dr::nu_earth_condition).
    const double held = guess[dr::nu_earth];
    const auto expand = [&](const std::vector<double>& w) {
        std::vector<double> z(w.begin(), w.end());
        z.insert(z.begin() + dr::nu_earth, held);
        return z;
    };
    std::vector<double> reduced_guess = guess;
    reduced_guess.erase(reduced_guess.begin() + dr::nu_earth);
    std::vector<double> reduced_constraints = constraints(options);
    reduced_constraints.erase(reduced_constraints.begin() + dr::nu_earth);
    const residual_function f = [&](const std::vector<double>& w) -> std::optional<std::vector<double>> {
        auto e = evaluate_double_rendezvous(model, orbits, expand(w), options, settings.integration);
        if (!e.ok) return std::nullopt;
        e.residual.erase(e.residual.begin() + dr::nu_earth_condition);
        return std::move(e.residual);
    };
    newton_result out = solve_newton(f, reduced_guess, reduced_constraints, settings);
    out.z = expand(out.z);
    if (!out.residual.empty()) {
        // The full residual, the left-out condition included, for the record.
        auto e = evaluate_double_rendezvous(model, orbits, out.z, options, settings.integration);
        if (e.ok) out.residual = std::move(e.residual);
    }
    return out;
}

namespace {

orbit_pair blend(const orbit_pair& a, const orbit_pair& b, double w)
{
    orbit_pair o = a;
    o.departure.e = (1 - w) * a.departure.e + w * b.departure.e;
    o.departure.inclination = (1 - w) * a.departure.inclination + w * b.departure.inclination;
    o.arrival.e = (1 - w) * a.arrival.e + w * b.arrival.e;
    o.arrival.inclination = (1 - w) * a.arrival.inclination + w * b.arrival.inclination;
    return o;
}

} // namespace

newton_result continue_double_rendezvous(const sail3d_spherical& model, const orbit_pair& from, const orbit_pair& to,
                                         std::vector<double> z, int steps, const double_rendezvous_options& options)
{
    const auto shooting = double_rendezvous_shooting();
    double done = 0.0, dw = 1.0 / steps, w_before = 0.0;
    std::vector<double> before;
    newton_result last;
    last.z = z;
    last.converged = true;
    while (done < 1.0 - 1e-12) {
        const double w = std::min(1.0, done + dw);
        std::vector<double> guess = z;
        if (!before.empty())
            for (std::size_t i = 0; i < z.size(); ++i) guess[i] = z[i] + (w - done) / (done - w_before) * (z[i] - before[i]);
        auto r = solve_double_rendezvous_on(model, blend(from, to, w), guess, options, false, shooting);
        if (!r.converged) {
            if (dw < 1.0 / (64.0 * steps)) return r;
            dw /= 2.0;
            continue;
        }
        before = z;
        w_before = done;
        z = r.z;
        done = w;
        last = std::move(r);
    }
    return last;
}

double_rendezvous_seed planar_double_rendezvous_seed(const reference_settings& settings)
{
    double_rendezvous_seed seed;
    const auto& outbound_problem = find_transfer_problem("earth-mars-rendezvous");
    const auto& inbound_problem = find_transfer_problem("mars-earth-rendezvous");
    const auto outbound = solve_reference(outbound_problem, settings);
    const auto inbound = solve_reference(inbound_problem, settings);
    if (!outbound.converged || !inbound.converged) {
        seed.failure = fmt::format("planar seed did not converge: earth-mars-rendezvous {}, mars-earth-rendezvous {}",
                                   outbound.shooting.message, inbound.shooting.message);
        return seed;
    }
    const orbit_pair orbits = double_rendezvous_orbits(0.0);
    const auto lambda_out = embedded_costates(initial_extremal_state(outbound_problem, outbound.shooting.z));
    const auto lambda_in = embedded_costates(initial_extremal_state(inbound_problem, inbound.shooting.z));
    seed.z.assign(dr::unknowns, 0.0);
    std::copy(lambda_out.begin(), lambda_out.end(), seed.z.begin() + dr::lambda0);
    std::copy(lambda_in.begin(), lambda_in.end(), seed.z.begin() + dr::lambda1);
    seed.z[dr::t1] = outbound.shooting.z[3];
    seed.z[dr::t2] = inbound.shooting.z[3];
    const double sweep_out = outbound.final_state[1], sweep_in = inbound.final_state[1];
    const double longitude_earth = orbits.departure.raan + orbits.departure.arg_periapsis;
    const double longitude_mars = orbits.arrival.raan + orbits.arrival.arg_periapsis;
    seed.z[dr::nu_earth] = -longitude_earth;
    seed.z[dr::nu_mars] = sweep_out - longitude_mars;
    // NOTE: the sail sweeps sweep_out + sweep_in while Earth laps it; delta_0
    // is Earth's shortfall on the nearest revolution (|delta_0| <= pi).
    const double tf = seed.z[dr::t1] + seed.z[dr::t2];
    const double kepler_advance = true_anomaly_after(orbits.departure, seed.z[dr::nu_earth], tf) - seed.z[dr::nu_earth];
    seed.return_offset = std::remainder(sweep_out + sweep_in - kepler_advance, 2.0 * pi);
    seed.ok = true;
    return seed;
}

double_rendezvous_extremal solve_double_rendezvous(const double_rendezvous_settings& settings)
{
    double_rendezvous_extremal out;
    const auto seed = planar_double_rendezvous_seed(settings.reference);
    if (!seed.ok) {
        out.how_guessed = seed.failure;
        return out;
    }
    out.how_guessed = fmt::format(
        "the planar earth-mars-rendezvous and mars-earth-rendezvous extremals embedded in 3-D and concatenated "
        "(tf = {:.6f} TU); Earth's return anomaly offset from Kepler's by delta, from {:.6f} rad to 0 in {} steps on "
        "circular coplanar orbits (nu_earth held), then e and i times s = k/{}, {} rotations at s = 1/{}",
        seed.z[dr::t1] + seed.z[dr::t2], seed.return_offset, settings.phasing_steps, settings.orbit_steps,
        settings.phase_seeds, settings.orbit_steps);
    const sail3d_spherical model(double_rendezvous_beta, 1.0);
    const auto& shooting = settings.reference.shooting;
    double_rendezvous_options options;
    std::vector<double> z = seed.z, previous;
    for (int k = 0; k <= settings.phasing_steps; ++k) {
        options.return_offset = seed.return_offset * (1.0 - static_cast<double>(k) / settings.phasing_steps);
        continuation_step step;
        step.fraction = options.return_offset;
        // NOTE: a secant predictor from the two previous steps; tf grows by
        // 1.1 TU over the path and the previous solution alone is a poor guess.
        std::vector<double> guess = z;
        if (!previous.empty())
            for (std::size_t i = 0; i < z.size(); ++i) guess[i] = 2.0 * z[i] - previous[i];
        previous = z;
        step.newton = solve_double_rendezvous_at(model, 0.0, guess, options, true, shooting);
        step.attempts.push_back(step.newton);
        step.converged_seeds = step.newton.converged ? 1 : 0;
        const bool ok = step.newton.converged;
        z = step.newton.z;
        out.phasing_steps.push_back(std::move(step));
        if (!ok) return out;
    }
    options.return_offset = 0.0;
    if (settings.orbit_steps == 0) {
        out.solution = out.phasing_steps.back().newton;
        out.evaluation = evaluate_double_rendezvous(model, double_rendezvous_orbits(0.0), z, options,
                                                    shooting.integration);
        out.converged = out.evaluation.ok;
        return out;
    }
    for (int k = 1; k <= settings.orbit_steps; ++k) {
        const double s = static_cast<double>(k) / settings.orbit_steps;
        continuation_step step;
        step.fraction = s;
        if (k == 1) {
            step.seeds = settings.phase_seeds;
            bool have = false;
            constexpr double same_extremal_tf = 1e-8;
            for (int j = 0; j < settings.phase_seeds; ++j) {
                const double psi = 2.0 * pi * j / settings.phase_seeds;
                std::vector<double> guess = z;
                guess[dr::nu_earth] += psi;
                guess[dr::nu_mars] += psi;
                auto r = solve_double_rendezvous_at(model, s, guess, options, false, shooting);
                step.attempts.push_back(r);
                if (!r.converged) continue;
                ++step.converged_seeds;
                const double tf = r.z[dr::t1] + r.z[dr::t2];
                if (!have || tf < step.newton.z[dr::t1] + step.newton.z[dr::t2] - same_extremal_tf) {
                    step.newton = std::move(r);
                    have = true;
                }
            }
            if (!have) {
                out.orbit_steps.push_back(step);
                return out;
            }
        }
        z = step.newton.z;
        out.orbit_steps.push_back(std::move(step));
        break;
    }
    // NOTE: after the first step, s grows by 1 / orbit_steps from a secant
    // predictor (the two previous solutions, scaled to the step); a failed
    // step is retried at half the step, down to 1 / (64 orbit_steps), the
    // path being steep near Table 9 (measured: 4 equal steps fail at s = 1).
    double s_done = 1.0 / settings.orbit_steps, ds = 1.0 / settings.orbit_steps;
    const double ds_min = ds / 64.0;
    while (s_done < 1.0 - 1e-12) {
        const double s = std::min(1.0, s_done + ds);
        continuation_step step;
        step.fraction = s;
        std::vector<double> guess = z;
        if (out.orbit_steps.size() > 1) {
            const auto& last = out.orbit_steps.back();
            const auto& before = out.orbit_steps[out.orbit_steps.size() - 2];
            const double w = (s - last.fraction) / (last.fraction - before.fraction);
            for (std::size_t i = 0; i < z.size(); ++i) guess[i] = z[i] + w * (z[i] - before.newton.z[i]);
        }
        step.newton = solve_double_rendezvous_at(model, s, guess, options, false, shooting);
        step.attempts.push_back(step.newton);
        step.converged_seeds = step.newton.converged ? 1 : 0;
        if (!step.newton.converged) {
            if (ds / 2.0 < ds_min) {
                out.orbit_steps.push_back(std::move(step));
                return out;
            }
            ds /= 2.0;
            continue;
        }
        z = step.newton.z;
        s_done = s;
        out.orbit_steps.push_back(std::move(step));
    }
    out.solution = out.orbit_steps.back().newton;
    out.evaluation = evaluate_double_rendezvous(model, double_rendezvous_orbits(1.0), z, options, shooting.integration);
    out.converged = out.evaluation.ok;
    return out;
}

double_rendezvous_sampled sample_double_rendezvous(const std::vector<double>& z, int nodes,
                                                   const std::string& producer, const integration_settings& settings)
{
    double_rendezvous_sampled out;
    const sail3d_spherical model(double_rendezvous_beta, 1.0);
    const orbit_pair orbits = double_rendezvous_orbits(1.0);
    const spherical_extremal_state y0 = initial_state(orbits.departure, z);

    solution& sol = out.sampled.sol;
    const double t1 = z[dr::t1], tf = z[dr::t1] + z[dr::t2];
    const std::array<std::pair<double, double>, 2> spans{{{0.0, t1}, {t1, tf}}};
    const std::array<const char*, 2> names{"outbound", "inbound"};
    spherical_extremal_state start = y0;
    for (std::size_t k = 0; k < 2; ++k) {
        const Eigen::VectorXd t = lgl_times(nodes, spans[k].first, spans[k].second);
        const auto p = propagate_spherical_extremal(
            model, start, std::span<const double>(t.data(), static_cast<std::size_t>(t.size())), settings);
        if (!p.ok) {
            out.sampled.failure = fmt::format("phase {}: {}", k, p.failure);
            return out;
        }
        phase ph = spherical_phase(model, t, p.samples);
        ph.name = names[k];
        sol.phases.push_back(std::move(ph));
        // NOTE: phase 2 starts at phase 1's last node (the state is continuous)
        // with the costates after the jump.
        start = p.samples.back();
        std::copy(z.begin() + dr::lambda1, z.begin() + dr::lambda1 + 6, start.begin() + 6);
    }
    knot at_mars;
    at_mars.kind = knot_kind::continuous;
    at_mars.body = "mars";
    sol.knots.push_back(std::move(at_mars));
    sol.model = sail3d_spherical::model_id;
    sol.cost = cost_kind::minimum_time;
    sol.producer = producer;
    sol.parameters = {{"beta", double_rendezvous_beta}, {"mu", 1.0}};
    out.anomalies = {reduced_angle(z[dr::nu_earth]), reduced_angle(z[dr::nu_mars])};
    sol.static_parameters = {{"nu_earth", out.anomalies[0]}, {"nu_mars", out.anomalies[1]}};
    out.sampled.ok = true;
    return out;
}

} // namespace ocpaudit::generator
