#include <fmt/core.h>

#include "commands.hpp"
#include "jamdem/io/config.hpp"

namespace jamdem::cli {

namespace {

struct ConfigOptions {
    std::string config_path;
    std::vector<std::string> overrides;
    bool list = false;
};

}  // namespace

void add_config(CLI::App& app) {
    auto options = std::make_shared<ConfigOptions>();
    CLI::App* command = app.add_subcommand(
        "config", "print a run config fully resolved (every key, defaults included) as TOML, or "
                  "with --list the table of every key (docs/config.md)");
    command->add_option("config", options->config_path, "TOML run config; none = defaults");
    command->add_option("--set", options->overrides, "override a key: section.key=value")
        ->take_all();
    command->add_flag("--list", options->list,
                      "every key with its default, range, unit and meaning, as a Markdown table");
    command->callback([options] {
        if (options->list) {
            fmt::print("{}", key_table_markdown());
        } else {
            fmt::print("{}", to_toml(read_config(options->config_path, options->overrides)));
        }
    });
}

}  // namespace jamdem::cli
