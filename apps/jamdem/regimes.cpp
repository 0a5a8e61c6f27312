#include <fmt/core.h>

#include "commands.hpp"
#include "describe.hpp"
#include "jamdem/io/config.hpp"

namespace jamdem::cli {

namespace {

struct RegimesOptions {
    std::string config_path;
    std::vector<std::string> overrides;
    std::string particles, size_ratio, x_small, restitution;  // shortcuts for --set
};

}  // namespace

void add_regimes(CLI::App& app) {
    auto options = std::make_shared<RegimesOptions>();
    CLI::App* command = app.add_subcommand(
        "regimes", "print N_L, N_S, each species pair's contact time, restitution or "
                   "'overdamped', and the time step of a run config");
    command->add_option("config", options->config_path, "TOML run config; none = defaults");
    command->add_option("--set", options->overrides, "override a key: section.key=value")
        ->take_all();
    command->add_option("--particles,-n", options->particles, "system.particles");
    command->add_option("--size-ratio", options->size_ratio, "system.size_ratio, δ in (0, 1]");
    command->add_option("--x-small", options->x_small, "system.x_small, X_S in [0, 1]");
    command->add_option("--restitution", options->restitution,
                        "material.restitution: γ_n of every pair from e in (0, 1]");
    command->callback([options] {
        std::vector<std::string> overrides = options->overrides;
        auto shortcut = [&](const std::string& key, const std::string& value) {
            if (!value.empty()) overrides.push_back(key + "=" + value);
        };
        shortcut("system.particles", options->particles);
        shortcut("system.size_ratio", options->size_ratio);
        shortcut("system.x_small", options->x_small);
        shortcut("material.restitution", options->restitution);
        const RunConfig config = read_config(options->config_path, overrides);
        fmt::print("{}", describe_system(config, resolve_run(config)));
    });
}

}  // namespace jamdem::cli
