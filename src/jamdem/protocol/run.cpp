#include "jamdem/protocol/run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <algorithm>
#include <deque>
#include <filesystem>
#include <future>
#include <numbers>
#include <optional>
#include <nlohmann/json.hpp>
#include <thread>

#include "jamdem/core/error.hpp"
#include "jamdem/io/analysis_report.hpp"
#include "jamdem/io/binary.hpp"
#include "jamdem/io/config.hpp"
#include "jamdem/io/file_lock.hpp"
#include "jamdem/io/lammps_data.hpp"
#include "jamdem/io/snapshot_writer.hpp"
#include "jamdem/io/text_file.hpp"
#include "jamdem/protocol/bidisperse.hpp"
#include "jamdem/protocol/relaxation.hpp"
#include "jamdem/version.hpp"

namespace jamdem {

namespace fs = std::filesystem;

ResolvedRun resolve_run(const RunConfig& config) {
    const SystemConfig& sys = config.system;
    const Material& mat = config.material;
    ResolvedRun r;
    if (sys.large_particles > 0) {
        r.large = sys.large_particles;
        const double per_large = sys.size_ratio >= 1.0 || sys.x_small <= 0.0
                                     ? 0.0
                                     : sys.x_small / (1.0 - sys.x_small) / std::pow(sys.size_ratio, 3);
        r.small = static_cast<std::size_t>(std::llround(static_cast<double>(r.large) * per_large));
    } else {
        const BidisperseCounts c = bidisperse_counts(sys.particles, sys.size_ratio, sys.x_small);
        r.large = c.large;
        r.small = c.small;
    }
    if (r.large + r.small < 2) {
        throw InputError("system.particles: the run needs at least 2 particles");
    }
    r.x_small = small_volume_fraction(r.large, r.small, sys.size_ratio);
    const double large_mass = mat.density * Particles::sphere_volume(mat.large_radius);
    r.species_mass = {r.large > 0 ? large_mass : 0.0,
                      r.small > 0 ? large_mass * std::pow(sys.size_ratio, 3) : 0.0};
    r.model = make_contact_model(mat, r.species_mass);
    r.regimes = pair_regimes(r.model, r.species_mass, mat.drag);
    r.time_step = config.dynamics.time_step > 0.0 ? config.dynamics.time_step
                                                  : default_time_step(r.regimes);
    check_time_step(r.time_step, r.regimes, "dynamics.time_step");
    const double smallest_radius = r.small > 0 ? mat.large_radius * sys.size_ratio : mat.large_radius;
    r.skin = config.dynamics.skin > 0.0 ? config.dynamics.skin : 0.5 * 2.0 * smallest_radius;
    // Regimes are listed large-large first; with no large particles the first row is small-small.
    r.reference_contact_time = r.regimes.front().contact_time;
    r.energy_scale = mat.stiffness * 4.0 * mat.large_radius * mat.large_radius;

    // The densest box must still hold the minimum-image convention of the neighbor search.
    const double solid = static_cast<double>(r.large) * Particles::sphere_volume(mat.large_radius) +
                         static_cast<double>(r.small) *
                             Particles::sphere_volume(mat.large_radius * sys.size_ratio);
    const double side = std::cbrt(solid / config.protocol.phi_max);
    const double needed = 2.0 * (2.0 * (r.large > 0 ? mat.large_radius : smallest_radius) + r.skin);
    if (side <= needed) {
        throw InputError(fmt::format(
            "system.particles: {} large and {} small spheres make a box of {:.3g} large "
            "diameters at protocol.phi_max; at least {:.3g} are needed: use more particles",
            r.large, r.small, side / (2.0 * mat.large_radius), needed / (2.0 * mat.large_radius)));
    }
    return r;
}

namespace {

enum class Phase : std::uint32_t { compress = 0, relax_max = 1, decompress = 2, done = 3 };

const char* phase_name(Phase p) {
    switch (p) {
        case Phase::compress: return "compress";
        case Phase::relax_max: return "relax at phi_max";
        case Phase::decompress: return "decompress";
        case Phase::done: return "done";
    }
    return "?";
}

// Where the branch is; checkpointed as raw bytes.
struct Cursor {
    Phase phase = Phase::compress;
    std::uint64_t phase_steps = 0;       // steps of the current phase or segment so far
    std::uint64_t phase_total = 0;       // steps the current phase or segment takes
    double start_log_length = 0.0;       // ln L_x when the phase or segment began
    double target_log_length = 0.0;      // ln L_x at its end
    std::uint64_t segment = 0;           // decompression segment (quasistatic: index of the
                                         // last state on the grid φ_max − m Δφ), 1-based
    double wall_seconds = 0.0;           // accumulated over sessions
    // Particle force evaluations (steps × N) by phase: the branch's steps, those of the copies
    // relaxed on workers, and those of coarse intervals redone at delta_phi (discarded).
    std::uint64_t compression_evaluations = 0;
    std::uint64_t relaxation_evaluations = 0;  // at φ_max
    std::uint64_t decompression_evaluations = 0;
    std::uint64_t discarded_evaluations = 0;
};
static_assert(std::is_trivially_copyable_v<Cursor>);

// "JAMDCK" and the format's digit: the fields of checkpoint_fields() below, as they are now.
constexpr std::uint64_t kCheckpointMark = 0x4b43444d414a;  // "JAMDCK"
constexpr std::uint64_t kCheckpointFormat = 2;
constexpr std::uint64_t kCheckpointMagic = kCheckpointMark | (('0' + kCheckpointFormat) << 48);

RunConfig comparable(RunConfig c) {
    // Thread counts and directory do not change results; everything else must match to resume.
    c.output.threads = 0;
    c.dynamics.threads = 0;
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

// The checkpoint's fields after its header, listed once for writing (BinaryWriter, const
// state) and reading (BinaryReader).
template <class Io, class State, class Cursor_, class Text, class States>
void checkpoint_fields(Io& io, State& st, Cursor_& cursor, Text& timeseries, States& states) {
    io.field(cursor);
    io.field(st.step_count);
    io.field(st.strain_rate);
    io.field(st.solid_volume);
    io.field(st.box);
    io.field(st.particles.position);
    io.field(st.particles.velocity);
    io.field(st.particles.force);
    io.field(st.particles.radius);
    io.field(st.particles.inv_mass);
    io.field(st.particles.species);
    io.field(st.particles.tag);
    io.field(timeseries);
    io.field(states);
}

std::string timeseries_header() {
    return "step,time,phase,phi,pressure,kinetic_energy,potential_energy,contacts,"
           "max_relative_overlap\n";
}

class Driver {
public:
    Driver(const RunConfig& config, ResolvedRun resolved,
           const std::function<void(const RunProgress&)>& report,
           const std::function<bool()>& cancelled)
        : config_(config), resolved_(std::move(resolved)), report_(report), cancelled_(cancelled),
          dir_(config.output.directory) {
        // Automatic: as many workers as leave each a team of dynamics.threads, so that the
        // branch's team and the relaxing copies' teams do not crowd the cores (more threads
        // than cores make every team wait for descheduled members).
        workers_ = config.output.threads > 0
                       ? config.output.threads
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()) /
                                         params().threads);
        min_radius_ = resolved_.small > 0 ? config.material.large_radius * config.system.size_ratio
                                          : config.material.large_radius;
    }

