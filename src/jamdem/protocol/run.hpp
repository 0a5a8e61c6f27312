#pragma once
/// One run = one packing: (δ, X_S, N, seed) → a decompression branch of static states, in a run
/// directory. Phases (docs/protocol.md):
///   1. random start: overlap-free random insertion at φ_0, large spheres first;
///   2. compression: affine isotropic box deformation every step to φ_max, at a constant true
///      strain rate or along a cosine ramp; then relaxation at φ_max;
///   3. decompression at a constant true strain rate to φ_end, in segments of Δφ;
///   4. at φ_max and at the end of every segment a copy of the state is relaxed at fixed volume
///      (on a worker thread) and measured; the branch itself continues untouched.
/// Checkpoints every output.checkpoint_every steps and at phase ends; running again on the same
/// directory resumes from the last one and gives bit-identical results.
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "jamdem/config/run_config.hpp"
#include "jamdem/protocol/resolved_run.hpp"
#include "jamdem/protocol/static_state.hpp"

namespace jamdem {

/// What a progress line shows.
struct RunProgress {
    std::string phase;
    double phi = 0.0;
    double steps_per_second = 0.0;
    double eta_seconds = 0.0;   // of the whole run; < 0 when unknown
    std::size_t states = 0;     // static states measured so far
};

struct RunOutcome {
    bool resumed = false;
    bool already_complete = false;
    std::vector<StaticState> states;  // in the order of the branch (decreasing φ)
    BranchAnalysis branch;            // φ_J, φ_J^c, ... (analysis/jamming.hpp)
    double wall_seconds = 0.0;
};

/// Thrown by execute_run() when its `cancelled` hook returns true.
struct RunCancelled : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Runs (or resumes, or reports as complete) the run of `config` in config.output.directory.
/// `cancelled`, if given, is polled every 500 steps of a ramp, at every check inside a relaxation
/// of the branch and after each quasistatic jump; when it
/// returns true the run waits for its state workers and throws RunCancelled, leaving its last
/// checkpoint: running again resumes from there, with results identical to an uninterrupted
/// run (a checkpoint written at the moment of cancellation would not give them: its neighbor
/// rebuild changes the trajectory).
RunOutcome execute_run(const RunConfig& config,
                       const std::function<void(const RunProgress&)>& report = {},
                       const std::function<bool()>& cancelled = {});

/// The outcome execute_run() would report for the finished run of `config` in
/// config.output.directory, read back without computing or locking anything; nullopt when the
/// directory holds no finished run of this configuration yet (none, or one in progress).
/// Throws InputError naming the directory when it holds a run of another configuration.
std::optional<RunOutcome> read_finished_run(const RunConfig& config);

}  // namespace jamdem
