#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string_view>

#include "commands.hpp"
#include "jamdem/analysis/state_analysis.hpp"
#include "jamdem/io/analysis_report.hpp"
#include "jamdem/io/lammps_data.hpp"
#include "jamdem/io/lammps_dump.hpp"
#include "jamdem/io/text_file.hpp"
#include "jamdem/protocol/bidisperse.hpp"

namespace jamdem::cli {

namespace {

struct AnalyzeOptions {
    std::vector<std::string> files;
    std::string frame = "all";
    std::string json;
    bool branch = false;
    double density = 2000.0;
    Material material;
    StateAnalysisOptions analysis;
};

struct Frame {
    std::string file;
    std::int64_t timestep = 0;
    Snapshot snapshot;
};

// A LAMMPS dump starts with an "ITEM:" line; anything else is read as a LAMMPS data file.
bool is_dump(const std::string& path) {
    const std::string text = read_maybe_gzipped(path);
    const auto first = text.find_first_not_of(" \t\r\n");
    return first != std::string::npos && std::string_view(text).substr(first, 5) == "ITEM:";
}

std::vector<Frame> read_frames(const AnalyzeOptions& options) {
    std::vector<Frame> frames;
    for (const std::string& path : options.files) {
        if (is_dump(path)) {
            for (DumpFrame& f : read_lammps_dump(path, {options.density})) {
                frames.push_back({path, f.timestep, std::move(f.snapshot)});
            }
        } else {
            frames.push_back({path, 0, read_lammps_data(path)});
        }
    }
    return frames;
}

void check(const AnalyzeOptions& o) {
    const StateAnalysisOptions& a = o.analysis;
    if (!(std::isfinite(a.threshold) && a.threshold >= 0.0)) {
        throw InputError(fmt::format("--threshold = {} must be a finite overlap ≥ 0 [m]",
                                     a.threshold));
    }
    if (!(o.material.stiffness > 0.0 && std::isfinite(o.material.stiffness))) {
        throw InputError(fmt::format("--stiffness = {} must be > 0 [N/m]", o.material.stiffness));
    }
    if (!(o.material.damping >= 0.0 && std::isfinite(o.material.damping))) {
        throw InputError(fmt::format("--damping = {} must be ≥ 0 [kg/s]", o.material.damping));
    }
    if (!(a.large_diameter >= 0.0 && std::isfinite(a.large_diameter))) {
        throw InputError(fmt::format("--large-diameter = {} must be > 0 [m] (0: twice the "
                                     "largest radius)", a.large_diameter));
    }
    if (!(o.density > 0.0 && std::isfinite(o.density))) {
        throw InputError(fmt::format("--density = {} must be > 0 [kg/m^3]", o.density));
    }
}

// The frames --frame selects: all, or the one with index K among all frames read.
std::vector<std::size_t> selected(const std::string& frame, std::size_t count) {
    std::vector<std::size_t> out;
    if (frame == "all") {
        for (std::size_t k = 0; k < count; ++k) out.push_back(k);
        return out;
    }
    std::size_t k = 0;
    std::size_t used = 0;
    try {
        k = std::stoul(frame, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != frame.size() || k >= count) {
        throw InputError(fmt::format("--frame = {} must be 'all' or an index in [0, {}]", frame,
                                     count - 1));
    }
    return {k};
}

void run_analyze(const AnalyzeOptions& options) {
    check(options);
    const std::vector<Frame> frames = read_frames(options);
    int species = 1;
    for (const Frame& f : frames) species = std::max(species, species_count(f.snapshot.particles));
    // Masses only enter the model through a restitution coefficient, which analyze does not set.
    const ContactModel model =
        make_contact_model(options.material, std::vector<double>(static_cast<std::size_t>(species), 1.0));

    nlohmann::json json_frames = nlohmann::json::array();
    std::vector<BranchState> branch;
    BranchOptions branch_options;
    for (std::size_t k : selected(options.frame, frames.size())) {
        const Frame& f = frames[k];
        const StateAnalysis state = analyze_state(f.snapshot, model, options.analysis);
        fmt::print("frame {} ({}, timestep {}):\n{}", k, f.file, f.timestep, format_state(state));
        nlohmann::json entry = to_json(state);
        entry["frame"] = k;
        entry["file"] = f.file;
        entry["timestep"] = f.timestep;
        json_frames.push_back(std::move(entry));
        branch.push_back(branch_state(state));
        if (state.network.size() > 1) branch_options.small_particles = state.network[1].particles;
    }

    nlohmann::json summary = {{"files", options.files}, {"frames", json_frames}};
    if (options.branch) {
        std::sort(branch.begin(), branch.end(),
                  [](const BranchState& a, const BranchState& b) { return a.phi < b.phi; });
        for (std::size_t k = 1; k < branch.size(); ++k) {
            if (!(branch[k].phi > branch[k - 1].phi)) {
                throw InputError(fmt::format("--branch: two frames have the same phi = {}; a "
                                             "branch needs distinct packing fractions",
                                             branch[k].phi));
            }
        }
        const BranchAnalysis result = analyze_branch(branch, branch_options);
        fmt::print("branch of {} states:\n{}", branch.size(), format_branch(result));
        summary["branch"] = to_json(result);
    }
    if (!options.json.empty()) write_atomically(options.json, summary.dump(2) + "\n");
}

}  // namespace

void add_analyze(CLI::App& app) {
    auto options = std::make_shared<AnalyzeOptions>();
    CLI::App* command = app.add_subcommand(
        "analyze", "contacts, partial contact numbers, rattlers, pressure and energies of the "
                   "states in LAMMPS dump or data files; with --branch, phi_J and phi_J^c");
    command->add_option("files", options->files, "LAMMPS dump (frames) or data files, gz or plain")
        ->required();
    command->add_option("--frame", options->frame,
                        "'all' or the index K of one frame among all frames read")
        ->capture_default_str();
    command->add_option("--json", options->json, "also write the results to this JSON file");
    command->add_flag("--branch", options->branch,
                      "treat the frames as one decompression branch: phi_J, phi_J^c");
    command->add_option("--threshold", options->analysis.threshold,
                        "a contact needs overlap > this [m]")
        ->capture_default_str();
    command->add_option("--stiffness", options->material.stiffness,
                        "k_n [N/m] of the linear spring, for forces and p d_L/k_n")
        ->capture_default_str();
    command->add_option("--damping", options->material.damping,
                        "γ_n [kg/s] of the dashpot (enters the pressure through velocities)")
        ->capture_default_str();
    command->add_option("--large-diameter", options->analysis.large_diameter,
                        "d_L [m] for p d_L/k_n (default: twice the largest radius)");
    command->add_option("--density", options->density,
                        "ρ [kg/m^3] for masses of dump files without a mass column")
        ->capture_default_str();
    command->callback([options] { run_analyze(*options); });
}

}  // namespace jamdem::cli