    RunOutcome execute();

private:
    SimulationParams params() const {
        const int threads = config_.dynamics.threads > 0
                                ? config_.dynamics.threads
                                : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
        return {resolved_.time_step, config_.material.drag, resolved_.skin, threads};
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    void prepare_directory(RunOutcome& outcome);
    /// Reads a finished run back from its summary.json, config.toml and states.csv (what a
    /// results tree keeps); false when they are missing or describe another configuration.
    bool read_finished_run();
    void start_fresh();
    void load_checkpoint();
    void write_checkpoint();
    void write_summary();

    void begin_compression();
    /// Starts decompression segment `segment`; false when its end would fall below φ_end.
    bool begin_segment(std::uint64_t segment);
    void advance_schedule();  // one step of a compression or decompression schedule
    /// Quasistatic protocol: jumps affinely to φ = `phi` and relaxes there by `relaxation`.
    RelaxationResult jump_to(double phi, const RelaxationConfig& relaxation);
    /// φ of decompression state m on the grid φ_max − m Δφ, and the last m above φ_end.
    double grid_phi(std::uint64_t m) const;
    std::uint64_t last_grid_index() const;
    /// Quasistatic decompression with protocol.coarse_delta_phi: one coarse jump from the last
    /// state; where the state changed over it (changes()), the jump is undone
    /// and the interval walked at delta_phi, so that states.csv holds the path actually taken.
    void decompress_coarse_interval();
    /// Whether the state changed from `upper` to `lower` (both on the grid, `lower` below):
    /// n_L or n_S by protocol.refine_fraction_change, or dp/dφ against the interval from
    /// `above` to `upper` (if any) by protocol.refine_slope_change.
    bool changes(const StaticState& upper, const StaticState& lower, const StaticState* above) const;
    const StaticState* state_at(std::uint64_t m) const;  // the state with index m, if any
    // N, without Simulation::particles(): that settles a pending kick and gathers the threads'
    // copies, which count_steps() must not do at every MD step.
    std::uint64_t particle_count() const { return resolved_.large + resolved_.small; }
    /// Adds steps × N force evaluations to the current phase.
    void count_steps(std::uint64_t steps);
    /// What a static state is: the analysis of the relaxed `relaxed` (and its snapshot files).
    StaticState measure_state(const Simulation& relaxed, std::uint64_t index,
                              const RelaxationResult& r) const;
    /// Relaxes a copy of the branch (unless `relaxed` says the branch is already relaxed) and
    /// analyses it on a worker thread.
    void sample_state(std::uint64_t index, std::optional<RelaxationResult> relaxed = {});
    void append_timeseries(const Observables& o);
    /// The progress line; eta_seconds < 0 when unknown.
    void report_progress(double eta_seconds);
    void collect(bool wait_all);
    void take_oldest_pending();
    /// Throws RunCancelled, once the state workers are done, when the cancel hook says so.
    void poll_cancel();
    void after_step();
    void check_health(const Observables& o) const;
    std::vector<BranchState> branch() const;
    BranchOptions branch_options() const;

    const RunConfig& config_;
    ResolvedRun resolved_;
    const std::function<void(const RunProgress&)>& report_;
    const std::function<bool()>& cancelled_;
    fs::path dir_;
    std::optional<FileLock> lock_;  // on dir_/jamdem.lock, from prepare_directory() to the end
    int workers_ = 1;
    double min_radius_ = 0.0;

    std::optional<Simulation> sim_;
    Cursor cursor_;
    std::string timeseries_;
    std::vector<StaticState> states_;
    struct Pending {
        std::future<StaticState> state;
        bool relaxed_on_worker = false;  // its relaxation steps count as the branch's work
    };
    std::deque<Pending> pending_;
    std::chrono::steady_clock::time_point session_start_ = std::chrono::steady_clock::now();
    double session_wall_at_load_ = 0.0;
    std::chrono::steady_clock::time_point last_report_ = session_start_;
    std::uint64_t last_report_step_ = 0;
    std::uint64_t last_checkpoint_step_ = 0;
};

bool Driver::read_finished_run() {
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
    states_ = parse_static_state_csv(read_maybe_gzipped(states_path), states_path);
    cursor_.phase = Phase::done;
    cursor_.wall_seconds = summary.value("wall_seconds", 0.0);
    return true;
}

void Driver::prepare_directory(RunOutcome& outcome) {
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
    if (read_finished_run()) {
        outcome.resumed = true;
        outcome.already_complete = true;
        return;
    }
    if (holds("checkpoint.bin")) {
        load_checkpoint();
        outcome.resumed = true;
        outcome.already_complete = cursor_.phase == Phase::done;
        return;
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
    start_fresh();
}

void Driver::start_fresh() {
    const auto kinds = bidisperse_kinds(resolved_.large, resolved_.small,
                                        config_.system.size_ratio, config_.material);
    Snapshot start = random_packing(kinds, config_.protocol.initial_phi,
                                    config_.protocol.initial_speed, config_.system.seed);
    write_atomically(path("start.data"), lammps_data_text(start, 0));
    sim_.emplace(std::move(start.particles), start.box, resolved_.model, params());
    timeseries_ = timeseries_header();
    begin_compression();
}

void Driver::begin_compression() {
    const ProtocolConfig& p = config_.protocol;
    cursor_.phase = Phase::compress;
    cursor_.phase_steps = 0;
    cursor_.start_log_length = std::log(sim_->box().lengths().x);
    cursor_.target_log_length = cursor_.start_log_length -
                                std::log(p.phi_max / sim_->packing_fraction()) / 3.0;
    const double duration = std::log(p.phi_max / sim_->packing_fraction()) *
                            resolved_.reference_contact_time / p.compression_rate;
    cursor_.phase_total = static_cast<std::uint64_t>(std::ceil(duration / resolved_.time_step));
}

bool Driver::begin_segment(std::uint64_t segment) {
    const ProtocolConfig& p = config_.protocol;
    const double phi_from = p.phi_max - static_cast<double>(segment - 1) * p.delta_phi;
    const double phi_to = p.phi_max - static_cast<double>(segment) * p.delta_phi;
    if (phi_to < p.phi_end - 1e-12) return false;
    cursor_.segment = segment;
    cursor_.phase_steps = 0;
    cursor_.start_log_length = std::log(sim_->box().lengths().x);
    cursor_.target_log_length = cursor_.start_log_length + std::log(phi_from / phi_to) / 3.0;
    const double duration =
        std::log(phi_from / phi_to) * resolved_.reference_contact_time / p.decompression_rate;
    cursor_.phase_total =
        std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(duration / resolved_.time_step)));
    return true;
}

void Driver::advance_schedule() {
    const double x = static_cast<double>(cursor_.phase_steps + 1) /
                     static_cast<double>(cursor_.phase_total);
    const double shape = cursor_.phase == Phase::compress && config_.protocol.ramp == Ramp::cosine
                             ? 0.5 * (1.0 - std::cos(std::numbers::pi * x))
                             : x;
    const double target = cursor_.start_log_length +
                          (cursor_.target_log_length - cursor_.start_log_length) * shape;
    const double strain_rate =
        (target - std::log(sim_->box().lengths().x)) / resolved_.time_step;
    sim_->step(strain_rate);
    ++cursor_.phase_steps;
    count_steps(1);
    after_step();
}

void Driver::count_steps(std::uint64_t steps) {
    const std::uint64_t evaluations = steps * particle_count();
    switch (cursor_.phase) {
        case Phase::compress: cursor_.compression_evaluations += evaluations; break;
        case Phase::relax_max: cursor_.relaxation_evaluations += evaluations; break;
        case Phase::decompress: cursor_.decompression_evaluations += evaluations; break;
        case Phase::done: break;
    }
}

double Driver::grid_phi(std::uint64_t m) const {
    return config_.protocol.phi_max - static_cast<double>(m) * config_.protocol.delta_phi;
}

std::uint64_t Driver::last_grid_index() const {
    std::uint64_t m = 0;
    while (grid_phi(m + 1) >= config_.protocol.phi_end - 1e-12) ++m;
    return m;
}

RelaxationResult Driver::jump_to(double phi, const RelaxationConfig& relaxation) {
    sim_->deform(std::cbrt(sim_->packing_fraction() / phi));
    const RelaxationResult r = relax(*sim_, relaxation, resolved_.energy_scale);
    count_steps(r.steps);
    const Observables& o = r.final;
    check_health(o);
    append_timeseries(o);
    if (report_) report_progress(-1.0);  // relaxation lengths are not known in advance
    poll_cancel();
    return r;
}

void Driver::append_timeseries(const Observables& o) {
    const std::uint64_t step = sim_->step_count();
    timeseries_ += fmt::format("{},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g}\n", step,
                               static_cast<double>(step) * resolved_.time_step,
                               static_cast<int>(cursor_.phase), o.packing_fraction, o.pressure,
                               o.kinetic_energy, o.potential_energy, o.contacts,
                               o.max_relative_overlap);
}

void Driver::report_progress(double eta_seconds) {
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_report_).count();
    RunProgress p;
    p.phase = phase_name(cursor_.phase);
    p.phi = sim_->packing_fraction();
    p.steps_per_second = static_cast<double>(sim_->step_count() - last_report_step_) / since;
    p.states = states_.size() + pending_.size();
    p.eta_seconds = eta_seconds;
    report_(p);
    last_report_ = now;
    last_report_step_ = sim_->step_count();
}

