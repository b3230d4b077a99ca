#include "check_command.hpp"
#include "converge_command.hpp"
#include "convert_command.hpp"
#include "report_command.hpp"
#include "ocpaudit/core/command_line.hpp"
#include "ocpaudit/version.hpp"

#include <fmt/format.h>

#include <iostream>

int main(int argc, char** argv)
{
    CLI::App app{"ocpaudit: re-propagates an optimal-control solution and checks its feasibility and optimality.\n"
                 "Exit status: 0 every check passed, 1 a check failed or was inconclusive, 2 usage or input error.",
                 "ocpaudit"};
    app.set_version_flag("--version", std::string(ocpaudit::version));
    app.require_subcommand(1);
    ocpaudit::app::check_options options;
    CLI::App* check = ocpaudit::app::add_check_command(app, options);
    ocpaudit::app::convert_options convert_options;
    CLI::App* convert = ocpaudit::app::add_convert_command(app, convert_options);
    ocpaudit::app::report_options report_options;
    CLI::App* report = ocpaudit::app::add_report_command(app, report_options);
    ocpaudit::app::converge_options converge_options;
    CLI::App* converge = ocpaudit::app::add_converge_command(app, converge_options);
    if (const auto stop = ocpaudit::parse_command_line(app, argc, argv)) return *stop;
    if (check->parsed()) return ocpaudit::app::run_check(options);
    if (convert->parsed()) return ocpaudit::app::run_convert(convert_options);
    if (report->parsed()) return ocpaudit::app::run_report(report_options);
    if (converge->parsed()) return ocpaudit::app::run_converge(converge_options);
    return 2;
}
