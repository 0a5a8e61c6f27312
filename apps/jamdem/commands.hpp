#pragma once
/// The subcommands of the jamdem CLI, one file each. add_*() registers a subcommand and its
/// options; the callback runs it. Errors are thrown (InputError → exit 2).
#include <CLI/CLI.hpp>

namespace jamdem::cli {

void add_regimes(CLI::App& app);
void add_run(CLI::App& app);
void add_sweep(CLI::App& app);
void add_analyze(CLI::App& app);
void add_furnas(CLI::App& app);
void add_branch(CLI::App& app);
void add_config(CLI::App& app);

}  // namespace jamdem::cli
