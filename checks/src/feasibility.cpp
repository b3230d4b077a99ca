#include "check_helpers.hpp"
#include "ocpaudit/checks/check_registry.hpp"
#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/propagator/chained_propagation.hpp"
#include "ocpaudit/propagator/propagate.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <algorithm>
#include <optional>
#include <set>

namespace ocpaudit {

std::vector<double> restart_step_bounds(const solution& sol, std::size_t index, const integrator_settings& settings)
{
    if (sol.phases.size() < 2) return {};
    return knot_aware_max_steps(sol.phases[index], index > 0, index + 1 < sol.phases.size(), settings, chain_settings{});
}

propagation_record propagate_record(const model& m, const phase& ph, int index, const control_interpolant& controls,
                                    const integrator& integ, std::span<const double> max_steps)
{
    propagation_record rec;
    rec.phase = index;
    rec.integrator = integ.settings();
    rec.interpolant = controls.kind();
    const phase_propagation prop = propagate_states(m, ph, controls, integ, max_steps);
    rec.success = prop.success;
    rec.message = prop.message;
    rec.states = prop.states;
    rec.stats = prop.stats;
    const Eigen::Index nx = ph.states.cols();
    rec.mean_square_error = Eigen::VectorXd::Constant(nx, std::numeric_limits<double>::quiet_NaN());
    rec.max_error = rec.mean_square_error;
    rec.max_error_node = Eigen::VectorXi::Constant(nx, -1);
    if (!prop.success) return rec;
    const Eigen::ArrayXXd err = (prop.states - ph.states).array().abs();
    rec.mean_square_error = err.square().colwise().mean().transpose();
    for (Eigen::Index j = 0; j < nx; ++j) {
        Eigen::Index node = 0;
        rec.max_error(j) = err.col(j).maxCoeff(&node);
        rec.max_error_node(j) = static_cast<int>(node);
    }
    return rec;
}

namespace {

std::string label(const propagation_record& r)
{
    return fmt::format("{}/{}", to_string(r.integrator.kind), to_string(r.interpolant));
}

/// Largest error of one record over its states, with the state index.
double worst(const propagation_record& r, Eigen::Index& state)
{
    return r.max_error.maxCoeff(&state);
}

check_result phase_feasibility(const std::vector<const propagation_record*>& recs,
                               const std::vector<std::string>& names, const audit_thresholds& thr)
{
    check_result res;
    res.name = "feasibility";
    res.threshold = thr.feasibility;
    res.unit = "canonical (DU, rad, DU/TU)";
    std::vector<const propagation_record*> done;
    std::string failed;
    for (const auto* r : recs) {
        if (r->success)
            done.push_back(r);
        else
            failed += fmt::format("{}{}: {}", failed.empty() ? "" : "; ", label(*r), r->message);
    }
    if (done.empty()) {
        res.status = check_status::inconclusive;
        res.value = std::numeric_limits<double>::quiet_NaN();
        res.where = fmt::format("phase {}", recs.empty() ? 0 : recs.front()->phase);
        res.detail = "no integrator completed the propagation: " + failed;
        return res;
    }
    // Reference: the first record that completed. Spread: the largest difference
    // between any two completed propagations, at any node and state.
    const propagation_record& ref = *done.front();
    double spread = 0.0;
    for (std::size_t a = 0; a < done.size(); ++a)
        for (std::size_t b = a + 1; b < done.size(); ++b)
            spread = std::max(spread, (done[a]->states - done[b]->states).cwiseAbs().maxCoeff());
    double min_err = std::numeric_limits<double>::infinity();
    for (const auto* r : done) {
        Eigen::Index s = 0;
        min_err = std::min(min_err, worst(*r, s));
    }
    Eigen::Index state = 0;
    res.value = worst(ref, state);
    res.where = fmt::format("phase {}, node {}, state {}, {}", ref.phase, ref.max_error_node(state),
                            names.at(static_cast<std::size_t>(state)), label(ref));
    res.detail = fmt::format("integrator spread {:.3g} (agreement threshold {:.3g})", spread, thr.integrator_agreement);
    if (min_err > thr.feasibility) {
        // NOTE: every integrator that completed misses by more than the
        // threshold, so their disagreement cannot rescue the solution.
        res.status = check_status::fail;
    } else if (spread > thr.integrator_agreement) {
        res.status = check_status::inconclusive;
        res.detail += "; the integrators disagree by more than the agreement threshold";
    } else if (!failed.empty()) {
        res.status = check_status::inconclusive;
        res.detail += "; failed: " + failed;
    } else {
        res.status = res.value <= thr.feasibility ? check_status::pass : check_status::fail;
    }
    return res;
}

/// The reference integrator's record of phase @p p with @p kind, or nullptr.
const propagation_record* reference_record(const std::vector<propagation_record>& records, int p,
                                           interpolant_kind kind, integrator_kind reference)
{
    for (const auto& r : records)
        if (r.phase == p && r.interpolant == kind && r.integrator.kind == reference) return &r;
    return nullptr;
}

/// Why @p kind cannot be a witness, or empty when it can.
std::string not_a_witness(const feasibility_inputs& in, interpolant_kind kind)
{
    if (in.verdict_chosen && kind != in.verdict) return "not the chosen interpolant";
    // NOTE: the node-value interpolants pass through the file's node controls by
    // construction; the steering one rebuilds the control from the costates and
    // honours the node controls only where the steering law agrees with them.
    if (kind == interpolant_kind::steering && !in.verdict_chosen && !in.steering_agrees)
        return "steering_law fails: the costates rebuild another control";
    return {};
}

std::string figure(const propagation_record& r)
{
    if (!r.success) return "failed";
    Eigen::Index s = 0;
    return fmt::format("{:.3g}", worst(r, s));
}

/// The feasibility of phase @p p judged by its witnesses (check_feasibility).
phase_witness witnessed_phase(const feasibility_inputs& in, int p, const std::vector<std::string>& names,
                              const audit_thresholds& thr)
{
    std::vector<interpolant_kind> kinds{in.verdict};
    for (const auto& r : in.records)
        if (r.phase == p && std::find(kinds.begin(), kinds.end(), r.interpolant) == kinds.end())
            kinds.push_back(r.interpolant);
    const auto all_of = [&](interpolant_kind kind) {
        if (kind != in.verdict) return in.every_integrator(p, kind);
        std::vector<propagation_record> out;
        for (const auto& r : in.records)
            if (r.phase == p && r.interpolant == kind) out.push_back(r);
        return out;
    };
    const auto judge = [&](interpolant_kind kind) {
        const std::vector<propagation_record> recs = all_of(kind);
        std::vector<const propagation_record*> view;
        for (const auto& r : recs) view.push_back(&r);
        return phase_feasibility(view, names, thr);
    };

    // Witnesses in order (the verdict interpolant first): the first that flies
    // within the threshold under the reference integrator and passes under all.
    std::optional<check_result> judged, first_inconclusive;
    std::optional<interpolant_kind> judged_by, inconclusive_by;
    interpolant_kind best_kind = in.verdict;
    double best = std::numeric_limits<double>::infinity();
    bool any_witness = false;
    for (auto kind : kinds) {
        if (!not_a_witness(in, kind).empty()) continue;
        const propagation_record* ref = reference_record(in.records, p, kind, in.reference);
        if (!ref) continue;
        any_witness = true;
        Eigen::Index s = 0;
        const double err = ref->success ? worst(*ref, s) : std::numeric_limits<double>::infinity();
        if (err < best) best = err, best_kind = kind;
        if (!(err <= thr.feasibility)) continue;
        check_result r = judge(kind);
        if (r.status == check_status::pass) {
            judged = std::move(r), judged_by = kind;
            break;
        }
        if (!first_inconclusive && r.status == check_status::inconclusive)
            first_inconclusive = std::move(r), inconclusive_by = kind;
    }
    if (!judged && first_inconclusive) judged = std::move(first_inconclusive), judged_by = inconclusive_by;
    // NOTE: when no witness flies, the verdict's interpolant speaks for the phase
    // if it is a witness (the path the report's other figures were made on), else
    // the witness that misses least.
    if (!judged && any_witness) {
        const interpolant_kind speaker = not_a_witness(in, in.verdict).empty()
                                                 && reference_record(in.records, p, in.verdict, in.reference)
                                             ? in.verdict
                                             : best_kind;
        judged = judge(speaker), judged_by = speaker;
    }
    if (!judged) {
        check_result r;
        r.name = "feasibility";
        r.status = check_status::inconclusive;
        r.value = std::numeric_limits<double>::quiet_NaN();
        r.threshold = thr.feasibility;
        r.unit = "canonical (DU, rad, DU/TU)";
        r.where = fmt::format("phase {}", p);
        r.detail = "no reconstruction consistent with the file's node controls was propagated";
        judged = std::move(r);
    }

    // What the others gave, under the reference integrator.
    std::string others;
    for (auto kind : kinds) {
        if (judged_by && kind == *judged_by) continue;
        const propagation_record* ref = reference_record(in.records, p, kind, in.reference);
        if (!ref) continue;
        const std::string why = not_a_witness(in, kind);
        others += fmt::format("{}{} {}{}", others.empty() ? "" : ", ", to_string(kind), figure(*ref),
                              why.empty() ? "" : " (not a witness: " + why + ")");
    }
    if (!others.empty()) judged->detail += "; the others (reference integrator): " + others;
    return {p, judged_by.value_or(in.verdict), std::move(*judged)};
}

} // namespace

std::vector<phase_witness> feasibility_witnesses(const feasibility_inputs& inputs,
                                                 const std::vector<std::string>& state_names,
                                                 const audit_thresholds& thresholds)
{
    std::set<int> phases;
    for (const auto& r : inputs.records) phases.insert(r.phase);
    std::vector<phase_witness> out;
    for (int index : phases) out.push_back(witnessed_phase(inputs, index, state_names, thresholds));
    return out;
}

check_result check_feasibility(const std::vector<phase_witness>& witnesses, const audit_thresholds& thresholds)
{
    check_result total;
    total.name = "feasibility";
    total.threshold = thresholds.feasibility;
    total.value = std::numeric_limits<double>::quiet_NaN();
    total.detail = "no propagation ran";
    bool have = false;
    for (const auto& w : witnesses) {
        check_result r = w.result;
        // The phase with the worst status, among equals the largest error, is reported.
        if (!have || severity(r.status) > severity(total.status)
            || (r.status == total.status && r.value > total.value))
            total = std::move(r);
        have = true;
    }
    return total;
}

/// The registry entry (check_registry.cpp: CHECK(feasibility)).
check_definition feasibility_check()
{
    using namespace detail;
    return node_check(
        "feasibility", canonical,
        "largest |propagated - node| state error, judged per phase by the first witness (a reconstruction honouring "
        "the node controls: the node-value interpolants, steering where steering_law passes) that flies within it; "
        "inconclusive when the integrators spread by more than integrator_agreement",
        member_threshold("feasibility", &audit_thresholds::feasibility, "DU, rad, DU/TU",
                         "the exact rendezvous extremal at 40 LGL nodes misses by 1.5e-6; a 1e-3 DU error must fail"),
        [](const node_check_context& c) { return check_feasibility(c.witnesses, c.settings.thresholds); },
        {member_threshold("integrator_agreement", &audit_thresholds::integrator_agreement, "DU, rad, DU/TU",
                          "100x below feasibility, so the integrators' own spread (1.1e-8 to 1.3e-8) cannot decide "
                          "a pass")});
}

} // namespace ocpaudit
