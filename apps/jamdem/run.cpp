#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "commands.hpp"
#include "describe.hpp"
#include "jamdem/io/analysis_report.hpp"
#include "jamdem/io/config.hpp"
#include "jamdem/protocol/run.hpp"

namespace jamdem::cli {

namespace {

struct RunOptions {
    std::string config_path;
    std::vector<std::string> overrides;
    std::string output;
    bool quiet = false;
};

std::string clock(double seconds) {
    if (seconds < 0.0 || !std::isfinite(seconds)) return "?";
    const auto s = static_cast<long>(seconds);
    return fmt::format("{}:{:02d}:{:02d}", s / 3600, static_cast<int>(s / 60 % 60),
                       static_cast<int>(s % 60));
}

void run_command(const RunOptions& options) {
    std::vector<std::string> overrides = options.overrides;
    if (!options.output.empty()) overrides.push_back("output.directory=" + options.output);
    const RunConfig config = read_config(options.config_path, overrides);
    const ResolvedRun resolved = resolve_run(config);

    const bool terminal = !options.quiet && isatty(fileno(stderr)) != 0;
    fmt::print("jamdem run: output {}\n{}", config.output.directory, describe_system(config, resolved));
    std::fflush(stdout);
    const auto progress = [terminal](const RunProgress& p) {
        if (!terminal) return;
        fmt::print(stderr, "\r{:<18} φ = {:.4f}  {:>9.0f} steps/s  states {:>4}  ETA {}   ",
                   p.phase, p.phi, p.steps_per_second, p.states, clock(p.eta_seconds));
        std::fflush(stderr);
    };
    const RunOutcome outcome = execute_run(config, progress);
    if (terminal) fmt::print(stderr, "\n");
    if (outcome.already_complete) {
        fmt::print("run in {} is already complete ({} static states)\n", config.output.directory,
                   outcome.states.size());
        fmt::print("{}", format_branch(outcome.branch));
        return;
    }
    std::size_t converged = 0;
    std::string unconverged;
    for (const auto& s : outcome.states) {
        if (s.converged) {
            ++converged;
        } else {
            unconverged += fmt::format("{}{:.4f}", unconverged.empty() ? "" : ", ", s.phi);
        }
    }
    fmt::print("{} {} static states ({} converged) in {}; results in {}/\n",
               outcome.resumed ? "resumed and finished:" : "finished:", outcome.states.size(),
               converged, clock(outcome.wall_seconds), config.output.directory);
    // A state stopped at the step limit is not a static state: near φ_J^c its n_S is too high
    // (docs/results.md), and the branch analysis reads it as one all the same.
    if (converged < outcome.states.size()) {
        fmt::print(stderr,
                   "warning: {} static states stopped at relaxation.max_steps = {} before "
                   "converging (phi = {}): their contacts and n_L, n_S are not those of a "
                   "static state; raise relaxation.max_steps\n",
                   outcome.states.size() - converged, config.relaxation.max_steps, unconverged);
    }
    fmt::print("{}", format_branch(outcome.branch));
}

}  // namespace

void add_run(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    CLI::App* command = app.add_subcommand(
        "run", "one packing: random start, compression to phi_max, decompression with static "
               "states; resumes an interrupted run in the same directory");
    command->add_option("config", options->config_path,
                        "TOML file (docs/config.md); none = the paper's defaults");
    command->add_option("--set", options->overrides, "override a key: section.key=value")
        ->take_all();
    command->add_option("--output,-o", options->output, "run directory (output.directory)");
    command->add_flag("--quiet,-q", options->quiet, "no progress line");
    command->callback([options] { run_command(*options); });
}

}  // namespace jamdem::cli
