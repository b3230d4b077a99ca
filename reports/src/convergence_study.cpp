#include "ocpaudit/reports/convergence_study.hpp"

#include "ocpaudit/core/input_error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ocpaudit {

namespace {

/// Least squares y = a + b x; the RMS of the residuals.
rate_fit line_fit(const std::vector<double>& x, const std::vector<double>& y)
{
    const auto m = static_cast<double>(x.size());
    double sx = 0.0, sy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sx += x[i];
        sy += y[i];
    }
    const double mx = sx / m, my = sy / m;
    double sxx = 0.0, sxy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
    }
    if (!(sxx > 0.0)) throw std::invalid_argument("a rate fit needs two distinct N");
    const double b = sxy / sxx, a = my - b * mx;
    double ss = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) ss += std::pow(y[i] - (a + b * x[i]), 2);
    return {.rate = -b, .log_constant = a, .rms_residual = std::sqrt(ss / m), .points = x.size()};
}

std::vector<double> logs(const std::vector<double>& v, const char* what)
{
    std::vector<double> out;
    for (double x : v) {
        if (!(x > 0.0) || !std::isfinite(x)) throw std::invalid_argument(fmt::format("{}: a non-positive value", what));
        out.push_back(std::log(x));
    }
    return out;
}

// NOTE: a floor is where an error stops falling: the noise of a floor spans a
// few times its level (measured: the optimizer's flyby at N = 24..40 holds
// feasibility between 2.8e-11 and 5.5e-11; its rendezvous, whose control
// switches the polynomials do not resolve, stalls between 1.9e-4 and 6.9e-4 at
// N = 32..60), while a file still converging lies
// orders of magnitude above the finest ones. A later error 10x below says "still
// falling"; within 10x, with one at or above, says "the floor".
constexpr double floor_factor = 10.0;

/// The index from which @p e has reached its floor (see floor_factor), or
/// e.size() when it has none: e_j is the floor's first point when a later error
/// is >= e_j and none is below e_j / floor_factor.
std::size_t floor_start(const std::vector<double>& e)
{
    for (std::size_t j = 0; j + 1 < e.size(); ++j) {
        bool rises = false, falls = false;
        for (std::size_t i = j + 1; i < e.size(); ++i) {
            rises = rises || e[i] >= e[j];
            falls = falls || e[i] < e[j] / floor_factor;
        }
        if (rises && !falls) return j;
    }
    return e.size();
}

// NOTE: a residual below 1e-12 in log e is rounding (the logs of errors of
// 1e-16 .. 1 are O(10), their double rounding 1e-15): both fits are then exact.
constexpr double exact_residual = 1e-12;

convergence_series make_series(std::string quantity, std::string unit, const std::vector<double>& n,
                               const std::vector<double>& values)
{
    convergence_series s;
    s.quantity = std::move(quantity);
    s.unit = std::move(unit);
    std::size_t dropped = 0;
    for (std::size_t i = 0; i < n.size(); ++i) {
        if (std::isfinite(values[i]) && values[i] > 0.0) {
            s.nodes.push_back(n[i]);
            s.values.push_back(values[i]);
        } else {
            ++dropped;
        }
    }
    if (dropped) s.note = fmt::format("{} point(s) without a finite positive value left out; ", dropped);
    if (s.nodes.size() < 2) {
        s.note += "fewer than two points: no rate";
        return s;
    }
    s.fitted = s.nodes.size();
    const std::size_t floor = floor_start(s.values);
    if (floor < s.nodes.size()) {
        s.floor_from = s.nodes[floor];
        s.floor = s.values[floor];
        // NOTE: a floor from the first point is an error that never fell: every point is fitted (the rate says so).
        if (floor >= 1) s.fitted = floor + 1;
        s.note += fmt::format("a floor of {:.3g} from N = {} (no later file 10x below it: a tolerance or a stall); ",
                              s.floor, *s.floor_from);
    }
    const std::vector<double> n_fit(s.nodes.begin(), s.nodes.begin() + static_cast<std::ptrdiff_t>(s.fitted));
    const std::vector<double> e_fit(s.values.begin(), s.values.begin() + static_cast<std::ptrdiff_t>(s.fitted));
    s.spectral = fit_spectral(n_fit, e_fit);
    s.algebraic = fit_algebraic(n_fit, e_fit);
    if (s.fitted < s.nodes.size())
        s.note += fmt::format("rates fitted over N = {} to {}; ", n_fit.front(), n_fit.back());
    if (s.fitted == 2) {
        s.better = "undecided";
        s.note += "two points: a two-point estimate, both fits exact, the data cannot tell them apart";
    } else if (s.spectral->rms_residual < exact_residual && s.algebraic->rms_residual < exact_residual) {
        s.better = "undecided";
        s.note += "both fits exact";
    } else {
        s.better = s.spectral->rms_residual <= s.algebraic->rms_residual ? "spectral" : "algebraic";
        s.note += fmt::format("{} points; the smaller residual decides", s.fitted);
    }
    return s;
}

} // namespace

rate_fit fit_spectral(const std::vector<double>& n, const std::vector<double>& e)
{
    if (n.size() != e.size() || n.size() < 2) throw std::invalid_argument("a rate fit needs two points or more");
    return line_fit(n, logs(e, "fit_spectral"));
}

