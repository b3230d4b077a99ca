#include "plot_collection.hpp"

#include "ocpaudit/checks/checks.hpp"
#include "ocpaudit/core/orbit.hpp"
#include "ocpaudit/propagator/interpolant.hpp"
#include "ocpaudit/propagator/propagate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

namespace ocpaudit::detail {

namespace {

std::span<const double> row_of(const Eigen::MatrixXd& m, Eigen::Index i, std::vector<double>& buffer)
{
    buffer.resize(static_cast<std::size_t>(m.cols()));
    for (Eigen::Index j = 0; j < m.cols(); ++j) buffer[static_cast<std::size_t>(j)] = m(i, j);
    return buffer;
}

plot_matrix rows_of(const Eigen::MatrixXd& m)
{
    plot_matrix out(static_cast<std::size_t>(m.rows()));
    for (Eigen::Index i = 0; i < m.rows(); ++i) out[static_cast<std::size_t>(i)].assign(m.row(i).begin(), m.row(i).end());
    return out;
}

plot_matrix positions_of(const model& m, const plot_matrix& states)
{
    plot_matrix out;
    out.reserve(states.size());
    for (const auto& x : states) {
        if (std::any_of(x.begin(), x.end(), [](double v) { return !std::isfinite(v); })) {
            out.push_back(std::vector<double>(3, std::nan("")));
            continue;
        }
        const cartesian_state c = m.to_cartesian(x);
        out.push_back({c.position.x(), c.position.y(), c.position.z()});
    }
    return out;
}

/// The node times and, for a phase of fewer than plot_samples_per_phase nodes,
/// a uniform grid between them, so the path has at most that many times.
std::vector<double> sample_times(const phase& ph)
{
    std::vector<double> times(ph.time.data(), ph.time.data() + ph.time.size());
    const auto nodes = times.size();
    if (nodes >= 2 && nodes < plot_samples_per_phase) {
        const std::size_t extra = plot_samples_per_phase - nodes;
        const double t0 = ph.t0(), tf = ph.tf();
        for (std::size_t k = 1; k <= extra; ++k)
            times.push_back(t0 + (tf - t0) * static_cast<double>(k) / static_cast<double>(extra + 1));
        std::sort(times.begin(), times.end());
        times.erase(std::unique(times.begin(), times.end()), times.end());
    }
    return times;
}

} // namespace

plot_section collect_plot_data(const solution& checked, const model& m, const audit_report& report,
                               const integrator_settings& reference, const std::vector<body>& bodies)
{
    const auto& caps = m.capabilities();
    plot_section out;
    out.control_names = m.control_names();
    out.costate_names = m.costate_names();
    out.state_units = caps.state_units;
    out.control_units = caps.control_units;
    out.control_lower.resize(static_cast<std::size_t>(m.nu()));
    out.control_upper.resize(static_cast<std::size_t>(m.nu()));
    m.control_bounds(out.control_lower, out.control_upper);
    out.control_periods = caps.control_periods;
    out.geometry = caps.geometry;
    const double F = running_cost(checked.cost);
    const auto integ = make_integrator(reference);
    std::vector<double> x, u, l;
    for (std::size_t p = 0; p < checked.phases.size(); ++p) {
        const phase& ph = checked.phases[p];
        plot_phase pp;
        pp.phase = static_cast<int>(p);
        pp.name = ph.name;
        pp.time.assign(ph.time.data(), ph.time.data() + ph.time.size());
        pp.states = rows_of(ph.states);
        pp.controls = rows_of(ph.controls);
        if (p < report.costates.size()) pp.costates_source = to_string(report.costates[p]);
        if (ph.costates) {
            double largest = 0.0;
            std::vector<second_order_node> second;
            for (Eigen::Index i = 0; i < ph.nodes(); ++i) {
                const auto xi = row_of(ph.states, i, x);
                const auto ui = row_of(ph.controls, i, u);
                const auto li = row_of(*ph.costates, i, l);
                std::vector<double> law(static_cast<std::size_t>(m.nu()));
                m.optimal_control(xi, li, law);
                pp.steering_controls.push_back(std::move(law));
                pp.hamiltonian.push_back(m.hamiltonian(xi, ui, li, F));
                if (!caps.control_enters_linearly) {
                    second.push_back(second_order_at_node(m, xi, ui, li));
                    largest = std::max(largest, second.back().largest_entry);
                }
            }
            pp.hamiltonian_scale = hamiltonian_scale(ph, m, F);
            pp.costates = rows_of(*ph.costates);
            // NOTE: the polynomial the steering interpolant reads (per interval
            // of the phase's representation), between the nodes.
            const phase_polynomial lambda(ph, *ph.costates);
            pp.costate_times = sample_times(ph);
            std::vector<double> row(static_cast<std::size_t>(ph.costates->cols()));
            for (const double t : pp.costate_times) {
                lambda.evaluate(t, row);
                pp.costate_curve.push_back(row);
            }
            for (const auto& s : second)
                pp.second_order.push_back(s.interior ? s.smallest / std::max(largest, std::numeric_limits<double>::min())
                                                     : std::nan(""));
        }
        if (out.geometry) pp.node_positions = positions_of(m, pp.states);
        const std::vector<double> times = sample_times(ph);
        for (const auto& r : report.propagations) {
            if (r.phase != pp.phase || r.integrator.kind != reference.kind) continue;
            plot_path path;
            path.interpolant = to_string(r.interpolant);
            path.integrator = to_string(r.integrator.kind);
            path.node_states = rows_of(r.states);
            // NOTE: the interpolant is rebuilt as run_audit built it for this record
            // (same kind, same phase of the solution the checks read), so the sampled
            // path passes through the record's node states up to the integrator's tolerance.
            const auto controls = make_control_interpolant(r.interpolant, ph, m);
            phase_propagation flown = propagate_states_at(m, ph, *controls, *integ, times);
            path.success = flown.success;
            path.message = flown.message;
            path.time = times;
            path.states = rows_of(flown.states);
            if (out.geometry) path.positions = positions_of(m, path.states);
            pp.paths.push_back(std::move(path));
        }
        out.phases.push_back(std::move(pp));
    }
    for (std::size_t k = 0; k < checked.knots.size() && k < checked.phases.size(); ++k)
        out.knots.push_back({k, to_string(checked.knots[k].kind), checked.knots[k].body, checked.phases[k].tf()});
    if (out.geometry)
        for (const body& b : bodies) {
            plot_body pb{b.name, {}};
            for (std::size_t k = 0; k < plot_orbit_samples; ++k) {
                const double nu = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(plot_orbit_samples - 1);
                const auto r = state_at_true_anomaly(b, nu).position;
                pb.orbit.push_back({r.x(), r.y(), r.z()});
            }
            out.bodies.push_back(std::move(pb));
        }
    return out;
}

} // namespace ocpaudit::detail
