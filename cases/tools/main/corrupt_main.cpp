// ocpaudit_corrupt <in.h5> <corruption> <out.h5>
// Writes a copy of a solution file with one deliberate defect (corruption.hpp).

#include "ocpaudit/core/command_line.hpp"
#include "ocpaudit/core/input_error.hpp"
#include "ocpaudit/core/run_tool.hpp"
#include "ocpaudit/case_tools/corruption.hpp"
#include "ocpaudit/importers/solution_reader.hpp"
#include "ocpaudit/importers/solution_writer.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>


namespace tools = ocpaudit::case_tools;

int main(int argc, char** argv)
{
    CLI::App app{"Writes a corrupted copy of a solution file"};
    std::string input, name, output;
    std::vector<std::string> names;
    std::string help = "One of:";
    for (const auto& c : tools::corruptions()) {
        names.emplace_back(c.name);
        help += fmt::format("\n  {}: {}", c.name, c.description);
    }
    app.add_option("input", input, "Solution file to read")->required();
    app.add_option("corruption", name, help)->required()->check(CLI::IsMember(names));
    app.add_option("output", output, "Corrupted copy to write")->required();
    if (const auto stop = ocpaudit::parse_command_line(app, argc, argv)) return *stop;
    return ocpaudit::run_tool([&] {
        const tools::corruption& c = tools::find_corruption(name);
        ocpaudit::solution sol = ocpaudit::read_solution_in_process(input);
        c.apply(sol);
        sol.producer += fmt::format(" [corrupted by ocpaudit_corrupt: {}: {}]", c.name, c.description);
        ocpaudit::write_solution(output, sol);
        fmt::print("wrote {} ({} of {})\n", output, c.name, input);
        return 0;
    });
}
