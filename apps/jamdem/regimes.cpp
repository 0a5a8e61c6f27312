#include <fmt/core.h>

#include "commands.hpp"
#include "system_options.hpp"

namespace jamdem::cli {

void add_regimes(CLI::App& app) {
    auto options = std::make_shared<SystemOptions>();
    CLI::App* command = app.add_subcommand(
        "regimes", "print N_L, N_S, each species pair's contact time, restitution or "
                   "'overdamped', and the default time step");
    add_system_options(*command, *options);
    command->callback([options] {
        const Material material = checked_material(*options);
        const SystemSummary summary = summarize_system(options->spec, material);
        fmt::print("{}", describe(summary, options->spec, default_time_step(summary.regimes)));
    });
}

}  // namespace jamdem::cli
