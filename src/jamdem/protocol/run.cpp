#include "jamdem/protocol/run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <optional>
#include <type_traits>

#include "jamdem/core/error.hpp"
#include "jamdem/protocol/bidisperse.hpp"
#include "jamdem/protocol/health.hpp"
#include "jamdem/protocol/run_directory.hpp"
#include "jamdem/protocol/schedule.hpp"
#include "jamdem/protocol/state_sampler.hpp"

namespace jamdem {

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

// Where the branch is: the protocol's checkpoint block "branch", version 1, as raw bytes
// (format-2 checkpoints held the same bytes: protocol/checkpoint.hpp).
struct Cursor {
    Phase phase = Phase::compress;
    std::uint64_t phase_steps = 0;  // steps of the current ramp so far
    LogLengthRamp ramp;             // of the compression or the decompression segment
    std::uint64_t segment = 0;      // decompression segment (quasistatic: index of the last
                                    // state on the grid φ_max − m Δφ), 1-based
    double wall_seconds = 0.0;      // accumulated over sessions
    // Particle force evaluations (steps × N) by phase: the branch's steps, those of the copies
    // relaxed on workers, and those of coarse intervals redone at delta_phi (discarded).
    std::uint64_t compression_evaluations = 0;
    std::uint64_t relaxation_evaluations = 0;  // at φ_max
    std::uint64_t decompression_evaluations = 0;
    std::uint64_t discarded_evaluations = 0;
};
static_assert(std::is_trivially_copyable_v<Cursor> && sizeof(Cursor) == 88);
constexpr const char* kProtocol = "branch";
constexpr std::uint64_t kCursorVersion = 1;

// The compression/decompression branch (run.hpp): the schedule's phases in order, each step
// checked and recorded, states sampled at φ_max and on the decompression grid.
class Driver {
public:
    Driver(const RunConfig& config, const ResolvedRun& resolved, RunStore& store,
           const std::function<void(const RunProgress&)>& report,
           const std::function<bool()>& cancelled)
        : config_(config), pc_(config.protocol), resolved_(resolved), store_(store),
          report_(report), cancelled_(cancelled),
          sampler_(config, resolved, store, [this](const StaticState& s, bool on_worker) {
              states_.push_back(s);
              if (on_worker) cursor_.decompression_evaluations += s.relaxation_steps * n();
          }) {}

    RunOutcome execute();

private:
    std::uint64_t n() const { return resolved_.particles(); }
    bool adaptive() const { return pc_.coarse_delta_phi > 0.0; }
    void start(const SavedRun& saved);
    void checkpoint();
    void checkpoint_when_due() {  // between quasistatic jumps (dynamic ramps: after_step)
        if (sim_->step_count() - last_checkpoint_step_ >= config_.output.checkpoint_every) {
            checkpoint();
        }
    }
    void count_steps(std::uint64_t steps);
    /// Begins decompression segment `segment`; false when its end would fall below φ_end.
    bool begin_segment(std::uint64_t segment);
    void run_ramp();  // the rest of the current dynamic ramp, step by step
    void after_step();
    /// Quasistatic: an affine jump to φ = `phi`, then relaxation of the branch itself.
    RelaxationResult jump_to(double phi, const RelaxationConfig& relaxation);
    /// Adaptive quasistatic decompression: one coarse jump from the last state; where the state
    /// changed over it (state_changes), the jump is undone and the interval walked at delta_phi,
    /// so that states.csv holds the path actually taken.
    void decompress_coarse_interval();
    const StaticState* state_at(std::uint64_t m) const;
    void report_progress(double eta_seconds);
    void poll_cancel();  // throws RunCancelled, once the workers are done, when asked to
    RunOutcome outcome(bool resumed, bool complete) const {
        return {resumed, complete, states_,
                analyze_static_states(states_, resolved_.large, resolved_.small),
                cursor_.wall_seconds};
    }