void Driver::after_step() {
    const std::uint64_t step = sim_->step_count();
    const bool series = step % config_.output.timeseries_every == 0;
    const bool health = step % config_.health.check_every == 0;
    if (series || health) {
        const Observables o = sim_->observe();
        check_health(o);
        if (series) append_timeseries(o);
    }
    if (step % config_.output.checkpoint_every == 0) write_checkpoint();
    if (step % 500 == 0) poll_cancel();
    if (report_ && step % 500 == 0) {
        const double since =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - last_report_).count();
        if (since >= 0.5) {
            const ProtocolConfig& pc = config_.protocol;
            double remaining_time = 0.0;  // simulated, of compression and decompression
            if (cursor_.phase == Phase::compress) {
                remaining_time += static_cast<double>(cursor_.phase_total - cursor_.phase_steps) *
                                  resolved_.time_step;
                remaining_time += std::log(pc.phi_max / pc.phi_end) *
                                  resolved_.reference_contact_time / pc.decompression_rate;
            } else {
                remaining_time += std::log(sim_->packing_fraction() / pc.phi_end) *
                                  resolved_.reference_contact_time / pc.decompression_rate;
            }
            const double steps_per_second = static_cast<double>(step - last_report_step_) / since;
            report_progress(remaining_time / resolved_.time_step / steps_per_second);
        }
    }
}

