#include "ocpaudit/mission/chained_drift.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace ocpaudit {

namespace {

constexpr const char* check_name = "chained:final_drift";

check_result inconclusive(std::string detail)
{
    check_result r;
    r.name = check_name;
    r.status = check_status::inconclusive;
    r.value = std::numeric_limits<double>::quiet_NaN();
    r.unit = "canonical";
    r.where = "last node of the last phase";
    r.detail = std::move(detail);
    return r;
}

/// The contribution (phase or knot) largest in component @p i.
struct blame {
    std::string what;
    double size = -1.0;
};

void consider(blame& b, const std::vector<Eigen::VectorXd>& contributions, Eigen::Index i, const char* kind)
{
    for (std::size_t k = 0; k < contributions.size(); ++k)
        if (std::abs(contributions[k](i)) > b.size)
            b = {fmt::format("{} {}", kind, k), std::abs(contributions[k](i))};
}

} // namespace

check_result check_chained_drift(const model& m, const solution& sol, const miss_attribution* attribution,
                                 const integrator_settings& integrator, const chained_drift_tolerances& tolerances,
                                 const std::string& reason)
{
    if (!attribution) return inconclusive("no chained propagation with the file's jumps: " + reason);
    const miss_attribution& a = *attribution;
    if (!a.success) return inconclusive("the final drift could not be attributed: " + a.message);
    const Eigen::Index nx = m.nx();
    const auto& names = m.state_names();
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(nx);

    // Every tolerance carried to the end through its gain.
    Eigen::VectorXd integrators = Eigen::VectorXd::Zero(nx), allowance = Eigen::VectorXd::Zero(nx);
    for (std::size_t k = 0; k < sol.phases.size(); ++k) {
        const phase& ph = sol.phases[k];
        const Eigen::VectorXd tau =
            (ph.states.row(ph.nodes() - 1).transpose().cwiseAbs() * integrator.rel_tol).array() + integrator.abs_tol;
        const Eigen::MatrixXd gain = a.phase_gain[k].cwiseAbs();
        integrators += gain * tau;
        allowance += gain * ones * tolerances.phase;
    }
    for (const auto& h : a.knot_gain) allowance += h.cwiseAbs() * ones * tolerances.knot;
    integrators *= chained_drift_integrator_factor;
    allowance += integrators;

    // The component where the drift is largest against its allowance.
    Eigen::Index state = 0;
    double worst = -1.0;
    for (Eigen::Index i = 0; i < nx; ++i) {
        const double ratio = a.actual(i) == 0.0 ? 0.0 : std::abs(a.actual(i)) / allowance(i);
        if (ratio > worst) worst = ratio, state = i;
    }
    blame b;
    consider(b, a.phase_contributions, state, "phase");
    consider(b, a.knot_contributions, state, "knot");
    const double drift = a.actual.cwiseAbs().maxCoeff();
    Eigen::Index remainder_state = 0;
    const double unexplained = (a.actual - a.predicted).cwiseAbs().maxCoeff(&remainder_state);
    const double explainable = integrators.maxCoeff() + chained_drift_linearity * drift;

    check_result r;
    r.name = check_name;
    r.unit = "canonical";
    r.value = std::abs(a.actual(state));
    r.threshold = allowance(state);
    const std::string& name = names.at(static_cast<std::size_t>(state));
    r.where = fmt::format("last node of phase {}, state {}", sol.phases.size() - 1, name);
    const std::string account = fmt::format(
        "largest contribution in {}: {} ({:.3g}); first-order remainder {:.3g} (state {}); the allowance carries the "
        "feasibility threshold {:.3g} per phase, the knot tolerance {:.3g} per knot and the integrators' ({:.3g} of "
        "it)",
        name, b.what, b.size, unexplained, names.at(static_cast<std::size_t>(remainder_state)), tolerances.phase,
        tolerances.knot, integrators(state));
    if (!(unexplained <= explainable)) {
        // NOTE: before the threshold: with the account this wrong, the blame is too.
        r.status = check_status::inconclusive;
        r.detail = fmt::format("the first-order attribution leaves {:.3g} of the drift {:.3g} unexplained (above "
                               "{:.3g}: the integrators' part of the allowance plus {:g} of the drift); ",
                               unexplained, drift, explainable, chained_drift_linearity)
                   + account;
    } else if (!(r.value <= r.threshold)) {
        r.status = check_status::fail;
        r.where += ", blamed on " + b.what;
        r.detail = "the phases' and knots' errors combine at the end into more than their tolerances allow; " + account;
    } else {
        r.status = check_status::pass;
        r.detail = account;
    }
    return r;
}

} // namespace ocpaudit
