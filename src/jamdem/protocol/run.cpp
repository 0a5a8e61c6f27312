#include "jamdem/protocol/run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <utility>

#include "jamdem/core/error.hpp"
#include "jamdem/protocol/adaptive_decompression.hpp"
#include "jamdem/protocol/bidisperse.hpp"
#include "jamdem/protocol/branch.hpp"
#include "jamdem/protocol/branch_cursor.hpp"
#include "jamdem/protocol/run_directory.hpp"
#include "jamdem/protocol/run_monitor.hpp"
#include "jamdem/protocol/schedule.hpp"
#include "jamdem/protocol/state_sampler.hpp"

namespace jamdem {

namespace {

RunOutcome finished_outcome(const SavedRun& saved, const ResolvedRun& resolved) {
    return {true, true, saved.states,
            analyze_static_states(saved.states, resolved.large, resolved.small),
            saved.wall_seconds};
}

// The compression/decompression branch (run.hpp): the schedule's phases in order over the
// branch's motions (branch.hpp), its states sampled at φ_max and on the decompression grid,
// checkpoints when due and the caller's hooks (run_monitor.hpp) after each step and jump.
class Driver {
public:
    Driver(const RunConfig& config, const ResolvedRun& resolved, RunStore& store,
           const std::function<void(const RunProgress&)>& report,
           const std::function<bool()>& cancelled)
        : config_(config), pc_(config.protocol), resolved_(resolved), store_(store),
          monitor_(report, cancelled, config.output.directory),
          sampler_(config, resolved, store, [this](const StaticState& s, bool on_worker) {
              states_.push_back(s);
              if (on_worker) cursor().decompression_evaluations += s.relaxation_steps * n();
          }) {}

    RunOutcome execute();

private:
    std::uint64_t n() const { return resolved_.particles(); }
    bool adaptive() const { return pc_.coarse_delta_phi > 0.0; }
    BranchCursor& cursor() { return branch_->cursor(); }
    void start(const SavedRun& saved);
    void checkpoint();
    // Ends the current phase's stretch of wall time here: adds it to the cursor's seconds of
    // that phase and its total, and starts the next stretch. A resumed session's first stretch
    // begins with reading the checkpoint, and the wait for the last states' workers counts in
    // the decompression.
    void account();
    void enter(BranchPhase phase) {
        account();
        cursor().phase = phase;
    }
    void checkpoint_when_due() {  // between quasistatic jumps (dynamic ramps: run_ramp)
        const std::uint64_t since = branch_->sim().step_count() - last_checkpoint_step_;
        if (since >= config_.output.checkpoint_every) checkpoint();
    }
    void run_ramp();
    // The branch's relaxations, quasistatic jumps and the one at φ_max: each goes on from
    // resume_ when the run was checkpointed inside it, and checkpoints inside it when due.
    RelaxationResult jump_to(double phi, const RelaxationConfig& relaxation);
    RelaxationResult relax_in_place(const RelaxationConfig& relaxation);
    // Takes resume_ for the relaxation that begins now, and schedules its checkpoints.
    std::optional<FireProgress> begin_relaxation();
    void pause(const FireProgress& progress);
    RunOutcome outcome(bool resumed, bool complete, double wall_seconds) const {
        return {resumed, complete, states_,
                analyze_static_states(states_, resolved_.large, resolved_.small), wall_seconds};
    }