void Driver::poll_cancel() {
    if (!cancelled_ || !cancelled_()) return;
    for (auto& job : pending_) job.state.wait();
    throw RunCancelled(fmt::format("run in {} cancelled at step {}; running it again resumes it",
                                   dir_.string(), sim_->step_count()));
}

void Driver::check_health(const Observables& o) const {
    const Particles& p = sim_->particles();
    const std::uint64_t step = sim_->step_count();
    if (!std::isfinite(o.kinetic_energy) || !std::isfinite(o.potential_energy)) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec3& r = p.position[i];
            const Vec3& v = p.velocity[i];
            if (!std::isfinite(r.x + r.y + r.z + v.x + v.y + v.z)) {
                throw SimulationError(fmt::format(
                    "step {}: particle {} has a non-finite position or velocity; lower "
                    "dynamics.time_step (now {:.4g} s) or the rates",
                    step, p.tag[i] + 1, resolved_.time_step));
            }
        }
        throw SimulationError(fmt::format("step {}: non-finite energy", step));
    }
    if (o.max_relative_overlap > config_.health.max_relative_overlap) {
        // Name the pair: the deepest overlap among the listed pairs.
        const PairList& list = sim_->neighbors().pairs();
        const auto shift = image_shifts(sim_->box());
        double deepest = -1.0;
        Index a = 0, b = 0;
        for (Index i = 0; i + 1 < list.offsets.size(); ++i) {
            for (Index k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
                const Index j = list.neighbors[k];
                const double r = norm(p.position[i] - p.position[j] + shift[list.image[k]]);
                const double rel = (p.radius[i] + p.radius[j] - r) / std::min(p.radius[i], p.radius[j]);
                if (rel > deepest) {
                    deepest = rel;
                    a = p.tag[i];
                    b = p.tag[j];
                }
            }
        }
        throw SimulationError(fmt::format(
            "step {}: particles {} and {} overlap by {:.3g} of the smaller radius (limit "
            "health.max_relative_overlap = {}) at φ = {:.4f}; compress more slowly "
            "(protocol.compression_rate) or lower protocol.phi_max",
            step, a + 1, b + 1, o.max_relative_overlap, config_.health.max_relative_overlap,
            o.packing_fraction));
    }
    const double blow_up = static_cast<double>(p.size()) * config_.material.stiffness *
                           std::pow(0.1 * min_radius_, 2);
    if (o.kinetic_energy > blow_up) {
        throw SimulationError(fmt::format(
            "step {}: kinetic energy {:.4g} J exceeds N k_n (0.1 r_min)² = {:.4g} J: the "
            "integration is unstable; lower dynamics.time_step (now {:.4g} s)",
            step, o.kinetic_energy, blow_up, resolved_.time_step));
    }
}

