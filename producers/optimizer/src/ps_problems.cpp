#include "ocpaudit/optimizer/ps_problems.hpp"

#include "ocpaudit/core/body.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/sail2d_polar.hpp"
#include "ocpaudit/core/sail2d_rate.hpp"
#include "ocpaudit/core/units.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <utility>

namespace ocpaudit::optimizer {

namespace {

constexpr double beta_thesis = 0.17;
// The core body table (thesis Table 9): the circular coplanar problems use a alone,
// the elliptic coplanar ones Mars's e as well.
const double a_earth = builtin_body_named("earth").a;
const double a_mars = builtin_body_named("mars").a;
const double e_mars = builtin_body_named("mars").e;
constexpr double two_pi = 2.0 * units::pi;
constexpr int r_ = 0, theta_ = 1, u_ = 2, v_ = 3;

double circular_speed(double a) { return 1.0 / std::sqrt(a); }
double mean_motion(double a) { return std::pow(a, -1.5); }

ps_problem sail_problem(std::string name, std::string description)
{
    ps_problem pr;
    pr.name = std::move(name);
    pr.description = std::move(description);
    pr.model = sail2d_polar::model_id;
    pr.parameters = {{"beta", beta_thesis}, {"mu", 1.0}};
    pr.cost = cost_kind::minimum_time;
    return pr;
}

/// A phase guess: states linear from x0 to xf, constant alpha, times [t0, tf].
ps_phase guess_phase(std::string name, Eigen::Vector4d x0, Eigen::Vector4d xf, double alpha, double t0, double tf)
{
    ps_phase ph;
    ph.name = std::move(name);
    ph.guess_x0 = x0;
    ph.guess_xf = xf;
    ph.guess_control = Eigen::VectorXd::Constant(1, alpha);
    ph.guess_t0 = t0;
    ph.guess_tf = tf;
    return ph;
}

void add(ps_problem& pr, std::string name, double lower, double upper)
{
    pr.constraints.push_back({std::move(name), lower, upper});
}

Eigen::Vector4d circular_state(double a, double theta) { return {a, theta, 0.0, circular_speed(a)}; }

// NOTE: an honest guess, not the answer: theta grows at the mean of the two
// circular mean motions (1 and 0.53), alpha = 0.5 rad outbound, -0.5 inbound.
double guess_rate() { return 0.5 * (mean_motion(a_earth) + mean_motion(a_mars)); }

ps_problem earth_mars(std::string name, std::string description, double tf, bool rendezvous)
{
    auto pr = sail_problem(std::move(name), std::move(description));
    pr.phases.push_back(guess_phase("transfer", circular_state(a_earth, 0.0),
                                    circular_state(a_mars, guess_rate() * tf), 0.5, 0.0, tf));
    add(pr, "r_0", a_earth, a_earth);
    add(pr, "theta_0", 0.0, 0.0);
    add(pr, "u_0", 0.0, 0.0);
    add(pr, "v_0", circular_speed(a_earth), circular_speed(a_earth));
    add(pr, "r_f", a_mars, a_mars);
    if (rendezvous) {
        add(pr, "u_f", 0.0, 0.0);
        add(pr, "v_f", circular_speed(a_mars), circular_speed(a_mars));
    }
    pr.events = [rendezvous](const ad_boundary& z) {
        std::vector<ad_scalar> e{z.x0(0, r_), z.x0(0, theta_), z.x0(0, u_), z.x0(0, v_), z.xf(0, r_)};
        if (rendezvous) {
            e.push_back(z.xf(0, u_));
            e.push_back(z.xf(0, v_));
        }
        return e;
    };
    pr.objective = [](const ad_boundary& z) { return ad_scalar(z.tf(0) - z.t0(0)); };
    return pr;
}

/// Double rendezvous, with (stay) or without a stay at Mars.
ps_problem earth_mars_earth(bool stay)
{
    auto pr = sail_problem(
        stay ? "earth-mars-earth-stay" : "earth-mars-earth-rendezvous",
        stay ? "Earth-Mars-Earth double rendezvous with a stay at Mars, minimum transit time"
             : "Earth-Mars-Earth double rendezvous in minimum total time, no stay (Table 4)");
    // NOTE: guesses: each leg 7.5 TU sweeping 4.4 rad, a 2 TU stay; the return
    // ends one revolution behind Earth (theta(tf) = tf - 2 pi).
    const double leg = 7.5, sweep = 4.4, wait = stay ? 2.0 : 0.0;
    const double theta_m = sweep, theta_back = sweep + mean_motion(a_mars) * wait;
    pr.phases.push_back(guess_phase("outbound", circular_state(a_earth, 0.0), circular_state(a_mars, theta_m), 0.5,
                                    0.0, leg));
    auto back = guess_phase("inbound", circular_state(a_mars, theta_back),
                            circular_state(a_earth, theta_back + sweep), -0.5, leg + wait, 2.0 * leg + wait);
    back.t0_lower = 0.0;
    back.t0_upper = 1e3;
    pr.phases.push_back(std::move(back));
    knot k;
    k.kind = stay ? knot_kind::stay : knot_kind::continuous;
    k.body = "mars";
    pr.knots.push_back(k);

    add(pr, "r_0_p0", a_earth, a_earth);
    add(pr, "theta_0_p0", 0.0, 0.0);
    add(pr, "u_0_p0", 0.0, 0.0);
    add(pr, "v_0_p0", circular_speed(a_earth), circular_speed(a_earth));
    add(pr, "r_f_p0", a_mars, a_mars);
    add(pr, "u_f_p0", 0.0, 0.0);
    add(pr, "v_f_p0", circular_speed(a_mars), circular_speed(a_mars));
    for (const char* s : {"r", "theta", "u", "v"}) add(pr, fmt::format("knot_{}", s), 0.0, 0.0);
    if (stay)
        add(pr, "stay", 0.0, 1e3);
    else
        add(pr, "knot_t", 0.0, 0.0);
    add(pr, "r_f_p1", a_earth, a_earth);
    add(pr, "u_f_p1", 0.0, 0.0);
    add(pr, "v_f_p1", circular_speed(a_earth), circular_speed(a_earth));
    add(pr, "earth_phase_f_p1", -two_pi, -two_pi);
    const double n_mars = mean_motion(a_mars), n_earth = mean_motion(a_earth);
    pr.events = [stay, n_mars, n_earth](const ad_boundary& z) {
        const ad_scalar wait = z.t0(1) - z.tf(0);
        std::vector<ad_scalar> e{z.x0(0, r_), z.x0(0, theta_), z.x0(0, u_), z.x0(0, v_),
                                 z.xf(0, r_), z.xf(0, u_),     z.xf(0, v_)};
        e.push_back(z.x0(1, r_) - z.xf(0, r_));
        // NOTE: at a stay the spacecraft rides with Mars: theta advances at Mars's
        // mean motion for the stay's duration (zero without a stay).
        e.push_back(z.x0(1, theta_) - z.xf(0, theta_) - (stay ? n_mars * wait : ad_scalar(0.0)));
        e.push_back(z.x0(1, u_) - z.xf(0, u_));
        e.push_back(z.x0(1, v_) - z.xf(0, v_));
        e.push_back(wait);
        e.push_back(z.xf(1, r_));
        e.push_back(z.xf(1, u_));
        e.push_back(z.xf(1, v_));
        // Earth at tf: theta_E = theta(0) + n_E tf, one revolution ahead.
        e.push_back(z.xf(1, theta_) - n_earth * z.tf(1));
        return e;
    };
    if (stay)
        pr.objective = [](const ad_boundary& z) { return ad_scalar((z.tf(0) - z.t0(0)) + (z.tf(1) - z.t0(1))); };
    else
        pr.objective = [](const ad_boundary& z) { return ad_scalar(z.tf(1) - z.t0(0)); };
    return pr;
}

/// The double rendezvous with a free stay at Mars in minimum total time, for a given
/// lightness number: the synodic double-rendezvous cycler exists when its total
/// time fits in one synodic period (a stay at Earth then fills the rest).
ps_problem total_time_double_rendezvous(double beta)
{
    auto pr = earth_mars_earth(true);
    pr.name = "earth-mars-earth-stay-total";
    pr.description = "Earth-Mars-Earth double rendezvous with a free stay at Mars, minimum total time";
    pr.parameters["beta"] = beta;
    pr.objective = [](const ad_boundary& z) { return ad_scalar(z.tf(1) - z.t0(0)); };
    return pr;
}

ps_problem elliptic(bool rendezvous)
{
    auto pr = sail_problem(rendezvous ? "earth-mars-rendezvous-elliptic" : "earth-mars-flyby-elliptic",
                           rendezvous ? "Minimum-time rendezvous with an elliptic coplanar Mars (e = 0.0935)"
                                      : "Minimum-time flyby of an elliptic coplanar Mars (e = 0.0935)");
    // NOTE: perihelion of Mars on the x axis; the departure angle is free, so
    // the guess starts 2.2 rad (flyby) or 4 rad (rendezvous) before perihelion.
    const double tf = rendezvous ? 6.5 : 2.5, sweep = rendezvous ? 4.0 : 2.2;
    auto ph = guess_phase("transfer", circular_state(a_earth, -sweep),
                          circular_state(a_mars * (1.0 - e_mars), 0.0), 0.5, 0.0, tf);
    pr.phases.push_back(std::move(ph));
    add(pr, "r_0", a_earth, a_earth);
    add(pr, "u_0", 0.0, 0.0);
    add(pr, "v_0", circular_speed(a_earth), circular_speed(a_earth));
    add(pr, "theta_0_range", -units::pi - sweep, units::pi - sweep);
    add(pr, "r_f_orbit", 0.0, 0.0);
    if (rendezvous) {
        add(pr, "u_f_orbit", 0.0, 0.0);
        add(pr, "v_f_orbit", 0.0, 0.0);
    }
    const double p = a_mars * (1.0 - e_mars * e_mars), vp = 1.0 / std::sqrt(p);
    pr.events = [rendezvous, p, vp](const ad_boundary& z) {
        using std::cos;
        using std::sin;
        const ad_scalar& th = z.xf(0, theta_);
        std::vector<ad_scalar> e{z.x0(0, r_), z.x0(0, u_), z.x0(0, v_), z.x0(0, theta_)};
        // Orbit equation r (1 + e cos theta) = p.
        e.push_back(z.xf(0, r_) * (1.0 + e_mars * cos(th)) - p);
        if (rendezvous) {
            e.push_back(z.xf(0, u_) - vp * e_mars * sin(th));
            e.push_back(z.xf(0, v_) - vp * (1.0 + e_mars * cos(th)));
        }
        return e;
    };
    pr.objective = [](const ad_boundary& z) { return ad_scalar(z.tf(0) - z.t0(0)); };
    return pr;
}

/// The elliptic coplanar Mars of elliptic(): its orbit's r, u, v at true anomaly th
/// (perihelion on the x axis) less the spacecraft's, zero on the orbit.
std::vector<ad_scalar> on_elliptic_mars(const ad_scalar& r, const ad_scalar& u, const ad_scalar& v,
                                        const ad_scalar& th)
{
    using std::cos;
    using std::sin;
    const double p = a_mars * (1.0 - e_mars * e_mars), vp = 1.0 / std::sqrt(p);
    return {r * (1.0 + e_mars * cos(th)) - p, u - vp * e_mars * sin(th), v - vp * (1.0 + e_mars * cos(th))};
}

/// The double rendezvous of earth_mars_earth(false) with elliptic()'s Mars: the
/// departure angle is free (Mars's perihelion fixes the frame), the outbound leg ends on
/// Mars's orbit with its velocity at the arrival anomaly, the return leaves at once.
ps_problem earth_mars_earth_elliptic()
{
    auto pr = sail_problem("earth-mars-earth-rendezvous-elliptic",
                           "Earth-Mars-Earth double rendezvous in minimum total time, no stay, with an elliptic "
                           "coplanar Mars (e = 0.0935, perihelion on the x axis) and Earth circular");
    // NOTE: guesses as earth_mars_earth's (legs 7.5 TU sweeping 4.4 rad), placed so
    // the Mars rendezvous is at perihelion; the return ends one revolution behind
    // Earth (theta(tf) - theta(0) = n_E tf - 2 pi).
    const double leg = 7.5, sweep = 4.4;
    pr.phases.push_back(guess_phase("outbound", circular_state(a_earth, -sweep),
                                    circular_state(a_mars * (1.0 - e_mars), 0.0), 0.5, 0.0, leg));
    auto back = guess_phase("inbound", circular_state(a_mars * (1.0 - e_mars), 0.0), circular_state(a_earth, sweep),
                            -0.5, leg, 2.0 * leg);
    back.t0_lower = 0.0;
    back.t0_upper = 1e3;
    pr.phases.push_back(std::move(back));
    knot k;
    k.kind = knot_kind::continuous;
    k.body = "mars";
    pr.knots.push_back(k);

    add(pr, "r_0_p0", a_earth, a_earth);
    add(pr, "u_0_p0", 0.0, 0.0);
    add(pr, "v_0_p0", circular_speed(a_earth), circular_speed(a_earth));
    // NOTE: theta(0) matters only modulo 2 pi (every event reads it through the Mars
    // orbit's cos and sin or through theta(tf) - theta(0)): the range only keeps the
    // NLP off far-away copies, three turns wide so that an iterate never meets its ends
    // (why: NOTES.md, "The elliptic double rendezvous").
    add(pr, "theta_0_range", -3.0 * units::pi - sweep, 3.0 * units::pi - sweep);
    add(pr, "r_f_p0_orbit", 0.0, 0.0);
    add(pr, "u_f_p0_orbit", 0.0, 0.0);
    add(pr, "v_f_p0_orbit", 0.0, 0.0);
    for (const char* s : {"r", "theta", "u", "v", "t"}) add(pr, fmt::format("knot_{}", s), 0.0, 0.0);
    add(pr, "r_f_p1", a_earth, a_earth);
    add(pr, "u_f_p1", 0.0, 0.0);
    add(pr, "v_f_p1", circular_speed(a_earth), circular_speed(a_earth));
    add(pr, "earth_phase_f_p1", -two_pi, -two_pi);
    const double n_earth = mean_motion(a_earth);
    pr.events = [n_earth](const ad_boundary& z) {
        std::vector<ad_scalar> e{z.x0(0, r_), z.x0(0, u_), z.x0(0, v_), z.x0(0, theta_)};
        for (auto& m : on_elliptic_mars(z.xf(0, r_), z.xf(0, u_), z.xf(0, v_), z.xf(0, theta_)))
            e.push_back(std::move(m));
        for (const int j : {r_, theta_, u_, v_}) e.push_back(z.x0(1, j) - z.xf(0, j));
        e.push_back(z.t0(1) - z.tf(0));
        e.push_back(z.xf(1, r_));
        e.push_back(z.xf(1, u_));
        e.push_back(z.xf(1, v_));
        // Earth at tf, circular from theta(0) at t = 0: theta_E = theta(0) + n_E tf.
        e.push_back(z.xf(1, theta_) - z.x0(0, theta_) - n_earth * z.tf(1));
        return e;
    };
    pr.objective = [](const ad_boundary& z) { return ad_scalar(z.tf(1) - z.t0(0)); };
    return pr;
}

/// earth_mars()'s rendezvous with the rate-limited sail (sail2d-rate): the sail angle
/// is a state, free at both ends, its rate the control within +-alpha_dot_max.
ps_problem rate_limited_rendezvous(double alpha_dot_max)
{
    ps_problem pr;
    pr.name = "earth-mars-rendezvous-rate";
    pr.description = fmt::format("Earth-Mars rendezvous in minimum time, circular coplanar orbits, the sail angle "
                                 "turning at most {} rad/TU (sail2d-rate, thesis III.E)",
                                 alpha_dot_max);
    pr.model = sail2d_rate::model_id;
    pr.parameters = {{"beta", beta_thesis}, {"mu", 1.0}, {"alpha_dot_max", alpha_dot_max}};
    pr.cost = cost_kind::minimum_time;
    // NOTE: earth_mars()'s guess (7 TU, theta at the mean rate, alpha 0.5 rad) with
    // alpha a state held at 0.5 rad and the rate 0.
    const double tf = 7.0;
    ps_phase ph;
    ph.name = "transfer";
    ph.guess_x0 = Eigen::VectorXd(5);
    ph.guess_x0 << a_earth, 0.0, 0.0, circular_speed(a_earth), 0.5;
    ph.guess_xf = Eigen::VectorXd(5);
    ph.guess_xf << a_mars, guess_rate() * tf, 0.0, circular_speed(a_mars), 0.5;
    ph.guess_control = Eigen::VectorXd::Zero(1);
    ph.guess_t0 = 0.0;
    ph.guess_tf = tf;
    pr.phases.push_back(std::move(ph));
    add(pr, "r_0", a_earth, a_earth);
    add(pr, "theta_0", 0.0, 0.0);
    add(pr, "u_0", 0.0, 0.0);
    add(pr, "v_0", circular_speed(a_earth), circular_speed(a_earth));
    add(pr, "r_f", a_mars, a_mars);
    add(pr, "u_f", 0.0, 0.0);
    add(pr, "v_f", circular_speed(a_mars), circular_speed(a_mars));
    pr.events = [](const ad_boundary& z) {
        return std::vector<ad_scalar>{z.x0(0, r_), z.x0(0, theta_), z.x0(0, u_), z.x0(0, v_),
                                      z.xf(0, r_), z.xf(0, u_),     z.xf(0, v_)};
    };
    pr.objective = [](const ad_boundary& z) { return ad_scalar(z.tf(0) - z.t0(0)); };
    return pr;
}

/// Gravitational parameter (mu_sun = 1) and radius (DU) of a body, canonical.
struct canonical_body {
    double mu, radius;
};
canonical_body canonical(const body& b)
{
    return {b.mu_km3_s2 / units::mu_sun_km3_s2, b.radius_km / units::du_km};
}

/// sin^2(delta / 2) of the turn from @p in to @p out (equal magnitudes), and the
/// bound sin^2(delta_max / 2) for a periapsis radius rp (zero-sphere patched conic,
/// thesis eqs. 16-18): sin(delta / 2) = 1 / (1 + rp V^2 / mu).
ad_scalar half_turn_sin2(const ad_scalar& in_u, const ad_scalar& in_v, const ad_scalar& out_u,
                         const ad_scalar& out_v)
{
    using std::sqrt;
    const ad_scalar dot = in_u * out_u + in_v * out_v;
    const ad_scalar cos_d = dot / sqrt((in_u * in_u + in_v * in_v) * (out_u * out_u + out_v * out_v));
    return 0.5 * (1.0 - cos_d);
}
ad_scalar periapsis_sin2(const ad_scalar& v2, double rp, const canonical_body& b)
{
    const ad_scalar s = 1.0 / (1.0 + rp * b.radius * v2 / b.mu);
    return s * s;
}

} // namespace

double earth_mars_synodic_period() { return two_pi / (mean_motion(a_earth) - mean_motion(a_mars)); }

ps_problem synodic_cycler()
{
    auto pr = sail_problem("synodic-cycler",
                           "Earth-Mars synodic cycler with swingbys (thesis III.D.3): Earth to Mars, a Mars swingby "
                           "(rp >= 1.06 R_mars), Mars to Earth in one synodic period, an Earth swingby (rp in [1.16, "
                           "10] R_earth) that turns the arrival V_inf into the departure one of the next cycle; "
                           "minimises V_inf(Mars) + gamma V_inf(Earth), gamma = 1, launch excess <= 0.2 VU");
    pr.cost = cost_kind::mayer;
    const double n_earth = mean_motion(a_earth);
    const double synodic = earth_mars_synodic_period();
    // NOTE: the spacecraft sweeps one revolution plus Earth's advance beyond its
    // two whole revolutions in a synodic period (the Aldrin-like geometry).
    const double sweep = n_earth * synodic - two_pi;
    const double leg = 4.0, theta_m = 2.5;
    auto out = guess_phase("earth_to_mars", Eigen::Vector4d(1.0, 0.0, 0.05, 1.12),
                           Eigen::Vector4d(a_mars, theta_m, 0.05, 0.75), 0.3, 0.0, leg);
    auto back = guess_phase("mars_to_earth", Eigen::Vector4d(a_mars, theta_m, -0.05, 0.75),
                            Eigen::Vector4d(1.0, sweep, -0.05, 1.12), 0.0, leg, synodic);
    back.t0_lower = 0.0;
    back.t0_upper = synodic;
    pr.phases = {out, back};
    pr.knots.push_back(knot{knot_kind::swingby, "mars", {}});
    const auto earth = canonical(builtin_body_named("earth")), mars = canonical(builtin_body_named("mars"));
    constexpr double gamma = 1.0, launch_max = 0.2;
    constexpr double mars_rp_min = 1.06, earth_rp_min = 1.16, earth_rp_max = 10.0;
    add(pr, "r_0", a_earth, a_earth);
    add(pr, "theta_0", 0.0, 0.0);
    add(pr, "launch_excess", 0.0, launch_max * launch_max);
    add(pr, "r_f_p0", a_mars, a_mars);
    add(pr, "knot_r", 0.0, 0.0);
    add(pr, "knot_theta", 0.0, 0.0);
    add(pr, "knot_t", 0.0, 0.0);
    add(pr, "mars_vinf", 0.0, 0.0);
    add(pr, "mars_periapsis_min", -1e3, 0.0);
    add(pr, "t_f", synodic, synodic);
    add(pr, "r_f", a_earth, a_earth);
    add(pr, "earth_phase", sweep, sweep);
    add(pr, "earth_vinf", 0.0, 0.0);
    add(pr, "earth_periapsis_min", -1e3, 0.0);
    add(pr, "earth_periapsis_max", 0.0, 1e3);
    const double vm = circular_speed(a_mars), ve = circular_speed(a_earth);
    pr.events = [=](const ad_boundary& z) {
        // V_inf in polar components at the body (the body's velocity is (0, v_circ)).
        const ad_scalar e_out_u = z.x0(0, u_), e_out_v = z.x0(0, v_) - ve;
        const ad_scalar m_in_u = z.xf(0, u_), m_in_v = z.xf(0, v_) - vm;
        const ad_scalar m_out_u = z.x0(1, u_), m_out_v = z.x0(1, v_) - vm;
        const ad_scalar e_in_u = z.xf(1, u_), e_in_v = z.xf(1, v_) - ve;
        const ad_scalar m_in2 = m_in_u * m_in_u + m_in_v * m_in_v, m_out2 = m_out_u * m_out_u + m_out_v * m_out_v;
        const ad_scalar e_in2 = e_in_u * e_in_u + e_in_v * e_in_v, e_out2 = e_out_u * e_out_u + e_out_v * e_out_v;
        const ad_scalar m_turn = half_turn_sin2(m_in_u, m_in_v, m_out_u, m_out_v);
        const ad_scalar e_turn = half_turn_sin2(e_in_u, e_in_v, e_out_u, e_out_v);
        return std::vector<ad_scalar>{
            z.x0(0, r_), z.x0(0, theta_), e_out2, z.xf(0, r_), z.x0(1, r_) - z.xf(0, r_),
            z.x0(1, theta_) - z.xf(0, theta_), z.t0(1) - z.tf(0), m_out2 - m_in2,
            // NOTE: a turn within the limit rp >= rp_min: sin^2(delta/2) <= its bound.
            m_turn - periapsis_sin2(m_in2, mars_rp_min, mars), z.tf(1), z.xf(1, r_),
            // The cycle closes rotated by Earth's advance: theta(T) - theta(0) = n_E T - 2 pi.
            z.xf(1, theta_) - z.x0(0, theta_), e_out2 - e_in2, e_turn - periapsis_sin2(e_in2, earth_rp_min, earth),
            e_turn - periapsis_sin2(e_in2, earth_rp_max, earth)};
    };
    pr.objective = [=](const ad_boundary& z) {
        using std::sqrt;
        const ad_scalar m_u = z.xf(0, u_), m_v = z.xf(0, v_) - vm;
        const ad_scalar e_u = z.x0(0, u_), e_v = z.x0(0, v_) - ve;
        return ad_scalar(sqrt(m_u * m_u + m_v * m_v) + gamma * sqrt(e_u * e_u + e_v * e_v));
    };
    return pr;
}

ps_problem earth_mars_flyby()
{
    return earth_mars("earth-mars-flyby", "Earth-Mars flyby in minimum time, circular coplanar orbits", 3.0, false);
}

ps_problem earth_mars_rendezvous()
{
    return earth_mars("earth-mars-rendezvous", "Earth-Mars rendezvous in minimum time, circular coplanar orbits",
                      7.0, true);
}

ps_problem earth_mars_earth_rendezvous() { return earth_mars_earth(false); }
ps_problem earth_mars_earth_stay() { return earth_mars_earth(true); }
ps_problem earth_mars_flyby_elliptic() { return elliptic(false); }
ps_problem earth_mars_rendezvous_elliptic() { return elliptic(true); }
ps_problem double_rendezvous_total_time(double beta) { return total_time_double_rendezvous(beta); }
ps_problem earth_mars_earth_rendezvous_elliptic() { return earth_mars_earth_elliptic(); }
ps_problem earth_mars_rendezvous_rate(double alpha_dot_max) { return rate_limited_rendezvous(alpha_dot_max); }

std::vector<std::string> problem_names()
{
    return {"earth-mars-flyby",          "earth-mars-rendezvous",          "earth-mars-earth-rendezvous",
            "earth-mars-earth-stay",     "earth-mars-flyby-elliptic",      "earth-mars-rendezvous-elliptic",
            "synodic-cycler",            "earth-mars-earth-stay-total",    "earth-mars-earth-rendezvous-elliptic",
            "earth-mars-rendezvous-rate"};
}

ps_problem problem_by_name(const std::string& name)
{
    if (name == "earth-mars-flyby") return earth_mars_flyby();
    if (name == "earth-mars-rendezvous") return earth_mars_rendezvous();
    if (name == "earth-mars-earth-rendezvous") return earth_mars_earth_rendezvous();
    if (name == "earth-mars-earth-stay") return earth_mars_earth_stay();
    if (name == "earth-mars-flyby-elliptic") return earth_mars_flyby_elliptic();
    if (name == "earth-mars-rendezvous-elliptic") return earth_mars_rendezvous_elliptic();
    if (name == "synodic-cycler") return synodic_cycler();
    if (name == "earth-mars-earth-stay-total") return double_rendezvous_total_time(0.17);
    if (name == "earth-mars-earth-rendezvous-elliptic") return earth_mars_earth_rendezvous_elliptic();
    if (name == "earth-mars-rendezvous-rate") return earth_mars_rendezvous_rate(rendezvous_rate_bound);
    throw_input_error("problem", fmt::format("'{}'", name), fmt::format("one of {}", fmt::join(problem_names(), ", ")));
}

} // namespace ocpaudit::optimizer
