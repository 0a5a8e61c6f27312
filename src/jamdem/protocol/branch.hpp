#pragma once
/// Branch: the decompression branch's own trajectory (run.hpp), that is its simulation, its
/// cursor (branch_cursor.hpp) and its time series, moved in the schedule's two ways. A dynamic
/// ramp steps the box along ramp_log_length, checks health every health.check_every steps and
/// records a row every output.timeseries_every; a quasistatic jump deforms the box at once and
/// relaxes the branch itself, then checks and records it. Every step's force evaluations count
/// in the cursor's phase. A trial (adaptive decompression) can be undone: the simulation, the
/// rows and the counts go back to where it began, and its evaluations count as discarded; the
/// branch keeps the simulation it began from (trial_origin()) for a checkpoint inside it.
/// Checkpoints, static states and the caller's hooks are not its business: the driver runs
/// them from `after_step` and from a relaxation's `pause`.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "jamdem/config/run_config.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/protocol/branch_cursor.hpp"
#include "jamdem/protocol/relaxation.hpp"
#include "jamdem/protocol/resolved_run.hpp"

namespace jamdem {

class Branch {
public:
    /// `config` and `resolved` must outlive the branch. `trial_origin`: where the trial the
    /// cursor is in began (a checkpoint inside one).
    Branch(const RunConfig& config, const ResolvedRun& resolved, Simulation sim,
           BranchCursor cursor, std::string timeseries,
           std::optional<Simulation> trial_origin = {});

    Simulation& sim() { return sim_; }
    const Simulation& sim() const { return sim_; }
    BranchCursor& cursor() { return cursor_; }
    const BranchCursor& cursor() const { return cursor_; }
    const std::string& timeseries() const { return timeseries_; }

    /// Begins decompression segment `segment`; false when its end would fall below φ_end.
    bool begin_segment(std::uint64_t segment);
    /// The rest of the current dynamic ramp, step by step; `after_step` after each.
    void run_ramp(const std::function<void()>& after_step);
    /// Relaxation of the branch itself at its volume (relax()'s `resume` and `pause`).
    RelaxationResult relax(const RelaxationConfig& relaxation, const FireProgress* resume,
                           const FirePause& pause);
    /// Quasistatic: an affine jump to φ = `phi`, then relaxation of the branch itself, checked
    /// and recorded. With `resume`, the branch is already at the jump's φ (a checkpoint inside
    /// its relaxation) and the relaxation goes on.
    RelaxationResult jump_to(double phi, const RelaxationConfig& relaxation,
                             const FireProgress* resume, const FirePause& pause);
    /// Steps a dynamic branch still needs from here (its simulated time left over dt).
    double remaining_steps() const;

    /// Begins a trial here (not inside one): the cursor notes it, the branch keeps this state.
    void begin_trial();
    /// Undoes everything since the trial began and ends it; its decompression evaluations
    /// become discarded.
    void undo_trial();
    /// Ends the trial, keeping what it did.
    void keep_trial();
    /// The simulation the current trial began from; null outside a trial.
    Simulation* trial_origin() { return trial_origin_ ? &*trial_origin_ : nullptr; }

private:
    /// Counts `steps` force evaluations of every particle in the current phase.
    void count_steps(std::uint64_t steps);

    const RunConfig& config_;
    const ResolvedRun& resolved_;
    Simulation sim_;
    BranchCursor cursor_;
    std::string timeseries_;
    std::optional<Simulation> trial_origin_;
};

}  // namespace jamdem