StaticState Driver::measure_state(const Simulation& relaxed, std::uint64_t index,
                                  const RelaxationResult& r) const {
    const Snapshot snap = relaxed.snapshot();
    StateAnalysisOptions options;
    options.large_diameter = 2.0 * config_.material.large_radius;
    options.stiffness = config_.material.stiffness;
    options.network_energy_floor = config_.relaxation.potential_floor * resolved_.energy_scale;
    const StateAnalysis a = analyze_state(snap, resolved_.model, options);
    StaticState s;
    s.index = index;
    s.branch_step = relaxed.step_count() - r.steps;
    s.phi = a.phi;
    s.pressure = a.pressure;
    s.pressure_scaled = a.pressure_dimensionless;
    s.kinetic_energy = a.kinetic_energy;
    s.potential_energy = a.potential_energy;
    s.contacts = a.contacts;
    s.z = a.by_species.z_total();
    const bool two = a.by_species.count > 1;
    s.z_ll = a.by_species.z(0, 0);
    s.z_ls = two ? a.by_species.z(0, 1) : 0.0;
    s.z_sl = two ? a.by_species.z(1, 0) : 0.0;
    s.z_ss = two ? a.by_species.z(1, 1) : 0.0;
    s.z_mix = a.by_species.z_mix();
    s.n_large = a.network[0].fraction;
    s.n_small = two ? a.network[1].fraction : 0.0;
    s.z_network = a.z_network;
    s.rattlers = a.rattlers;
    s.max_relative_overlap = a.max_relative_overlap;
    s.relaxation_steps = r.steps;
    s.converged = r.converged;
    const auto every = config_.output.snapshot_every;
    if (every > 0 && index % every == 0) {
        const std::string stem = path(fmt::format("snapshots/state_{:04d}", index));
        write_atomically(stem + ".dump", lammps_dump_text(snap, a, relaxed.step_count()));
        write_atomically(stem + ".vtk", vtk_text(snap, a));
        write_atomically(stem + ".data", lammps_data_text(snap, relaxed.step_count()));
    }
    return s;
}

