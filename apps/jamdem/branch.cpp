#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "jamdem/core/error.hpp"
#include "jamdem/io/analysis_report.hpp"
#include "jamdem/io/text_file.hpp"
#include "jamdem/protocol/static_state.hpp"

namespace jamdem::cli {

namespace {

struct BranchCommandOptions {
    std::vector<std::string> files;
    std::string json;
    std::size_t small_particles = 0;
    BranchOptions branch;
};

// N_S of a run: --small-particles, or its summary.json beside states.csv.
std::size_t small_particles(const std::string& states_path, std::size_t given) {
    if (given > 0) return given;
    const auto summary = std::filesystem::path(states_path).parent_path() / "summary.json";
    std::error_code ec;
    if (!std::filesystem::exists(summary, ec)) return 0;
    const auto j = nlohmann::json::parse(read_maybe_gzipped(summary.string()), nullptr, false);
    if (j.is_discarded() || !j.contains("system")) return 0;
    return j["system"].value("small_particles", std::size_t{0});
}

void run_branch(const BranchCommandOptions& options) {
    if (options.branch.window < 1) throw InputError("--window must be ≥ 1");
    if (!(options.branch.concentration >= 0.0 && options.branch.concentration <= 1.0)) {
        throw InputError(fmt::format("--concentration = {} must lie in [0, 1]",
                                     options.branch.concentration));
    }
    nlohmann::json results = nlohmann::json::array();
    for (const std::string& path : options.files) {
        const std::vector<StaticState> states =
            parse_static_state_csv(read_maybe_gzipped(path), path);
        const bool large_present =
            std::any_of(states.begin(), states.end(), [](const StaticState& s) { return s.n_large > 0.0; });
        std::vector<BranchState> branch;
        for (const StaticState& s : states) branch.push_back(branch_state(s, large_present));
        std::sort(branch.begin(), branch.end(),
                  [](const BranchState& a, const BranchState& b) { return a.phi < b.phi; });
        BranchOptions o = options.branch;
        o.small_particles = small_particles(path, options.small_particles);
        const BranchAnalysis result = analyze_branch(branch, o);
        fmt::print("{} ({} states):\n{}", path, branch.size(), format_branch(result));
        results.push_back({{"file", path}, {"branch", to_json(result)}});
    }
    if (!options.json.empty()) write_atomically(options.json, results.dump(2) + "\n");
}

}  // namespace

void add_branch(CLI::App& app) {
    auto options = std::make_shared<BranchCommandOptions>();
    BranchOptions& b = options->branch;
    CLI::App* command = app.add_subcommand(
        "branch", "phi_J and phi_J^c of jamdem states.csv files (run directories), with the "
                  "second-transition criterion's parameters to choose (docs/analysis.md)");
    command->add_option("files", options->files, "states.csv of run directories, gz or plain")
        ->required();
    command->add_option("--window", b.window, "intervals k of the window a jump is compared with")
        ->capture_default_str();
    command->add_option("--concentration", b.concentration,
                        "a second jump holds at least this fraction of its window's rise")
        ->capture_default_str();
    command->add_option("--min-jump", b.min_jump, "and at least this rise of n_S")
        ->capture_default_str();
    command->add_option("--significance", b.significance,
                        "and at least this many binomial standard deviations")
        ->capture_default_str();
    command->add_option("--skip", b.skip_first_intervals,
                        "intervals right above phi_J that belong to the first jump")
        ->capture_default_str();
    command->add_option("--small-particles", options->small_particles,
                        "N_S for the noise (default: from summary.json beside the file)");
    command->add_option("--json", options->json, "also write the results to this JSON file");
    command->callback([options] { run_branch(*options); });
}

}  // namespace jamdem::cli