    const RunConfig& config_;
    const ProtocolConfig& pc_;
    const ResolvedRun& resolved_;
    RunStore& store_;
    const std::function<void(const RunProgress&)>& report_;
    const std::function<bool()>& cancelled_;
    std::optional<Simulation> sim_;
    Cursor cursor_;
    std::string timeseries_;
    std::vector<StaticState> states_;
    StateSampler sampler_;
    std::chrono::steady_clock::time_point session_start_ = std::chrono::steady_clock::now();
    double wall_at_load_ = 0.0;
    std::chrono::steady_clock::time_point last_report_ = session_start_;
    std::uint64_t last_report_step_ = 0;
    std::uint64_t last_checkpoint_step_ = 0;
};

RunOutcome Driver::execute() {
    const SavedRun saved = store_.open();
    if (saved.kind == SavedRun::Kind::finished) {
        states_ = saved.states;
        cursor_.wall_seconds = saved.wall_seconds;
        return outcome(true, true);
    }
    start(saved);
    const bool resumed = saved.kind == SavedRun::Kind::checkpoint;
    const bool was_complete = cursor_.phase == Phase::done;
    const bool quasistatic = pc_.kind == ProtocolKind::quasistatic;
    RelaxationConfig compression_relaxation = config_.relaxation;
    if (pc_.compression_force_ratio > 0.0) {
        compression_relaxation.force_ratio = pc_.compression_force_ratio;
    }
    while (cursor_.phase != Phase::done) {
        if (cursor_.phase == Phase::compress) {
            while (quasistatic && !compression_done(pc_, sim_->packing_fraction())) {
                jump_to(next_compression_phi(pc_, sim_->packing_fraction()),
                        compression_relaxation);
                checkpoint_when_due();
            }
            if (!quasistatic) run_ramp();
            cursor_.phase = Phase::relax_max;
            checkpoint();
        } else if (cursor_.phase == Phase::relax_max) {
            const RelaxationResult r = relax(*sim_, config_.relaxation, resolved_.energy_scale);
            count_steps(r.steps);
            sampler_.sample(*sim_, 0, r);
            if (adaptive()) cursor_.segment = 0;
            const bool more = adaptive() ? last_grid_index(pc_) > 0 : begin_segment(1);
            cursor_.phase = more ? Phase::decompress : Phase::done;
            checkpoint();
        } else if (adaptive()) {
            decompress_coarse_interval();
            if (cursor_.segment == last_grid_index(pc_)) cursor_.phase = Phase::done;
            cursor_.phase == Phase::done ? checkpoint() : checkpoint_when_due();
        } else {
            if (quasistatic) {
                sampler_.sample(*sim_, cursor_.segment,
                                jump_to(grid_phi(pc_, cursor_.segment), config_.relaxation));
            } else {
                run_ramp();
                sampler_.sample(*sim_, cursor_.segment);
            }
            sampler_.collect(/*wait_all=*/false);
            if (!begin_segment(cursor_.segment + 1)) {
                cursor_.phase = Phase::done;
                checkpoint();
            } else if (quasistatic) {
                checkpoint_when_due();
            }
        }
    }
    store_.save_summary({sim_->step_count(),
                         {{"compression", cursor_.compression_evaluations},
                          {"relaxation_at_phi_max", cursor_.relaxation_evaluations},
                          {"decompression", cursor_.decompression_evaluations},
                          {"discarded", cursor_.discarded_evaluations}},
                         cursor_.wall_seconds,
                         sim_->team().passes_on_copies(),
                         sim_->team().passes_in_place()},
                        states_);
    return outcome(resumed, was_complete);
}

void Driver::start(const SavedRun& saved) {
    if (saved.kind == SavedRun::Kind::checkpoint) {
        const Checkpoint& c = saved.checkpoint;
        cursor_ = read_raw_block<Cursor>(c.protocol, kProtocol, kCursorVersion, saved.origin);
        timeseries_ = c.timeseries;
        states_ = c.states;
        wall_at_load_ = cursor_.wall_seconds;
        sim_.emplace(c.simulation, resolved_.model, simulation_params(config_, resolved_));
        last_report_step_ = last_checkpoint_step_ = sim_->step_count();
        return;
    }
    const auto kinds = bidisperse_kinds(resolved_.large, resolved_.small,
                                        config_.system.size_ratio, config_.material);
    Snapshot start = random_packing(kinds, pc_.initial_phi, pc_.initial_speed, config_.system.seed);
    store_.save_start(start);
    sim_.emplace(std::move(start.particles), start.box, resolved_.model,
                 simulation_params(config_, resolved_));
    timeseries_ = timeseries_header();
    cursor_.ramp = compression_ramp(pc_, sim_->packing_fraction(),
                                    std::log(sim_->box().lengths().x),
                                    resolved_.reference_contact_time, resolved_.time_step);
}

void Driver::checkpoint() {
    sampler_.collect(/*wait_all=*/true);
    const auto session = std::chrono::steady_clock::now() - session_start_;
    cursor_.wall_seconds = wall_at_load_ + std::chrono::duration<double>(session).count();
    store_.save_checkpoint(*sim_, raw_block(kProtocol, kCursorVersion, cursor_), timeseries_,
                           states_);
    last_checkpoint_step_ = sim_->step_count();
}

void Driver::count_steps(std::uint64_t steps) {
    std::uint64_t* counts[] = {&cursor_.compression_evaluations, &cursor_.relaxation_evaluations,
                               &cursor_.decompression_evaluations, nullptr};
    if (std::uint64_t* c = counts[static_cast<int>(cursor_.phase)]) *c += steps * n();
}

bool Driver::begin_segment(std::uint64_t segment) {
    const auto ramp = decompression_ramp(pc_, segment, std::log(sim_->box().lengths().x),
                                         resolved_.reference_contact_time, resolved_.time_step);
    if (!ramp) return false;
    cursor_.segment = segment;
    cursor_.phase_steps = 0;
    cursor_.ramp = *ramp;
    return true;
}

void Driver::run_ramp() {
    const bool cosine = cursor_.phase == Phase::compress && pc_.ramp == Ramp::cosine;
    while (cursor_.phase_steps < cursor_.ramp.steps) {
        const double target = ramp_log_length(cursor_.ramp, cursor_.phase_steps + 1, cosine);
        sim_->step((target - std::log(sim_->box().lengths().x)) / resolved_.time_step);
        ++cursor_.phase_steps;
        count_steps(1);
        after_step();
    }
}

void Driver::after_step() {
    const std::uint64_t step = sim_->step_count();
    const bool series = step % config_.output.timeseries_every == 0;
    if (series || step % config_.health.check_every == 0) {
        const Observables o = sim_->observe();
        check_health(*sim_, o, config_, resolved_);
        if (series) {
            timeseries_ +=
                timeseries_row(step, resolved_.time_step, static_cast<int>(cursor_.phase), o);
        }
    }
    if (step % config_.output.checkpoint_every == 0) checkpoint();
    if (step % 500 != 0) return;
    poll_cancel();
    const double since =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last_report_).count();
    if (!report_ || since < 0.5) return;
    const bool compressing = cursor_.phase == Phase::compress;
    const double remaining = remaining_dynamic_time(
        pc_, compressing ? cursor_.ramp.steps - cursor_.phase_steps : 0,
        compressing ? pc_.phi_max : sim_->packing_fraction(), resolved_.reference_contact_time,
        resolved_.time_step);
    const double steps_per_second = static_cast<double>(step - last_report_step_) / since;
    report_progress(remaining / resolved_.time_step / steps_per_second);
}

