#include "jamdem/protocol/run_directory.hpp"

#include <sys/resource.h>

#include <chrono>
#include <optional>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "jamdem/core/error.hpp"
#include "jamdem/io/analysis_report.hpp"
#include "jamdem/io/config.hpp"
#include "jamdem/io/config_schema.hpp"
#include "jamdem/io/lammps_data.hpp"
#include "jamdem/io/snapshot_writer.hpp"
#include "jamdem/io/text_file.hpp"
#include "jamdem/version.hpp"

namespace jamdem {

namespace fs = std::filesystem;

namespace {

// A choice key's value as the config file writes it.
std::string key_text(const RunConfig& config, const std::string& full_name) {
    for (const schema::Key& key : schema::keys()) {
        if (key.full_name() == full_name) return std::get<std::string>(key.get(config));
    }
    throw std::logic_error("no config key " + full_name);
}

RunConfig comparable(RunConfig c) {
    // Thread counts and directory do not change results; everything else must match to resume.
    c.output.threads = 0;
    c.dynamics.threads = 0;
    c.dynamics.exchange = Exchange::automatic;
    c.output.directory = RunConfig{}.output.directory;
    return c;
}

// Whether TOML text (a run directory's config.toml or a checkpoint's copy) describes the same
// run as `config`, compared by parsed values, so that a change of the printer or a key added
// since (read back at its default) does not make a directory look foreign.
bool same_run(const std::string& toml_text, const std::string& origin, const RunConfig& config) {
    try {
        return comparable(parse_config(toml_text, origin)) == comparable(config);
    } catch (const InputError&) {
        return false;  // a key this version does not know: another configuration
    }
}

}  // namespace

std::string timeseries_header() {
    return "step,time,phase,phi,pressure,kinetic_energy,potential_energy,contacts,"
           "max_relative_overlap\n";
}

std::string timeseries_row(std::uint64_t step, double time_step, int phase, const Observables& o) {
    return fmt::format("{},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g}\n", step,
                       static_cast<double>(step) * time_step, phase, o.packing_fraction,
                       o.pressure, o.kinetic_energy, o.potential_energy, o.contacts,
                       o.max_relative_overlap);
}

RunDirectory::RunDirectory(const RunConfig& config, const ResolvedRun& resolved)
    : config_(config), resolved_(resolved), dir_(config.output.directory) {}

std::string RunDirectory::path(const std::string& name) const { return (dir_ / name).string(); }

bool RunDirectory::read_finished_run(SavedRun& saved) const {
    std::error_code ec;
    for (const char* name : {"summary.json", "config.toml", "states.csv"}) {
        if (!fs::exists(dir_ / name, ec)) return false;
    }
    const std::string config_path = path("config.toml");
    if (!same_run(read_maybe_gzipped(config_path), config_path, config_)) return false;
    const std::string summary_path = path("summary.json");
    const auto summary = nlohmann::json::parse(read_maybe_gzipped(summary_path), nullptr, false);
    if (summary.is_discarded() || !summary.is_object() || !summary.value("complete", false)) {
        return false;
    }
    const std::string states_path = path("states.csv");
    saved.kind = SavedRun::Kind::finished;
    saved.states = parse_static_state_csv(read_maybe_gzipped(states_path), states_path);
    saved.wall_seconds = summary.value("wall_seconds", 0.0);
    return true;
}

bool RunDirectory::holds_other_run() const {
    std::error_code ec;
    const std::string config_path = path("config.toml");
    return fs::exists(config_path, ec) &&
           !same_run(read_maybe_gzipped(config_path), config_path, config_);
}

void RunDirectory::read_checkpoint(SavedRun& saved) const {
    saved.kind = SavedRun::Kind::checkpoint;
    saved.origin = path("checkpoint.bin");
    saved.checkpoint = decode_checkpoint(read_maybe_gzipped(saved.origin), saved.origin);
    if (!same_run(saved.checkpoint.config, saved.origin, config_)) {
        throw InputError(fmt::format(
            "output.directory = {}: holds a run with a different configuration (see its "
            "config.toml); use another directory or the same configuration to resume",
            dir_.string()));
    }
    // Lengths were checked against the bytes; the arrays must also describe this run's particles,
    // in the simulation's state and in the one the protocol kept.
    const std::size_t n = resolved_.particles();
    auto describes_run = [&](const SimulationState& state) {
        const Particles& p = state.particles;
        bool consistent = p.position.size() == n;
        for (std::size_t size : {p.velocity.size(), p.force.size(), p.radius.size(),
                                 p.inv_mass.size(), p.species.size(), p.tag.size()}) {
            consistent = consistent && size == n;
        }
        for (Species s : p.species) consistent = consistent && s < resolved_.species_mass.size();
        return consistent;
    };
    const Checkpoint& c = saved.checkpoint;
    if (!describes_run(c.simulation) || (c.kept && !describes_run(*c.kept))) {
        throw InputError(saved.origin + ": truncated or corrupt; delete it to start the run afresh");
    }
}

SavedRun RunDirectory::open() {
    // The system's refusals (permissions, a file on the path) are IoErrors naming the reason;
    // a directory that is no run of this configuration is an InputError. Every look inside is
    // taken under the directory's lock, held until the run ends.
    const std::string key = "output.directory = " + dir_.string();
    std::error_code ec;
    const auto io_failed = [&](const char* what) {
        return IoError(fmt::format("{}: cannot {} ({})", key, what, ec.message()));
    };
    const auto holds = [&](const std::string& name) {
        const bool found = fs::exists(dir_ / name, ec);
        if (ec) throw io_failed("inspect");
        return found;
    };
    const bool existed = fs::exists(dir_, ec);
    if (ec) throw io_failed("inspect");
    if (existed && !fs::is_directory(dir_, ec)) {
        throw InputError(key + ": exists and is not a directory; choose another directory");
    }
    fs::create_directories(dir_, ec);
    if (ec) throw io_failed("create");
    const bool had_lock_file = holds("jamdem.lock");
    lock_.emplace(FileLock::try_acquire(path("jamdem.lock"), key));
    const auto refuse = [&] {
        lock_.reset();
        if (!had_lock_file) fs::remove(dir_ / "jamdem.lock", ec);
        return InputError(fmt::format("{}: exists and holds no resumable run of this "
                                      "configuration; choose another directory", key));
    };
    SavedRun saved;
    if (read_finished_run(saved)) return saved;
    if (holds("checkpoint.bin")) {
        read_checkpoint(saved);
        return saved;
    }
    if (holds("config.toml")) {
        // A run killed before its first checkpoint leaves only its config: start it again.
        if (!same_run(read_maybe_gzipped(path("config.toml")), path("config.toml"), config_)) {
            throw refuse();
        }
    } else {
        // Without a config, only what a run writes before it: the lock, snapshots/, temporaries.
        for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec)) {
            const std::string name = it->path().filename().string();
            if (name != "jamdem.lock" && name != "snapshots" &&
                name.find(".tmp.") == std::string::npos) {
                throw refuse();
            }
        }
        if (ec) throw io_failed("list");
    }
    fs::create_directories(dir_ / "snapshots", ec);
    if (ec) throw io_failed("create");
    try {
        write_atomically(path("config.toml"), to_toml(config_));
    } catch (const IoError&) {
        lock_.reset();
        if (!existed) fs::remove_all(dir_, ec);
        throw;
    }
    return saved;
}

