#include "converge_command.hpp"
#include "output_file.hpp"

#include "progress_meter.hpp"
#include "worker_readers.hpp"

#include "ocpaudit/audit/audit.hpp"
#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/model_registry.hpp"
#include "ocpaudit/reports/convergence_study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

namespace ocpaudit::app {

namespace {

/// What the study needs of one file: its point and its problem.
struct audited_file {
    convergence_point point;
    std::string model;
    std::string cost;
    std::map<std::string, double> parameters;
    std::size_t phases = 0;
    std::vector<std::string> state_names;
    std::vector<std::string> state_units;
    check_result case_check;
    bool has_case_check = false;
};

double check_value(const audit_document& doc, const std::string& name)
{
    const check_result* c = doc.find_check(name);
    return c && c->status != check_status::skipped ? c->value : std::nan("");
}

audited_file audit_one(const std::string& file, const audit_settings& settings, const case_definition* the_case,
                       solution_reader_process& reader)
{
    const solution sol = reader.read(file);
    const auto m = make_model(sol.model, sol.parameters);
    const audit_document doc = audit(sol, *m, the_case, settings);
    audited_file out;
    out.model = sol.model;
    out.cost = doc.solution ? doc.solution->cost : "";
    out.parameters = sol.parameters;
    out.phases = sol.phases.size();
    out.state_names = m->state_names();
    out.state_units = m->capabilities().state_units;
    convergence_point& p = out.point;
    p.input_file = file;
    for (const auto& ph : sol.phases) p.nodes += static_cast<long>(ph.nodes());
    p.verdict = doc.verdict_name();
    const auto& last = sol.phases.back();
    p.tf = last.tf();
    for (Eigen::Index j = 0; j < last.states.cols(); ++j) p.final_state.push_back(last.states(last.nodes() - 1, j));
    p.feasibility = check_value(doc, "feasibility");
    const check_result* f = doc.find_check("feasibility");
    p.feasibility_status = f ? to_string(f->status) : "-";
    p.hamiltonian_spread = check_value(doc, "hamiltonian_spread");
    p.steering_law = check_value(doc, "steering_law");
    const auto unit_of = [&](const char* name) {
        const check_result* c = doc.find_check(name);
        return c ? c->unit : std::string();
    };
    p.feasibility_unit = unit_of("feasibility");
    p.hamiltonian_spread_unit = unit_of("hamiltonian_spread");
    p.steering_law_unit = unit_of("steering_law");
    if (const check_result* c = doc.find_check("case_parameters")) {
        out.case_check = *c;
        out.has_case_check = true;
    }
    return out;
}

std::string parameters_text(const std::map<std::string, double>& p)
{
    std::vector<std::string> parts;
    for (const auto& [k, v] : p) parts.push_back(fmt::format("{} = {}", k, v));
    return fmt::format("{}", fmt::join(parts, ", "));
}

/// @throws input_error naming @p b's file and what differs from @p a's.
void require_same_problem(const audited_file& a, const audited_file& b)
{
    const std::string where = b.point.input_file;
    const std::string first = a.point.input_file;
    if (a.model != b.model)
        throw_input_error(where, fmt::format("model {}", b.model), fmt::format("model {}, as {} (the same problem)", a.model, first));
    if (a.cost != b.cost)
        throw_input_error(where, fmt::format("cost {}", b.cost), fmt::format("cost {}, as {} (the same problem)", a.cost, first));
    if (a.phases != b.phases)
        throw_input_error(where, fmt::format("{} phase(s)", b.phases),
                          fmt::format("{} phase(s), as {} (the same problem)", a.phases, first));
    if (a.parameters != b.parameters)
        throw_input_error(where, fmt::format("parameters {}", parameters_text(b.parameters)),
                          fmt::format("parameters {}, as {} (the same problem)", parameters_text(a.parameters), first));
}


} // namespace

CLI::App* add_converge_command(CLI::App& app, converge_options& o)
{
    CLI::App* c = app.add_subcommand(
        "converge", "One problem at increasing node counts (or mesh refinements): errors and final time against N, "
                    "the observed rate (spectral and algebraic fits), the extrapolated limit of tf.");
    c->add_option("FILE", o.files,
                  "Solution files of the same problem (model, cost, parameters, phase count) at different node "
                  "counts, in any order; two or more.")
        ->required();
    c->add_option("--json", o.json_out, "Also write the study as JSON to this file.");
    c->add_option("--html", o.html_out, "Also write the study as one self-contained HTML page (the plots, the tables).");
    c->add_option("-j,--jobs", o.jobs, "Parallel audits (default: the cores).")->check(CLI::Range(1, 1024));
    add_audit_options(*c, o.audit);
    return c;
}

int run_converge(const converge_options& o)
{
    try {
        if (o.files.size() < 2)
            throw_input_error("converge", fmt::format("{} file", o.files.size()),
                              "two files or more of one problem at different N");
        std::optional<case_definition> the_case;
        if (!o.audit.case_file.empty()) the_case = load_case(o.audit.case_file);
        const audit_settings settings =
            make_settings(o.audit, the_case ? settings_for_case(*the_case) : default_audit_settings());
        const problem_statement problem =
            make_problem(o.audit.problem, the_case ? &*the_case : nullptr, o.audit.case_file);
        std::vector<std::optional<audited_file>> audited(o.files.size());
        const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
        const std::size_t workers = o.jobs > 0 ? static_cast<std::size_t>(o.jobs) : cores;
        worker_readers readers(workers, o.audit, problem);
        for_each_with_progress(o.files.size(), workers, "files audited", [&](std::size_t i, std::size_t worker) {
            audited[i] = audit_one(o.files[i], settings, the_case ? &*the_case : nullptr, readers.of(worker));
        });
        std::vector<convergence_point> points;
        for (const auto& a : audited) {
            require_same_problem(*audited.front(), *a);
            if (a->has_case_check && a->case_check.status == check_status::fail) {
                const auto& c = a->case_check;
                throw_input_error(a->point.input_file,
                                  fmt::format("a problem other than the case's ({})", c.where.empty() ? c.detail : c.where),
                                  fmt::format("the problem of {}", o.audit.case_file));
            }
            points.push_back(a->point);
        }
        for (std::size_t i = 0; i < points.size(); ++i)
            for (std::size_t j = 0; j < i; ++j)
                if (points[i].nodes == points[j].nodes)
                    throw_input_error(points[i].input_file,
                                      fmt::format("N = {} nodes, as {}", points[i].nodes, points[j].input_file),
                                      "files at different node counts");
        convergence_study study = make_convergence_study(std::move(points));
        const auto& first = *audited.front();
        study.model = first.model;
        study.cost = first.cost;
        study.phases = first.phases;
        study.case_file = o.audit.case_file;
        study.state_names = first.state_names;
        study.state_units = first.state_units;
        std::cout << render_convergence("text", study);
        if (!o.json_out.empty()) write_output("--json", o.json_out, render_convergence("json", study));
        if (!o.html_out.empty()) write_output("--html", o.html_out, render_convergence("html", study));
        return 0;
    } catch (const input_error& e) {
        std::cerr << "ocpaudit: input error: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "ocpaudit: error: " << e.what() << '\n';
        return 2;
    }
}

} // namespace ocpaudit::app
