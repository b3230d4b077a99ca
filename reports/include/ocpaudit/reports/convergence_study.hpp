#pragma once
/// @file
/// A convergence study (`ocpaudit converge`): the audits of one problem at
/// increasing node counts N (or mesh refinements), the final time, final state,
/// feasibility, H spread and steering-law error of each, the observed rate of each
/// error against N under two models, and the extrapolated limit of the final time.
///
/// Rates, for an error sequence e_N > 0 (least squares in log e):
///   spectral:  log e = c - k N      (k per node; e falls by e^-k per added node)
///   algebraic: log e = c - p log N  (order p; e ~ N^-p)
/// each with the RMS of its residuals in log e; the better fit is the smaller
/// residual, undecided when both are exact (two points, or a residual below
/// 1e-12 each). An error that stops falling has reached a floor: from the first
/// N whose error some later file's equals or exceeds while none falls 10x below
/// it. Either a tolerance (the NLP's, the integrators') or a stall (a solution
/// the polynomials do not resolve, e.g. a control switch inside a phase); the
/// study cannot tell which and says both. The fits then use the points up to
/// that N, and the floor is reported apart.
/// The limit of tf assumes tf converges at the rate of the study's
/// primary error (feasibility: the propagation's departure from the nodes, the
/// discretisation error the audit measures) and extrapolates the two finest files
/// with it: tf_inf = (tf_2 - r tf_1) / (1 - r), r = e^{-k (N_2 - N_1)} (spectral)
/// or (N_1 / N_2)^p (algebraic, Richardson extrapolation).
///
/// Formats by name: "text", "json", "html"; a new one is one file
/// src/convergence_<format>_renderer.cpp defining
/// `std::string render_convergence_<format>(const convergence_study&)` and one line
/// in src/convergence_renderer_registry.cpp.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ocpaudit {

/// One file of the study, from its audit.
struct convergence_point {
    std::string input_file;
    long nodes = 0;           ///< over every phase
    std::string verdict;
    double tf = 0.0;          ///< the last phase's final time, TU
    std::vector<double> final_state; ///< the last node of the last phase, canonical units
    double feasibility = 0.0; ///< the check's value (NaN when skipped)
    std::string feasibility_status;
    double hamiltonian_spread = 0.0;
    double steering_law = 0.0; ///< deg
    /// The checks' units (check_result::unit), for the series.
    std::string feasibility_unit;
    std::string hamiltonian_spread_unit;
    std::string steering_law_unit = "deg";
};

/// One least-squares fit of log e.
struct rate_fit {
    double rate = 0.0;         ///< k (spectral) or p (algebraic); > 0 when e falls
    double log_constant = 0.0; ///< c
    double rms_residual = 0.0; ///< RMS of log e - fit over the points
    std::size_t points = 0;
};

/// log e = c - k N over the points (n, e), e > 0. Requires two points or more
/// with distinct n. @throws std::invalid_argument otherwise.
[[nodiscard]] rate_fit fit_spectral(const std::vector<double>& n, const std::vector<double>& e);
/// log e = c - p log N. Same requirements, n > 0.
[[nodiscard]] rate_fit fit_algebraic(const std::vector<double>& n, const std::vector<double>& e);

/// The rates of one quantity against N.
struct convergence_series {
    std::string quantity; ///< e.g. "feasibility"
    std::string unit;
    std::vector<double> nodes;  ///< the N of the points used (finite, positive e)
    std::vector<double> values;
    std::optional<rate_fit> spectral;
    std::optional<rate_fit> algebraic;
    std::string better; ///< "spectral", "algebraic", "undecided" or "" (no fit)
    /// The first N of the floor (see above), when the error reaches one after
    /// falling; the fits use the points up to it (the first `fitted` of nodes).
    std::optional<double> floor_from;
    double floor = 0.0;     ///< the error at floor_from
    std::size_t fitted = 0; ///< points the fits use: all, or those up to floor_from
    std::string note;   ///< e.g. "two points: a two-point estimate, both fits exact"
};

struct convergence_limit {
    bool available = false;
    double spectral = 0.0;  ///< tf_inf with the primary series' spectral rate
    double algebraic = 0.0; ///< tf_inf with its algebraic rate (Richardson)
    /// The one of the better fit (spectral when undecided); the finest file's
    /// tf when the feasibility error has reached a floor (no rate extrapolates
    /// the files beyond it; method states their tf spread about the finest).
    double value = 0.0;
    std::string method;     ///< how value was obtained, in words
};

struct convergence_study {
    std::string model;
    std::string cost;
    std::size_t phases = 0;
    std::string case_file;
    std::vector<std::string> state_names;
    std::vector<std::string> state_units;
    std::vector<convergence_point> points; ///< by increasing N
    /// feasibility (primary), hamiltonian_spread, steering_law, and with three
    /// files or more the changes |tf_N - tf_finest| and max |x_N - x_finest|.
    std::vector<convergence_series> series;
    convergence_limit tf_limit;
    std::vector<std::string> notes;
};

/// The study of @p points (sorted here by N; at least two, distinct N).
/// @throws std::invalid_argument for fewer than two points or a repeated N.
[[nodiscard]] convergence_study make_convergence_study(std::vector<convergence_point> points);

using convergence_renderer_function = std::string (*)(const convergence_study&);

struct convergence_renderer {
    std::string format;
    std::string description;
    convergence_renderer_function render = nullptr;
};

[[nodiscard]] const std::vector<convergence_renderer>& registered_convergence_renderers();

/// @throws input_error naming the known formats.
[[nodiscard]] std::string render_convergence(std::string_view format, const convergence_study& study);

} // namespace ocpaudit
