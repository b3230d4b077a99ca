// The rate fits and the extrapolated limit of a convergence study
// (reports/convergence_study.hpp) on synthetic error sequences whose rate and
// limit are known in closed form:
//   e_N = C exp(-k N)  =>  log e = log C - k N     : fit_spectral must give k back
//   e_N = C N^-p       =>  log e = log C - p log N : fit_algebraic must give p back
//   tf_N = L + D exp(-k N) with the primary error at the same k: the limit is L.

#include "ocpaudit/reports/convergence_study.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ocpaudit {
namespace {

// NOTE: the fits are least squares on log e of exact sequences: the rate comes
// back to the rounding of the logs (|log e| < 60, each rounded to 1e-16 relative,
// so ~1e-14 absolute, divided by the spread of N or log N, >= 1). 1e-10 leaves
// four orders of room and still fails any wrong formula.
constexpr double rate_tolerance = 1e-10;
// NOTE: the extrapolated limit of an exact sequence: (tf2 - r tf1) / (1 - r) with
// 1 - r ~ 1 costs a few ulp of tf ~ 3-7 TU (ulp ~ 1e-15): 1e-12 TU is a thousand of them.
constexpr double limit_tolerance = 1e-12;
// NOTE: the wrong model's residual over N = 10..60: exp(-kN) against a power of N
// (or the reverse) misses by O(1) in log e; 0.1 says "clearly not exact".
constexpr double wrong_model_residual = 0.1;

std::vector<double> nodes() { return {10, 16, 24, 40, 60}; }

convergence_point point(long n, double feasibility, double tf = 2.0)
{
    convergence_point p;
    p.input_file = "N" + std::to_string(n) + ".h5";
    p.nodes = n;
    p.verdict = "pass";
    p.tf = tf;
    p.final_state = {1.5, 2.0};
    p.feasibility = feasibility;
    p.hamiltonian_spread = 1e-3 * feasibility;
    p.steering_law = std::nan("");
    return p;
}

TEST(convergence_fit, a_spectral_sequence_gives_its_k_back)
{
    const double c = 3.0, k = 0.35;
    std::vector<double> e;
    for (double n : nodes()) e.push_back(c * std::exp(-k * n));
    const rate_fit f = fit_spectral(nodes(), e);
    EXPECT_NEAR(f.rate, k, rate_tolerance) << "e_N = C exp(-k N)";
    EXPECT_NEAR(f.log_constant, std::log(c), rate_tolerance);
    EXPECT_LT(f.rms_residual, rate_tolerance) << "an exact sequence fits exactly";
    EXPECT_GT(fit_algebraic(nodes(), e).rms_residual, wrong_model_residual) << "exp(-kN) is no power of N over N = 10..60";
}

TEST(convergence_fit, an_algebraic_sequence_gives_its_p_back)
{
    const double c = 0.7, p = 3.5;
    std::vector<double> e;
    for (double n : nodes()) e.push_back(c * std::pow(n, -p));
    const rate_fit f = fit_algebraic(nodes(), e);
    EXPECT_NEAR(f.rate, p, rate_tolerance) << "e_N = C N^-p";
    EXPECT_NEAR(f.log_constant, std::log(c), rate_tolerance);
    EXPECT_LT(f.rms_residual, rate_tolerance);
    EXPECT_GT(fit_spectral(nodes(), e).rms_residual, wrong_model_residual);
}

TEST(convergence_fit, too_few_or_repeated_points_or_a_non_positive_error_are_refused)
{
    EXPECT_THROW((void)fit_spectral({10}, {1e-3}), std::invalid_argument);
    EXPECT_THROW((void)fit_spectral({10, 10}, {1e-3, 1e-4}), std::invalid_argument);
    EXPECT_THROW((void)fit_algebraic({10, 20}, {1e-3, 0.0}), std::invalid_argument);
}

TEST(convergence_study, the_better_fit_is_named_and_the_limit_of_tf_comes_back)
{
    const double k = 0.3, limit = 2.849379217, d = 0.01;
    std::vector<convergence_point> points;
    // NOTE: given out of order; the study sorts them by N.
    for (const double n : {40.0, 10.0, 24.0, 16.0})
        points.push_back(point(static_cast<long>(n), 1e-2 * std::exp(-k * n), limit + d * std::exp(-k * n)));
    const convergence_study s = make_convergence_study(points);
    ASSERT_EQ(s.points.size(), 4u);
    EXPECT_EQ(s.points.front().nodes, 10);
    const auto& feasibility = s.series.front();
    EXPECT_EQ(feasibility.quantity, "feasibility");
    ASSERT_TRUE(feasibility.spectral);
    EXPECT_NEAR(feasibility.spectral->rate, k, rate_tolerance);
    EXPECT_EQ(feasibility.better, "spectral");
    ASSERT_TRUE(s.tf_limit.available);
    // tf - L = 1e-2 exp(-0.3 N) shares the rate: the extrapolation is exact but for rounding.
    EXPECT_NEAR(s.tf_limit.value, limit, limit_tolerance) << s.tf_limit.method;
    EXPECT_NE(s.tf_limit.method.find("spectral"), std::string::npos);
    // With 3 files or more the changes from the finest file are series too.
    EXPECT_EQ(s.series.size(), 5u);
}

TEST(convergence_study, an_algebraic_study_extrapolates_by_richardson)
{
    const double p = 4.0, limit = 7.0;
    std::vector<convergence_point> points;
    for (const double n : {10.0, 20.0, 40.0}) points.push_back(point(static_cast<long>(n), std::pow(n, -p), limit + std::pow(n, -p)));
    const convergence_study s = make_convergence_study(points);
    EXPECT_EQ(s.series.front().better, "algebraic");
    EXPECT_NEAR(s.series.front().algebraic->rate, p, rate_tolerance);
    // tf - 7 = N^-4 exactly, the Richardson formula's own model.
    EXPECT_NEAR(s.tf_limit.value, limit, limit_tolerance);
    EXPECT_NE(s.tf_limit.method.find("Richardson"), std::string::npos);
}

TEST(convergence_study, two_files_are_a_two_point_estimate_and_say_so)
{
    const convergence_study s = make_convergence_study({point(16, 2e-10), point(40, 2.6e-11)});
    const auto& f = s.series.front();
    EXPECT_EQ(f.better, "undecided");
    EXPECT_NE(f.note.find("two-point estimate"), std::string::npos);
    ASSERT_FALSE(s.notes.empty());
    EXPECT_NE(s.notes.front().find("two-point estimate"), std::string::npos);
    // The steering errors are all NaN here (skipped checks): no rate, said so.
    EXPECT_FALSE(s.series.at(2).spectral);
    EXPECT_NE(s.series.at(2).note.find("fewer than two points"), std::string::npos);
    EXPECT_DOUBLE_EQ(s.tf_limit.value, 2.0) << "equal tf extrapolate to themselves";
}

// A spectral error that falls to a floor and then wanders within it (as the
// optimizer's flyby at N = 24..40, 2.8e-11 to 5.5e-11): what a file shows is
// max(discretisation, floor). The rate must come from the points up to the
// floor, the floor must be named with its first N, and tf is not extrapolated by
// a rate the floor's files do not have.
TEST(convergence_study, an_error_at_its_floor_is_fitted_only_up_to_it)
{
    const double k = 0.5, c = 1e-3, floor = 3e-11;
    const std::vector<double> n{10, 14, 18, 22, 26, 30, 36, 40, 44};
    const std::vector<double> wander{1.0, 1.9, 1.4}; // the floor's noise, within 2x
    std::vector<convergence_point> points;
    for (std::size_t i = 0; i < n.size(); ++i) {
        const double e = std::max(c * std::exp(-k * n[i]), i >= 6 ? floor * wander[i - 6] : 0.0);
        points.push_back(point(static_cast<long>(n[i]), e, 2.5 + e));
    }
    // NOTE: c exp(-0.5 N) is 3.1e-10 at N = 30 and 1.5e-11 at N = 36: the floor's first point is N = 36.
    const convergence_study s = make_convergence_study(points);
    const auto& f = s.series.front();
    ASSERT_TRUE(f.floor_from);
    EXPECT_EQ(*f.floor_from, 36.0);
    EXPECT_DOUBLE_EQ(f.floor, floor);
    EXPECT_EQ(f.fitted, 7u) << "N = 10 .. 30 and the floor's first point";
    ASSERT_TRUE(f.spectral);
    // NOTE: the floor's first point sits log(2) above the line (3e-11 against
    // 1.5e-11), which tilts the least squares over N = 10..36 by 0.69 * 13.7 /
    // 500 = 0.019 per node (measured: 0.481): 5 % of k covers it; a fit through
    // the whole floor gives 0.376 and fails.
    EXPECT_NEAR(f.spectral->rate, k, 0.05 * k);
    EXPECT_NE(f.note.find("floor of 3e-11 from N = 36"), std::string::npos) << f.note;
    EXPECT_NE(f.note.find("rates fitted over N = 10 to 36"), std::string::npos) << f.note;
    ASSERT_TRUE(s.tf_limit.available);
    EXPECT_DOUBLE_EQ(s.tf_limit.value, s.points.back().tf) << s.tf_limit.method;
    EXPECT_NE(s.tf_limit.method.find("stops falling from N = 36"), std::string::npos) << s.tf_limit.method;
}

// Oracle of no floor: an error falling steadily, however slowly (k = 0.02, a
// factor 0.82 per step), never rises, so every point is fitted and k comes back.
TEST(convergence_study, a_slow_steady_fall_is_no_floor)
{
    const double k = 0.02;
    std::vector<convergence_point> points;
    for (const double n : {10.0, 20.0, 30.0, 40.0, 50.0})
        points.push_back(point(static_cast<long>(n), 1e-4 * std::exp(-k * n)));
    const convergence_study s = make_convergence_study(points);
    const auto& f = s.series.front();
    EXPECT_FALSE(f.floor_from);
    EXPECT_EQ(f.fitted, 5u);
    EXPECT_NEAR(f.spectral->rate, k, rate_tolerance);
}

// An error that never falls has its floor from the first point: everything is
// fitted (the rate is not positive) and tf is not extrapolated.
TEST(convergence_study, an_error_that_never_falls_is_fitted_whole)
{
    const convergence_study s =
        make_convergence_study({point(10, 2e-6), point(20, 3e-6), point(30, 2.5e-6), point(40, 2.2e-6)});
    const auto& f = s.series.front();
    ASSERT_TRUE(f.floor_from);
    EXPECT_EQ(*f.floor_from, 10.0);
    EXPECT_EQ(f.fitted, 4u);
    EXPECT_FALSE(s.tf_limit.available) << s.tf_limit.method;
}

TEST(convergence_study, a_repeated_n_is_refused)
{
    EXPECT_THROW((void)make_convergence_study({point(16, 1e-3), point(16, 1e-4)}), std::invalid_argument);
    EXPECT_THROW((void)make_convergence_study({point(16, 1e-3)}), std::invalid_argument);
}

TEST(convergence_study, the_json_format_carries_the_fits_and_the_limit)
{
    convergence_study s = make_convergence_study({point(16, 2e-10), point(40, 2.6e-11)});
    s.state_names = {"a", "b"};
    s.state_units = {"DU", "rad"};
    const auto j = nlohmann::json::parse(render_convergence("json", s));
    EXPECT_EQ(j.at("points").size(), 2u);
    EXPECT_EQ(j.at("points")[0].at("final_state").at("b"), 2.0);
    EXPECT_EQ(j.at("series")[0].at("spectral").at("rate"), s.series[0].spectral->rate) << "bit for bit";
    EXPECT_TRUE(j.at("tf_limit").at("available").get<bool>());
    EXPECT_TRUE(j.at("series")[2].at("spectral").is_null());
}

} // namespace
} // namespace ocpaudit