RelaxationResult Driver::jump_to(double phi, const RelaxationConfig& relaxation) {
    sim_->deform(std::cbrt(sim_->packing_fraction() / phi));
    const RelaxationResult r = relax(*sim_, relaxation, resolved_.energy_scale);
    count_steps(r.steps);
    check_health(*sim_, r.final, config_, resolved_);
    timeseries_ += timeseries_row(sim_->step_count(), resolved_.time_step,
                                  static_cast<int>(cursor_.phase), r.final);
    if (report_) report_progress(-1.0);  // relaxation lengths are not known in advance
    poll_cancel();
    return r;
}

const StaticState* Driver::state_at(std::uint64_t m) const {
    for (auto s = states_.rbegin(); s != states_.rend(); ++s) {
        if (s->index == m) return &*s;
    }
    return nullptr;
}

void Driver::decompress_coarse_interval() {
    sampler_.collect(/*wait_all=*/true);  // the state at φ_max comes from a worker
    const auto k = static_cast<std::uint64_t>(std::llround(pc_.coarse_delta_phi / pc_.delta_phi));
    const std::uint64_t from = cursor_.segment;
    const std::uint64_t to = std::min(from + k, last_grid_index(pc_));
    auto walk_fine = [&] {
        for (std::uint64_t m = from + 1; m <= to; ++m) {
            const RelaxationResult fine = jump_to(grid_phi(pc_, m), config_.relaxation);
            states_.push_back(sampler_.measure(*sim_, m, fine));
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
    if (walked_fine_above && state_changes(pc_, *state_at(from - k), *state_at(from),
                                           from >= 2 * k ? state_at(from - 2 * k) : nullptr)) {
        walk_fine();
        return;
    }
    const Simulation saved = *sim_;
    const std::size_t series_length = timeseries_.size();
    const std::uint64_t evaluations_before = cursor_.decompression_evaluations;
    const RelaxationResult r = jump_to(grid_phi(pc_, to), config_.relaxation);
    const StaticState coarse = sampler_.measure(*sim_, to, r);
    const StaticState* upper = state_at(from);
    JAMDEM_ASSERT(upper != nullptr);
    if (state_changes(pc_, *upper, coarse, from >= k ? state_at(from - k) : nullptr)) {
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

void Driver::report_progress(double eta_seconds) {
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_report_).count();
    report_({phase_name(cursor_.phase), sim_->packing_fraction(),
             static_cast<double>(sim_->step_count() - last_report_step_) / since, eta_seconds,
             states_.size() + sampler_.pending()});
    last_report_ = now;
    last_report_step_ = sim_->step_count();
}

void Driver::poll_cancel() {
    if (!cancelled_ || !cancelled_()) return;
    sampler_.wait();
    throw RunCancelled(fmt::format("run in {} cancelled at step {}; running it again resumes it",
                                   config_.output.directory, sim_->step_count()));
}

}  // namespace

RunOutcome execute_run(const RunConfig& config,
                       const std::function<void(const RunProgress&)>& report,
                       const std::function<bool()>& cancelled) {
    const ResolvedRun resolved = resolve_run(config);
    RunDirectory directory(config, resolved);
    Driver driver(config, resolved, directory, report, cancelled);
    return driver.execute();
}

}  // namespace jamdem
