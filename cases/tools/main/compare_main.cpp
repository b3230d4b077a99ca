// ocpaudit_compare_solutions <reference.h5> <candidate.h5> --tolerance T
// Number-by-number comparison of two solution files; exit 0 when every dataset
// agrees to T (absolute), 1 otherwise.

#include "ocpaudit/core/command_line.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/run_tool.hpp"
#include "ocpaudit/case_tools/solution_compare.hpp"
#include "ocpaudit/importers/solution_reader.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>


int main(int argc, char** argv)
{
    CLI::App app{"Compares two solution files number by number"};
    std::string reference, candidate;
    double tolerance = 1e-9;
    app.add_option("reference", reference, "The committed file")->required();
    app.add_option("candidate", candidate, "The regenerated file")->required();
    app.add_option("--tolerance", tolerance, "Largest absolute difference accepted")->check(CLI::NonNegativeNumber);
    if (const auto stop = ocpaudit::parse_command_line(app, argc, argv)) return *stop;
    return ocpaudit::run_tool([&] {
        const auto diff = ocpaudit::case_tools::compare_solutions(ocpaudit::read_solution_in_process(reference),
                                                                 ocpaudit::read_solution_in_process(candidate));
        if (!diff.same_layout) fmt::print("layout differs: {}\n", diff.layout_note);
        for (const auto& d : diff.datasets) {
            if (!d.same_shape)
                fmt::print("{:<28} shape differs or missing on one side\n", d.dataset);
            else
                fmt::print("{:<28} max |difference| = {:.3e} at [{}, {}]{}\n", d.dataset, d.max_abs, d.row, d.column,
                           d.max_abs <= tolerance ? "" : "  > tolerance");
        }
        const bool ok = diff.within(tolerance);
        fmt::print("{}: max |difference| {:.3e}, tolerance {:.1e}\n", ok ? "agree" : "DIFFER", diff.max_abs(),
                   tolerance);
        return ok ? 0 : 1;
    });
}
