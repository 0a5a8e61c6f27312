#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <thread>

#include "commands.hpp"
#include "jamdem/io/config.hpp"
#include "jamdem/protocol/sweep.hpp"

namespace jamdem::cli {

namespace {

struct SweepOptions {
    std::string path;
    std::vector<std::string> overrides;
    std::string output;
    int jobs = 0;
    bool quiet = false;
};

void sweep_command(const SweepOptions& options) {
    std::vector<std::string> overrides = options.overrides;
    if (!options.output.empty()) overrides.push_back("sweep.directory=" + options.output);
    const SweepConfig sweep = read_sweep_config(options.path, overrides);
    const std::size_t total = sweep_points(sweep).size();
    const int jobs = options.jobs > 0 ? options.jobs
                                      : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    fmt::print("jamdem sweep: {} points ({} δ × {} X_S × {} seeds, δ = 1 once), {} at a time, "
               "in {}/\n", total, sweep.size_ratios.size(), sweep.x_small.size(),
               sweep.seeds.size(), jobs, sweep.directory);
    std::fflush(stdout);
    const bool terminal = !options.quiet && isatty(fileno(stderr)) != 0;
    const auto progress = [&](const SweepProgress& p) {
        const std::string eta =
            p.eta_seconds < 0 ? "?" : fmt::format("{:.0f} min", std::ceil(p.eta_seconds / 60.0));
        if (terminal) {
            fmt::print(stderr, "\rpoints {}/{}  ETA {}   ", p.done, p.total, eta);
        } else if (!options.quiet) {
            fmt::print("points {}/{} done, ETA {}\n", p.done, p.total, eta);
        }
        std::fflush(stderr);
        std::fflush(stdout);
    };
    const std::vector<PointResult> results = run_sweep(sweep, jobs, progress);
    if (terminal) fmt::print(stderr, "\n");
    fmt::print("{:>6} {:>6} {:>5} {:>8} {:>8} {:>7} {:>7} {:>8}\n", "δ", "X_S", "seed", "φ_J",
               "±", "n_L", "n_S", "φ_J^c");
    for (const PointResult& r : results) {
        fmt::print("{:>6.3f} {:>6.3f} {:>5} {:>8.4f} {:>8.4f} {:>7.3f} {:>7.3f} {:>8}\n",
                   r.point.size_ratio, r.point.x_small, r.point.seed, r.branch.phi_j,
                   r.branch.phi_j_resolution, r.branch.n_large, r.branch.n_small,
                   r.branch.second_transition ? fmt::format("{:.4f}", r.branch.phi_jc) : "-");
    }
    fmt::print("tables: {0}/points.csv, {0}/summary.csv, {0}/furnas.csv\n", sweep.directory);
}

}  // namespace

void add_sweep(CLI::App& app) {
    auto options = std::make_shared<SweepOptions>();
    CLI::App* command = app.add_subcommand(
        "sweep", "one run per (delta, X_S, seed) of a sweep file, in parallel; resumable");
    command->add_option("file", options->path, "sweep TOML file ([sweep] + run sections)")
        ->required();
    command->add_option("--set", options->overrides, "override a key: section.key=value")
        ->take_all();
    command->add_option("--output,-o", options->output, "sweep directory (sweep.directory)");
    command->add_option("--jobs,-j", options->jobs, "points run at once (default: all cores)")
        ->check(CLI::Range(1, 4096));
    command->add_flag("--quiet,-q", options->quiet, "no progress lines");
    command->callback([options] { sweep_command(*options); });
}

}  // namespace jamdem::cli
