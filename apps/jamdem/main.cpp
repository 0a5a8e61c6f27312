#include <fmt/core.h>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "jamdem/core/error.hpp"
#include "jamdem/version.hpp"

int main(int argc, char** argv) {
    CLI::App app{"jamdem: DEM and analysis of jammed bidisperse sphere packings"};
    app.set_version_flag("--version", fmt::format("{} (git {})", jamdem::version, jamdem::git_commit()));
    app.require_subcommand(1);
    jamdem::cli::add_regimes(app);
    jamdem::cli::add_run(app);
    jamdem::cli::add_sweep(app);
    jamdem::cli::add_analyze(app);
    jamdem::cli::add_furnas(app);
    jamdem::cli::add_branch(app);
    jamdem::cli::add_config(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        fmt::print(stderr, "jamdem: error: {} (see jamdem --help)\n", e.what());
        return 2;
    } catch (const jamdem::InputError& e) {
        fmt::print(stderr, "jamdem: error: {}\n", e.what());
        return 2;
    } catch (const jamdem::SimulationError& e) {
        fmt::print(stderr, "jamdem: simulation stopped: {}\n", e.what());
        return 3;
    }
    return 0;
}