void Driver::sample_state(std::uint64_t index, std::optional<RelaxationResult> relaxed) {
    while (pending_.size() >= static_cast<std::size_t>(workers_)) take_oldest_pending();
    auto job = [this, index, relaxed, copy = *sim_]() mutable {
        const RelaxationResult r =
            relaxed ? *relaxed : relax(copy, config_.relaxation, resolved_.energy_scale);
        return measure_state(copy, index, r);
    };
    pending_.push_back({std::async(std::launch::async, std::move(job)), !relaxed});
}

void Driver::take_oldest_pending() {
    Pending& oldest = pending_.front();
    states_.push_back(oldest.state.get());
    if (oldest.relaxed_on_worker) {
        cursor_.decompression_evaluations +=
            states_.back().relaxation_steps * particle_count();
    }
    pending_.pop_front();
}

const StaticState* Driver::state_at(std::uint64_t m) const {
    for (auto s = states_.rbegin(); s != states_.rend(); ++s) {
        if (s->index == m) return &*s;
    }
    return nullptr;
}

bool Driver::changes(const StaticState& upper, const StaticState& lower,
                     const StaticState* above) const {
    const ProtocolConfig& pc = config_.protocol;
    if (std::abs(lower.n_large - upper.n_large) >= pc.refine_fraction_change ||
        std::abs(lower.n_small - upper.n_small) >= pc.refine_fraction_change) {
        return true;
    }
    // The pressure falls linearly with φ while the network stays the same; a change of slope
    // against the interval above marks a change of the network (spheres leaving it, or its
    // end at φ_J, where p reaches 0 inside the interval).
    if (above == nullptr) return false;
    const double slope_above =
        (above->pressure_scaled - upper.pressure_scaled) / (above->phi - upper.phi);
    const double slope = (upper.pressure_scaled - lower.pressure_scaled) / (upper.phi - lower.phi);
    return std::abs(slope - slope_above) >= pc.refine_slope_change * std::abs(slope_above);
}

void Driver::decompress_coarse_interval() {
    const ProtocolConfig& pc = config_.protocol;
    collect(/*wait_all=*/true);  // the state at φ_max comes from a worker
    const auto k = static_cast<std::uint64_t>(std::llround(pc.coarse_delta_phi / pc.delta_phi));
    const std::uint64_t from = cursor_.segment;
    const std::uint64_t to = std::min(from + k, last_grid_index());
    auto walk_fine = [&] {
        for (std::uint64_t m = from + 1; m <= to; ++m) {
            const RelaxationResult fine = jump_to(grid_phi(m), config_.relaxation);
            states_.push_back(measure_state(*sim_, m, fine));
        }
        cursor_.segment = to;
    };
    // Where the interval above was walked fine and changed over its whole width, the branch is
    // inside a change: a coarse attempt would be discarded, so this one is walked fine too.
    // Decided from the states alone, so a resumed run decides the same.
    bool walked_fine_above = from >= k;
    for (std::uint64_t m = from + 1 - std::min(from, k); walked_fine_above && m <= from; ++m) {
        walked_fine_above = state_at(m) != nullptr;
    }
    if (walked_fine_above &&
        changes(*state_at(from - k), *state_at(from), from >= 2 * k ? state_at(from - 2 * k) : nullptr)) {
        walk_fine();
        return;
    }
    const Simulation saved = *sim_;
    const std::size_t series_length = timeseries_.size();
    const std::uint64_t evaluations_before = cursor_.decompression_evaluations;
    const RelaxationResult r = jump_to(grid_phi(to), config_.relaxation);
    StaticState coarse = measure_state(*sim_, to, r);
    const StaticState* upper = state_at(from);
    JAMDEM_ASSERT(upper != nullptr);
    if (changes(*upper, coarse, from >= k ? state_at(from - k) : nullptr)) {
        cursor_.discarded_evaluations += cursor_.decompression_evaluations - evaluations_before;
        cursor_.decompression_evaluations = evaluations_before;
        sim_.emplace(saved);
        timeseries_.resize(series_length);
        walk_fine();
    } else {
        states_.push_back(coarse);
        cursor_.segment = to;
    }
}