rate_fit fit_algebraic(const std::vector<double>& n, const std::vector<double>& e)
{
    if (n.size() != e.size() || n.size() < 2) throw std::invalid_argument("a rate fit needs two points or more");
    return line_fit(logs(n, "fit_algebraic: N"), logs(e, "fit_algebraic"));
}

convergence_study make_convergence_study(std::vector<convergence_point> points)
{
    if (points.size() < 2) throw std::invalid_argument("a convergence study needs two files or more");
    std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.nodes < b.nodes; });
    for (std::size_t i = 1; i < points.size(); ++i)
        if (points[i].nodes == points[i - 1].nodes)
            throw std::invalid_argument(fmt::format("{} and {} have the same N = {}", points[i - 1].input_file,
                                                    points[i].input_file, points[i].nodes));
    convergence_study s;
    s.points = std::move(points);
    std::vector<double> n, feas, spread, steer;
    for (const auto& p : s.points) {
        n.push_back(static_cast<double>(p.nodes));
        feas.push_back(p.feasibility);
        spread.push_back(p.hamiltonian_spread);
        steer.push_back(p.steering_law);
    }
    const auto unit = [](const std::string& u) { return u.empty() ? std::string("-") : u; };
    const auto& first = s.points.front();
    s.series.push_back(make_series("feasibility", unit(first.feasibility_unit), n, feas));
    s.series.push_back(make_series("hamiltonian_spread", unit(first.hamiltonian_spread_unit), n, spread));
    s.series.push_back(make_series("steering_law", unit(first.steering_law_unit), n, steer));
    const auto& finest = s.points.back();
    if (s.points.size() >= 3) {
        std::vector<double> nn(n.begin(), n.end() - 1), dtf, dx;
        for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
            dtf.push_back(std::abs(s.points[i].tf - finest.tf));
            double m = 0.0;
            for (std::size_t j = 0; j < finest.final_state.size() && j < s.points[i].final_state.size(); ++j)
                m = std::max(m, std::abs(s.points[i].final_state[j] - finest.final_state[j]));
            dx.push_back(m);
        }
        s.series.push_back(make_series("tf change from the finest", "TU", nn, dtf));
        s.series.push_back(make_series("final state change from the finest", "canonical, max over states", nn, dx));
    } else {
        s.notes.push_back("two files: every rate is a two-point estimate (both fits pass through both points); a "
                          "third N would tell spectral from algebraic convergence");
    }

    const auto& primary = s.series.front();
    const auto& a = s.points[s.points.size() - 2];
    const auto& b = finest;
    if (primary.floor_from && primary.fitted == primary.nodes.size()) {
        s.tf_limit.method = fmt::format("no limit: the feasibility error does not fall with N (its floor, {:.3g}, from "
                                        "the first file)",
                                        primary.floor);
    } else if (primary.floor_from) {
        double spread = 0.0;
        for (const auto& p : s.points)
            if (static_cast<double>(p.nodes) >= *primary.floor_from) spread = std::max(spread, std::abs(p.tf - b.tf));
        s.tf_limit.available = true;
        s.tf_limit.spectral = s.tf_limit.algebraic = s.tf_limit.value = b.tf;
        s.tf_limit.method = fmt::format(
            "the finest file's tf: the feasibility error stops falling from N = {1} ({0:.3g}; a tolerance or a "
            "stall), so no rate extrapolates the files from there on; their tf lie within {2:.3g} TU of the "
            "finest, which bounds what the study knows of the limit",
            primary.floor, *primary.floor_from, spread);
    } else if (primary.spectral && primary.spectral->rate > 0.0 && primary.algebraic->rate > 0.0) {
        const auto extrapolate = [&](double r) { return (b.tf - r * a.tf) / (1.0 - r); };
        const double r_spectral = std::exp(-primary.spectral->rate * static_cast<double>(b.nodes - a.nodes));
        const double r_algebraic =
            std::pow(static_cast<double>(a.nodes) / static_cast<double>(b.nodes), primary.algebraic->rate);
        s.tf_limit.available = true;
        s.tf_limit.spectral = extrapolate(r_spectral);
        s.tf_limit.algebraic = extrapolate(r_algebraic);
        const bool algebraic = primary.better == "algebraic";
        s.tf_limit.value = algebraic ? s.tf_limit.algebraic : s.tf_limit.spectral;
        s.tf_limit.method = fmt::format(
            "{} of the two finest files (N = {}, {}) at the feasibility error's {} rate {} = {:.6g}{}; assumes tf "
            "converges at that rate",
            algebraic ? "Richardson extrapolation" : "extrapolation by the spectral fit", a.nodes, b.nodes,
            algebraic ? "algebraic" : "spectral", algebraic ? "p" : "k",
            algebraic ? primary.algebraic->rate : primary.spectral->rate,
            primary.better == "undecided" ? " (the fits are undecided; spectral, what a pseudospectral method on a "
                                            "smooth problem should show)"
                                          : "");
    } else {
        s.tf_limit.method = "no limit: the feasibility error does not fall with N (no positive rate)";
    }
    return s;
}

} // namespace ocpaudit
