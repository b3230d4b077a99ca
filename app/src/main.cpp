#include "check_command.hpp"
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
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 2; // NOTE: usage errors are exit 2, whatever code CLI11 would pick
    }
    if (check->parsed()) return ocpaudit::app::run_check(options);
    return 2;
}