void Driver::collect(bool wait_all) {
    while (!pending_.empty() &&
           (wait_all || pending_.front().state.wait_for(std::chrono::seconds(0)) ==
                            std::future_status::ready)) {
        take_oldest_pending();
    }
}

void Driver::write_checkpoint() {
    collect(/*wait_all=*/true);
    sim_->rebuild_neighbors();  // the resumed run rebuilds here too: same list, same bits
    const double wall = session_wall_at_load_ +
                        std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                      session_start_).count();
    cursor_.wall_seconds = wall;
    std::string states_csv = static_state_csv_header();
    for (const auto& s : states_) states_csv += static_state_csv_row(s);
    write_atomically(path("timeseries.csv"), timeseries_);
    write_atomically(path("states.csv"), states_csv);

    const SimulationState st = sim_->state();
    BinaryWriter w;
    w.field(kCheckpointMagic);
    w.field(to_toml(comparable(config_)));
    checkpoint_fields(w, st, cursor_, timeseries_, states_);
    write_atomically(path("checkpoint.bin"), w.bytes());
    last_checkpoint_step_ = sim_->step_count();
}

void Driver::load_checkpoint() {
    const std::string origin = path("checkpoint.bin");
    BinaryReader r(read_maybe_gzipped(origin), origin);
    std::uint64_t magic = 0;
    r.field(magic);
    if ((magic & 0xffffffffffff) != kCheckpointMark) {
        throw InputError(origin + ": not a jamdem checkpoint");
    }
    if (magic != kCheckpointMagic) {
        throw InputError(fmt::format(
            "{}: checkpoint format {} (this jamdem reads format {}); finish the run with the "
            "jamdem that wrote it, or delete the file to start the run afresh",
            origin, static_cast<int>((magic >> 48) & 0xff) - '0', kCheckpointFormat));
    }
    std::string stored;
    r.field(stored);
    if (!same_run(stored, origin, config_)) {
        throw InputError(fmt::format(
            "output.directory = {}: holds a run with a different configuration (see its "
            "config.toml); use another directory or the same configuration to resume",
            dir_.string()));
    }
    SimulationState st;
    checkpoint_fields(r, st, cursor_, timeseries_, states_);
    if (!r.at_end()) throw InputError(origin + ": trailing data; delete it to start afresh");
    // Lengths were checked against the bytes; the arrays must also describe this run's particles.
    const Particles& p = st.particles;
    const std::size_t n = resolved_.large + resolved_.small;
    bool consistent = p.position.size() == n;
    for (std::size_t size : {p.velocity.size(), p.force.size(), p.radius.size(),
                             p.inv_mass.size(), p.species.size(), p.tag.size()}) {
        consistent = consistent && size == n;
    }
    for (Species s : p.species) consistent = consistent && s < resolved_.species_mass.size();
    if (!consistent) {
        throw InputError(origin + ": truncated or corrupt; delete it to start the run afresh");
    }
    session_wall_at_load_ = cursor_.wall_seconds;
    sim_.emplace(std::move(st), resolved_.model, params());
    last_report_step_ = sim_->step_count();
    last_checkpoint_step_ = sim_->step_count();
}

std::vector<BranchState> Driver::branch() const {
    std::vector<BranchState> b;
    for (const auto& s : states_) b.push_back(branch_state(s, resolved_.large > 0));
    std::sort(b.begin(), b.end(), [](const auto& x, const auto& y) { return x.phi < y.phi; });
    return b;
}

BranchOptions Driver::branch_options() const {
    BranchOptions options;
    options.small_particles = resolved_.small;
    return options;
}