void RunDirectory::save_start(const Snapshot& start) {
    write_atomically(path("start.data"), lammps_data_text(start, 0));
}

void RunDirectory::save_snapshot(const StaticState& state, const Snapshot& snapshot,
                                 const StateAnalysis& analysis, std::uint64_t step) {
    const auto every = config_.output.snapshot_every;
    if (every == 0 || state.index % every != 0) return;
    const std::string stem = path(fmt::format("snapshots/state_{:04d}", state.index));
    if (config_.output.snapshot_format == SnapshotFormat::compressed) {
        write_atomically(stem + ".dump.gz", gzip(lammps_dump_text(snapshot, analysis, step)));
        write_atomically(stem + ".vtk", vtk_binary(snapshot, analysis));
        write_atomically(stem + ".data.gz", gzip(lammps_data_text(snapshot, step)));
    } else {
        write_atomically(stem + ".dump", lammps_dump_text(snapshot, analysis, step));
        write_atomically(stem + ".vtk", vtk_text(snapshot, analysis));
        write_atomically(stem + ".data", lammps_data_text(snapshot, step));
    }
}

void RunDirectory::save_checkpoint(Simulation& sim, const ProtocolBlock& protocol,
                                   const std::string& timeseries,
                                   const std::vector<StaticState>& states, Simulation* kept) {
    sim.rebuild_neighbors();
    std::optional<SimulationState> kept_state;
    if (kept) {
        kept->rebuild_neighbors();
        kept_state = kept->state();
    }
    std::string states_csv = static_state_csv_header();
    for (const auto& s : states) states_csv += static_state_csv_row(s);
    write_atomically(path("timeseries.csv"), timeseries);
    write_atomically(path("states.csv"), states_csv);
    const auto start = std::chrono::steady_clock::now();
    checkpoint_bytes_ = write_checkpoint(path("checkpoint.bin"), to_toml(comparable(config_)),
                                         protocol, sim.state(), timeseries, states,
                                         kept_state ? &*kept_state : nullptr);
    checkpoint_seconds_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void RunDirectory::save_summary(const RunSummary& summary, const std::vector<StaticState>& states) {
    nlohmann::ordered_json j;
    j["program"] = "jamdem";
    j["version"] = std::string(version);
    j["git_commit"] = std::string(git_commit());
    j["complete"] = true;
    j["seed"] = config_.system.seed;
    j["system"] = {{"large_particles", resolved_.large},
                   {"small_particles", resolved_.small},
                   {"size_ratio", config_.system.size_ratio},
                   {"x_small_requested", config_.system.x_small},
                   {"x_small", resolved_.x_small}};
    j["time_step"] = resolved_.time_step;
    j["skin"] = resolved_.skin;
    j["reference_contact_time"] = resolved_.reference_contact_time;
    for (const auto& reg : resolved_.regimes) {
        const char* names = "LS";
        j["regimes"].push_back({{"pair", std::string{names[reg.a], names[reg.b]}},
                                {"reduced_mass", reg.reduced_mass},
                                {"damping_over_critical", reg.damping / reg.critical_damping},
                                {"overdamped", reg.overdamped},
                                {"contact_time", reg.contact_time},
                                {"restitution", reg.restitution}});
    }
    j["steps"] = summary.steps;
    j["threads"] = {{"dynamics", simulation_params(config_, resolved_).threads},
                    {"exchange", key_text(config_, "dynamics.exchange")},
                    {"passes_on_copies", summary.passes_on_copies},
                    {"passes_in_place", summary.passes_in_place}};
    std::uint64_t total = 0;
    auto& evaluations = j["force_evaluations"];
    evaluations = nlohmann::ordered_json::object();
    for (const auto& [phase, count] : summary.force_evaluations) {
        evaluations[phase] = count;
        total += count;
    }
    evaluations["total"] = total;
    std::size_t converged = 0;
    for (const auto& s : states) converged += s.converged ? 1 : 0;
    j["static_states"] = {{"count", states.size()}, {"converged", converged}};
    j["jamming"] = to_json(analyze_static_states(states, resolved_.large, resolved_.small));
    j["wall_seconds"] = summary.wall_seconds;
    auto& seconds = j["wall_seconds_by_phase"];
    seconds = nlohmann::ordered_json::object();
    for (const auto& [phase, s] : summary.phase_seconds) seconds[phase] = s;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    j["peak_rss_bytes"] = 1024 * static_cast<std::uint64_t>(usage.ru_maxrss);
    j["checkpoint"] = {{"bytes", checkpoint_bytes_}, {"write_seconds", checkpoint_seconds_}};
    write_atomically(path("summary.json"), j.dump(2) + "\n");
}

}  // namespace jamdem