    const RunConfig& config_;
    const ProtocolConfig& pc_;
    const ResolvedRun& resolved_;
    RunStore& store_;
    RunMonitor monitor_;
    std::optional<Branch> branch_;
    std::vector<StaticState> states_;
    StateSampler sampler_;
    std::chrono::steady_clock::time_point session_start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point stretch_start_ = session_start_;
    double wall_at_load_ = 0.0;
    std::uint64_t last_checkpoint_step_ = 0;
    std::optional<FireProgress> resume_;  // of the relaxation the checkpoint fell inside
    std::uint64_t next_relaxation_checkpoint_ = 0;  // relaxation steps of its next checkpoint
    FirePause pause_ = [this](const FireProgress& progress) { pause(progress); };
};

RunOutcome Driver::execute() {
    const SavedRun saved = store_.open();
    if (saved.kind == SavedRun::Kind::finished) return finished_outcome(saved, resolved_);
    start(saved);
    const bool resumed = saved.kind == SavedRun::Kind::checkpoint;
    const bool was_complete = cursor().phase == BranchPhase::done;
    const bool quasistatic = pc_.kind == ProtocolKind::quasistatic;
    RelaxationConfig compression_relaxation = config_.relaxation;
    if (pc_.compression_force_ratio > 0.0) {
        compression_relaxation.force_ratio = pc_.compression_force_ratio;
    }
    if (pc_.compression_max_steps > 0) compression_relaxation.max_steps = pc_.compression_max_steps;
    Simulation& sim = branch_->sim();  // the branch's, for good (Branch::undo_trial assigns it)
    while (cursor().phase != BranchPhase::done) {
        if (cursor().phase == BranchPhase::compress) {
            // A resumed jump is at its φ already, which may be the last.
            while (quasistatic && (resume_ || !compression_done(pc_, sim.packing_fraction()))) {
                jump_to(next_compression_phi(pc_, sim.packing_fraction()), compression_relaxation);
                checkpoint_when_due();
            }
            if (!quasistatic) run_ramp();
            enter(BranchPhase::relax_max);
            checkpoint();
        } else if (cursor().phase == BranchPhase::relax_max) {
            const RelaxationResult r = relax_in_place(config_.relaxation);
            sampler_.sample(sim, 0, r);
            if (adaptive()) cursor().segment = 0;
            const bool more = adaptive() ? last_grid_index(pc_) > 0 : branch_->begin_segment(1);
            enter(more ? BranchPhase::decompress : BranchPhase::done);
            checkpoint();
        } else if (adaptive()) {
            decompress_coarse_interval(*branch_, pc_, sampler_, states_, [this](double phi) {
                return jump_to(phi, config_.relaxation);
            });
            if (cursor().segment == last_grid_index(pc_)) enter(BranchPhase::done);
            cursor().phase == BranchPhase::done ? checkpoint() : checkpoint_when_due();
        } else {
            if (quasistatic) {
                sampler_.sample(sim, cursor().segment,
                                jump_to(grid_phi(pc_, cursor().segment), config_.relaxation));
            } else {
                run_ramp();
                sampler_.sample(sim, cursor().segment);
            }
            sampler_.collect(/*wait_all=*/false);
            if (!branch_->begin_segment(cursor().segment + 1)) {
                enter(BranchPhase::done);
                checkpoint();
            } else if (quasistatic) {
                checkpoint_when_due();
            }
        }
    }
    store_.save_summary({sim.step_count(), force_evaluations(cursor()), phase_seconds(cursor()),
                         cursor().wall_seconds, sim.team().passes_on_copies(),
                         sim.team().passes_in_place()},
                        states_);
    return outcome(resumed, was_complete, cursor().wall_seconds);
}

void Driver::start(const SavedRun& saved) {
    const SimulationParams params = simulation_params(config_, resolved_);
    if (saved.kind == SavedRun::Kind::checkpoint) {
        const Checkpoint& c = saved.checkpoint;
        BranchCursor at = read_cursor_block(c.protocol, saved.origin);
        check_cursor(at, pc_, std::max(config_.relaxation.max_steps, pc_.compression_max_steps),
                     saved.origin);
        if ((at.in_trial != 0) != c.kept.has_value()) {
            throw InputError(saved.origin + ": truncated or corrupt; delete it to start afresh");
        }
        if (at.relaxing != 0) resume_ = at.relaxation;
        at.relaxing = 0;
        at.relaxation = {};
        std::optional<Simulation> trial_origin;
        if (c.kept) trial_origin.emplace(*c.kept, resolved_.model, params);
        branch_.emplace(config_, resolved_, Simulation(c.simulation, resolved_.model, params), at,
                        c.timeseries, std::move(trial_origin));
        states_ = c.states;
        wall_at_load_ = cursor().wall_seconds;
        last_checkpoint_step_ = branch_->sim().step_count();
        monitor_.resume_at(last_checkpoint_step_);
        return;
    }
    const auto kinds = bidisperse_kinds(resolved_.large, resolved_.small,
                                        config_.system.size_ratio, config_.material);
    Snapshot start = random_packing(kinds, pc_.initial_phi, pc_.initial_speed, config_.system.seed);
    store_.save_start(start);
    Simulation sim(std::move(start.particles), start.box, resolved_.model, params);
    BranchCursor at_start;
    at_start.ramp = compression_ramp(pc_, sim.packing_fraction(), std::log(sim.box().lengths().x),
                                     resolved_.reference_contact_time, resolved_.time_step);
    branch_.emplace(config_, resolved_, std::move(sim), at_start, timeseries_header());
    const auto now = std::chrono::steady_clock::now();
    cursor().start_seconds = std::chrono::duration<double>(now - stretch_start_).count();
    stretch_start_ = now;
}

void Driver::account() {
    const auto now = std::chrono::steady_clock::now();
    cursor().add_seconds(std::chrono::duration<double>(now - stretch_start_).count());
    stretch_start_ = now;
    cursor().wall_seconds =
        wall_at_load_ + std::chrono::duration<double>(now - session_start_).count();
}

void Driver::checkpoint() {
    sampler_.collect(/*wait_all=*/true);
    account();
    store_.save_checkpoint(branch_->sim(), cursor_block(cursor()), branch_->timeseries(), states_,
                           branch_->trial_origin());
    last_checkpoint_step_ = branch_->sim().step_count();
}

void Driver::run_ramp() {
    branch_->run_ramp([this] {
        if (branch_->sim().step_count() % config_.output.checkpoint_every == 0) checkpoint();
        monitor_.after_step(*branch_, sampler_, states_.size());
    });
}

RelaxationResult Driver::jump_to(double phi, const RelaxationConfig& relaxation) {
    const std::optional<FireProgress> resume = begin_relaxation();
    const RelaxationResult r =
        branch_->jump_to(phi, relaxation, resume ? &*resume : nullptr, pause_);
    monitor_.after_jump(*branch_, sampler_, states_.size());
    return r;
}

RelaxationResult Driver::relax_in_place(const RelaxationConfig& relaxation) {
    const std::optional<FireProgress> resume = begin_relaxation();
    return branch_->relax(relaxation, resume ? &*resume : nullptr, pause_);
}

std::optional<FireProgress> Driver::begin_relaxation() {
    const std::uint64_t every = config_.output.checkpoint_every;
    const std::uint64_t done = resume_ ? resume_->steps : 0;
    next_relaxation_checkpoint_ = (done / every + 1) * every;
    return std::exchange(resume_, std::nullopt);
}

// Inside one of the branch's relaxations, at a check: every checkpoint_every steps of the
// relaxation a checkpoint (the cursor notes where the relaxation is), so that a relaxation
// shorter than that runs as it would without checkpoints; then the monitor's hooks.
void Driver::pause(const FireProgress& progress) {
    if (progress.steps >= next_relaxation_checkpoint_) {
        const std::uint64_t every = config_.output.checkpoint_every;
        next_relaxation_checkpoint_ = (progress.steps / every + 1) * every;
        cursor().relaxing = 1;
        cursor().relaxation = progress;
        checkpoint();
        cursor().relaxing = 0;
        cursor().relaxation = {};
    }
    monitor_.during_relaxation(*branch_, sampler_, states_.size());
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

std::optional<RunOutcome> read_finished_run(const RunConfig& config) {
    const ResolvedRun resolved = resolve_run(config);
    const RunDirectory directory(config, resolved);
    SavedRun saved;
    if (directory.read_finished_run(saved)) return finished_outcome(saved, resolved);
    if (directory.holds_other_run()) {
        throw InputError(fmt::format("output.directory = {}: holds a run of another configuration "
                                     "(see its config.toml)",
                                     config.output.directory));
    }
    return std::nullopt;
}

}  // namespace jamdem