void Driver::write_summary() {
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
    j["steps"] = sim_->step_count();
    const std::uint64_t total = cursor_.compression_evaluations + cursor_.relaxation_evaluations +
                                cursor_.decompression_evaluations + cursor_.discarded_evaluations;
    j["force_evaluations"] = {{"compression", cursor_.compression_evaluations},
                              {"relaxation_at_phi_max", cursor_.relaxation_evaluations},
                              {"decompression", cursor_.decompression_evaluations},
                              {"discarded", cursor_.discarded_evaluations},
                              {"total", total}};
    std::size_t converged = 0;
    for (const auto& s : states_) converged += s.converged ? 1 : 0;
    j["static_states"] = {{"count", states_.size()}, {"converged", converged}};
    j["jamming"] = to_json(analyze_branch(branch(), branch_options()));
    j["wall_seconds"] = cursor_.wall_seconds;
    write_atomically(path("summary.json"), j.dump(2) + "\n");
}

RunOutcome Driver::execute() {
    RunOutcome outcome;
    prepare_directory(outcome);
    if (outcome.already_complete) {
        outcome.branch = analyze_branch(branch(), branch_options());
        outcome.states = states_;
        outcome.wall_seconds = cursor_.wall_seconds;
        return outcome;
    }
    const bool quasistatic = config_.protocol.kind == ProtocolKind::quasistatic;
    const ProtocolConfig& pc = config_.protocol;
    const bool adaptive = pc.coarse_delta_phi > 0.0;
    RelaxationConfig compression_relaxation = config_.relaxation;
    if (pc.compression_force_ratio > 0.0) {
        compression_relaxation.force_ratio = pc.compression_force_ratio;
    }
    // Quasistatic jumps checkpoint between relaxations, once output.checkpoint_every steps
    // have passed (dynamic schedules do so in after_step).
    auto checkpoint_when_due = [&] {
        if (sim_->step_count() - last_checkpoint_step_ >= config_.output.checkpoint_every) {
            write_checkpoint();
        }
    };
    while (cursor_.phase != Phase::done) {
        switch (cursor_.phase) {
            case Phase::compress:
                if (quasistatic) {
                    const double jump = pc.compression_delta_phi > 0.0 ? pc.compression_delta_phi
                                                                       : pc.delta_phi;
                    while (pc.phi_max - sim_->packing_fraction() > 1e-9) {
                        jump_to(std::min(sim_->packing_fraction() + jump, pc.phi_max),
                                compression_relaxation);
                        checkpoint_when_due();
                    }
                } else {
                    while (cursor_.phase_steps < cursor_.phase_total) advance_schedule();
                }
                cursor_.phase = Phase::relax_max;
                write_checkpoint();
                break;
            case Phase::relax_max: {
                const RelaxationResult r = relax(*sim_, config_.relaxation, resolved_.energy_scale);
                count_steps(r.steps);
                sample_state(0, r);
                if (adaptive) {
                    cursor_.segment = 0;
                    cursor_.phase = last_grid_index() > 0 ? Phase::decompress : Phase::done;
                } else {
                    cursor_.phase = begin_segment(1) ? Phase::decompress : Phase::done;
                }
                write_checkpoint();
                break;
            }
            case Phase::decompress:
                if (adaptive) {
                    decompress_coarse_interval();
                    if (cursor_.segment == last_grid_index()) {
                        cursor_.phase = Phase::done;
                        write_checkpoint();
                    } else {
                        checkpoint_when_due();
                    }
                    break;
                }
                if (quasistatic) {
                    sample_state(cursor_.segment,
                                 jump_to(grid_phi(cursor_.segment), config_.relaxation));
                } else {
                    while (cursor_.phase_steps < cursor_.phase_total) advance_schedule();
                    sample_state(cursor_.segment);
                }
                collect(/*wait_all=*/false);
                if (!begin_segment(cursor_.segment + 1)) {
                    cursor_.phase = Phase::done;
                    write_checkpoint();
                } else if (quasistatic) {
                    checkpoint_when_due();
                }
                break;
            case Phase::done:
                break;
        }
    }
    write_summary();
    outcome.branch = analyze_branch(branch(), branch_options());
    outcome.states = states_;
    outcome.wall_seconds = cursor_.wall_seconds;
    return outcome;
}

}  // namespace

RunOutcome execute_run(const RunConfig& config,
                       const std::function<void(const RunProgress&)>& report,
                       const std::function<bool()>& cancelled) {
    Driver driver(config, resolve_run(config), report, cancelled);
    return driver.execute();
}

}  // namespace jamdem
