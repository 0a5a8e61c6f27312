#pragma once
/// RunStore: what a protocol keeps of its run, behind one door. A protocol says what to keep
/// (its opaque checkpoint block, the time series text, the static states, the snapshot of a
/// measured state, the summary's counts); the store decides the files, their formats, the
/// directory's lock and whether a directory holds a resumable or finished run of this
/// configuration. The run directory (protocol/run_directory.hpp) is the one store; a protocol
/// reaches it only through this interface, so a new protocol touches neither the checkpoint
/// format nor the directory code.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "jamdem/analysis/state_analysis.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/protocol/checkpoint.hpp"
#include "jamdem/protocol/static_state.hpp"
#include "jamdem/state/snapshot.hpp"

namespace jamdem {

/// What a store held for this configuration when the run opened it.
struct SavedRun {
    enum class Kind { fresh, checkpoint, finished };
    Kind kind = Kind::fresh;
    std::string origin;     // the checkpoint's file (kind checkpoint), for messages on its block
    Checkpoint checkpoint;  // kind checkpoint: of this configuration and these particles
    std::vector<StaticState> states;  // kind finished: the run's states, read back
    double wall_seconds = 0.0;        // kind finished: the wall time the run took
};

/// The counts of a finished run that its protocol knows: summary.json's steps, force
/// evaluations (steps × N) by phase, in the order given (the store adds their total), and the
/// wall time over all sessions.
struct RunSummary {
    std::uint64_t steps = 0;
    std::vector<std::pair<std::string, std::uint64_t>> force_evaluations;
    // Parts of wall_seconds by phase (branch_cursor.hpp: all of it but for sessions before a
    // resume from a version-1 checkpoint).
    std::vector<std::pair<std::string, double>> phase_seconds;
    double wall_seconds = 0.0;
    // Two-thread passes of the branch's simulation, on the threads' copies and in place, since
    // this process started the run or resumed it (dynamics.exchange).
    std::uint64_t passes_on_copies = 0;
    std::uint64_t passes_in_place = 0;
};

class RunStore {
public:
    virtual ~RunStore() = default;
    /// Takes the run's place (a run directory: its lock, held until the store is destroyed)
    /// and says what it holds. Throws InputError when it holds a run of another configuration
    /// or a checkpoint this jamdem cannot read, BusyError when another process holds it.
    virtual SavedRun open() = 0;
    /// The random start of a fresh run.
    virtual void save_start(const Snapshot& start) = 0;
    /// The files of measured state `state` (taken at branch step `step`) when output.snapshot_every
    /// asks for them. Safe to call from several threads at once, for different states.
    virtual void save_snapshot(const StaticState& state, const Snapshot& snapshot,
                               const StateAnalysis& analysis, std::uint64_t step) = 0;
    /// A checkpoint: `sim` (after rebuilding its neighbor list, as the resumed run does on load,
    /// so that both continue with the same list and bits), the protocol's block, the time series
    /// and the states, each file written atomically; `kept` (may be null), an earlier state the
    /// protocol may go back to, list rebuilt alike.
    virtual void save_checkpoint(Simulation& sim, const ProtocolBlock& protocol,
                                 const std::string& timeseries,
                                 const std::vector<StaticState>& states, Simulation* kept) = 0;
    /// Marks the run finished: summary.json with `states`' branch analysis (φ_J, φ_J^c).
    virtual void save_summary(const RunSummary& summary,
                              const std::vector<StaticState>& states) = 0;
};

/// timeseries.csv's header and one row: the observables `o` at `step` of a protocol phase
/// numbered `phase` (time = step × time_step).
std::string timeseries_header();
std::string timeseries_row(std::uint64_t step, double time_step, int phase, const Observables& o);

}  // namespace jamdem
