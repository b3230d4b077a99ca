// ocpaudit_optimize <problem> --nodes N --output FILE [--tol T] [--print-level L]
// Solves a minimum-time transfer by the Legendre pseudospectral method with IPOPT
// and writes the solution (format version 1) with covector-mapped costates.

#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/units.hpp"
#include "ocpaudit/importers/solution_writer.hpp"
#include "ocpaudit/optimizer/pseudospectral.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <exception>
#include <limits>

int main(int argc, char** argv)
{
    namespace opt = ocpaudit::optimizer;
    CLI::App app{"Legendre pseudospectral optimizer (IPOPT) for the bundled minimum-time transfers"};
    std::string problem, output;
    opt::ps_settings settings;
    app.add_option("problem", problem, fmt::format("One of {}", fmt::join(opt::transfer_names(), ", ")))->required();
    app.add_option("--nodes", settings.nodes, "LGL nodes")->check(CLI::Range(3, 400));
    app.add_option("--output", output, "Solution file to write")->required();
    app.add_option("--tol", settings.tolerance, "IPOPT tol")->check(CLI::PositiveNumber);
    app.add_option("--constr-viol-tol", settings.constraint_tolerance, "IPOPT constr_viol_tol")
        ->check(CLI::PositiveNumber);
    app.add_option("--lbfgs-history", settings.lbfgs_history, "IPOPT limited_memory_max_history")
        ->check(CLI::Range(1, 1000));
    app.add_option("--print-level", settings.print_level, "IPOPT print_level")->check(CLI::Range(0, 12));
    double guess_alpha = std::numeric_limits<double>::quiet_NaN();
    app.add_option("--guess-alpha", guess_alpha, "Constant control guess (rad); default: the problem's");
    CLI11_PARSE(app, argc, argv);
    try {
        auto transfer = opt::transfer_by_name(problem);
        if (!std::isnan(guess_alpha)) transfer.guess_control.setConstant(guess_alpha);
        const auto r = opt::solve_pseudospectral(transfer, settings);
        fmt::print("{} N={}: {} after {} iterations in {:.3f} s\n", problem, settings.nodes, r.status, r.iterations,
                   r.seconds);
        if (r.time.size() == 0) return 1;
        const auto& l0 = r.costates.row(0);
        fmt::print("tf = {:.10f} TU = {:.6f} years, theta(tf) = {:.6f} rad, max constraint violation {:.2e}\n", r.tf,
                   ocpaudit::units::tu_to_years(r.tf), r.states(r.states.rows() - 1, 1), r.max_defect);
        fmt::print("lambda(0) = ({:.6f}, {:.6f}, {:.6f}, {:.6f}), H in [{:.3e}, {:.3e}]\n", l0(0), l0(1), l0(2),
                   l0(3), r.hamiltonian.minCoeff(), r.hamiltonian.maxCoeff());
        if (!r.converged) return 1;
        ocpaudit::write_solution(output, opt::to_solution(transfer, settings, r));
        return 0;
    } catch (const ocpaudit::input_error& e) {
        fmt::print(stderr, "error: {}\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        fmt::print(stderr, "error: {}\n", e.what());
        return 3;
    }
}
