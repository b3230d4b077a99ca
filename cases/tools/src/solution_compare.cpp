#include "ocpaudit/case_tools/solution_compare.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace ocpaudit::case_tools {

namespace {

dataset_difference compare_matrix(std::string name, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
    dataset_difference d{std::move(name)};
    if (a.rows() != b.rows() || a.cols() != b.cols()) {
        d.same_shape = false;
        return d;
    }
    for (Eigen::Index i = 0; i < a.rows(); ++i)
        for (Eigen::Index j = 0; j < a.cols(); ++j) {
            const double e = std::abs(a(i, j) - b(i, j));
            // NOTE: a NaN difference (either side NaN) counts as infinitely far.
            const double v = std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
            if (v > d.max_abs || d.row < 0) {
                d.max_abs = v;
                d.row = static_cast<long>(i);
                d.column = static_cast<long>(j);
            }
        }
    return d;
}

template <class T>
dataset_difference compare_optional(std::string name, const std::optional<T>& a, const std::optional<T>& b)
{
    if (a.has_value() != b.has_value()) {
        dataset_difference d{std::move(name)};
        d.same_shape = false;
        return d;
    }
    if (!a) return dataset_difference{std::move(name)};
    return compare_matrix(std::move(name), Eigen::MatrixXd(*a), Eigen::MatrixXd(*b));
}

} // namespace

double solution_difference::max_abs() const
{
    double m = 0.0;
    for (const auto& d : datasets) m = std::max(m, d.same_shape ? d.max_abs : std::numeric_limits<double>::infinity());
    return m;
}

bool solution_difference::within(double tolerance) const
{
    if (!same_layout) return false;
    for (const auto& d : datasets)
        if (!d.same_shape || !(d.max_abs <= tolerance)) return false;
    return true;
}

solution_difference compare_solutions(const solution& reference, const solution& candidate)
{
    solution_difference out;
    auto note = [&](const std::string& what) {
        out.same_layout = false;
        if (!out.layout_note.empty()) out.layout_note += "; ";
        out.layout_note += what;
    };
    if (reference.model != candidate.model) note(fmt::format("model {} vs {}", reference.model, candidate.model));
    if (reference.cost != candidate.cost) note("cost differs");
    if (reference.phases.size() != candidate.phases.size()) note("phase count differs");
    for (const auto& [name, value] : reference.parameters) {
        const auto it = candidate.parameters.find(name);
        if (it == candidate.parameters.end()) {
            note(fmt::format("parameter {} missing", name));
            continue;
        }
        out.datasets.push_back(compare_matrix(fmt::format("/parameters@{}", name), Eigen::MatrixXd::Constant(1, 1, value),
                                              Eigen::MatrixXd::Constant(1, 1, it->second)));
    }
    if (reference.parameters.size() != candidate.parameters.size()) note("parameter count differs");
    for (const auto& [name, value] : reference.static_parameters) {
        const auto it = candidate.static_parameters.find(name);
        if (it == candidate.static_parameters.end()) {
            note(fmt::format("static parameter {} missing", name));
            continue;
        }
        out.datasets.push_back(compare_matrix(fmt::format("/static_parameters@{}", name),
                                              Eigen::MatrixXd::Constant(1, 1, value),
                                              Eigen::MatrixXd::Constant(1, 1, it->second)));
    }
    if (reference.static_parameters.size() != candidate.static_parameters.size())
        note("static parameter count differs");
    const std::size_t phases = std::min(reference.phases.size(), candidate.phases.size());
    for (std::size_t k = 0; k < phases; ++k) {
        const phase& a = reference.phases[k];
        const phase& b = candidate.phases[k];
        const std::string p = fmt::format("/phases/{}/", k);
        out.datasets.push_back(compare_matrix(p + "time", a.time, b.time));
        out.datasets.push_back(compare_matrix(p + "states", a.states, b.states));
        out.datasets.push_back(compare_matrix(p + "controls", a.controls, b.controls));
        out.datasets.push_back(compare_optional(p + "costates", a.costates, b.costates));
        out.datasets.push_back(compare_optional(p + "hamiltonian", a.hamiltonian, b.hamiltonian));
    }
    return out;
}

} // namespace ocpaudit::case_tools
