#pragma once
/// Branch: the decompression branch's own trajectory (run.hpp), that is its simulation, its
/// cursor (branch_cursor.hpp) and its time series, moved in the schedule's two ways. A dynamic
/// ramp steps the box along ramp_log_length, checks health every health.check_every steps and
/// records a row every output.timeseries_every; a quasistatic jump deforms the box at once and
/// relaxes the branch itself, then checks and records it. Every step's force evaluations count
/// in the cursor's phase. A trial (adaptive decompression) can be undone: the simulation, the
/// rows and the counts go back to where it began, and its evaluations count as discarded.
/// Checkpoints, static states and the caller's hooks are not its business: the driver runs
/// them from `after_step`.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "jamdem/config/run_config.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/protocol/branch_cursor.hpp"
#include "jamdem/protocol/relaxation.hpp"
#include "jamdem/protocol/resolved_run.hpp"

namespace jamdem {

class Branch {
public:
    /// `config` and `resolved` must outlive the branch.
    Branch(const RunConfig& config, const ResolvedRun& resolved, Simulation sim,
           BranchCursor cursor, std::string timeseries);

    Simulation& sim() { return sim_; }
    const Simulation& sim() const { return sim_; }
    BranchCursor& cursor() { return cursor_; }
    const BranchCursor& cursor() const { return cursor_; }
    const std::string& timeseries() const { return timeseries_; }

    /// Counts `steps` force evaluations of every particle in the current phase.
    void count_steps(std::uint64_t steps);
    /// Begins decompression segment `segment`; false when its end would fall below φ_end.
    bool begin_segment(std::uint64_t segment);
    /// The rest of the current dynamic ramp, step by step; `after_step` after each.
    void run_ramp(const std::function<void()>& after_step);
    /// Quasistatic: an affine jump to φ = `phi`, then relaxation of the branch itself.
    RelaxationResult jump_to(double phi, const RelaxationConfig& relaxation);
    /// Steps a dynamic branch still needs from here (its simulated time left over dt).
    double remaining_steps() const;

    /// Where a trial began.
    struct Trial {
        Simulation sim;
        std::size_t series_length = 0;
        std::uint64_t decompression_evaluations = 0;
    };
    Trial begin_trial() const {
        return {sim_, timeseries_.size(), cursor_.decompression_evaluations};
    }
    /// Undoes everything since `trial` began; its decompression evaluations become discarded.
    void undo(Trial trial);

private:
    const RunConfig& config_;
    const ResolvedRun& resolved_;
    Simulation sim_;
    BranchCursor cursor_;
    std::string timeseries_;
};

}  // namespace jamdem
