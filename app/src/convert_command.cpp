#include "convert_command.hpp"
#include "output_file.hpp"

#include "ocpaudit/cases/load_case.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/importers/solution_reader.hpp"
#include "ocpaudit/importers/solution_writer.hpp"

#include <iostream>
#include <optional>

namespace ocpaudit::app {

CLI::App* add_convert_command(CLI::App& app, convert_options& o)
{
    CLI::App* c = app.add_subcommand(
        "convert", "Write a solution file (HDF5 version 1, MAT of GPOPS-II or DIDO, CSV) as a format version 1 file, "
                   "the same numbers.");
    c->add_option("IN", o.input, "Solution file, recognised by its signature.")->required();
    c->add_option("OUT", o.output, "The version 1 HDF5 file to write (replaced if it exists).")->required();
    c->add_option("--case", o.case_file, "Case file: the model, parameters and cost a MAT or CSV file lacks.");
    c->add_option("--read-timeout", o.read_timeout, "Seconds the sandboxed reader may take.")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    c->add_option("--max-nodes", o.max_nodes, "Largest number of nodes per phase.")
        ->capture_default_str()
        ->check(CLI::Range(2L, 1'000'000L));
    add_problem_options(*c, o.problem);
    return c;
}

int run_convert(const convert_options& o)
{
    try {
        std::optional<case_definition> the_case;
        if (!o.case_file.empty()) the_case = load_case(o.case_file);
        read_limits limits;
        limits.timeout_seconds = o.read_timeout;
        limits.max_nodes = o.max_nodes;
        // NOTE: read_solution validates, so only a solution that satisfies
        // docs/solution-format.md is written; the writer adds nothing of its own.
        const solution sol =
            read_solution(o.input, limits, make_problem(o.problem, the_case ? &*the_case : nullptr, o.case_file));
        // NOTE: through a temporary file: OUT is the whole file or untouched.
        write_output_with("OUT", o.output, [&](const std::string& temporary) { write_solution(temporary, sol); });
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
