#pragma once
/// Where the decompression branch (run.hpp) is in its schedule and what it has spent: its
/// phase, its place on the current ramp or grid, the wall time over sessions and the force
/// evaluations and wall time by phase, and where a checkpoint inside a relaxation or an
/// adaptive interval fell. The cursor is the protocol's checkpoint block "branch", version 3:
/// the struct's raw bytes (checkpoint.hpp's raw_block), so a change of its layout is a new
/// version. Version 2 held the first 120 bytes (no checkpoint inside a relaxation), version 1
/// (and format-2 checkpoints) the first 88, without the seconds by phase. It is plain data and
/// does nothing.
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "jamdem/config/run_config.hpp"
#include "jamdem/dynamics/fire.hpp"
#include "jamdem/protocol/checkpoint.hpp"
#include "jamdem/protocol/schedule.hpp"

namespace jamdem {

enum class BranchPhase : std::uint32_t { compress = 0, relax_max = 1, decompress = 2, done = 3 };

/// The phase as a progress line names it.
const char* phase_name(BranchPhase phase);

struct BranchCursor {
    BranchPhase phase = BranchPhase::compress;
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
    // Wall time [s] by phase, accumulated over sessions like wall_seconds, which they sum to;
    // the sessions before a resume from a version-1 cursor are in wall_seconds only.
    double start_seconds = 0.0;  // the random start, up to the first step
    double compression_seconds = 0.0;
    double relaxation_seconds = 0.0;  // at φ_max
    double decompression_seconds = 0.0;
    // A checkpoint inside a relaxation of the branch (a quasistatic jump's, the branch at its φ
    // already, or the one at φ_max): `relaxation` is where it was.
    std::uint32_t relaxing = 0;
    // Adaptive decompression: inside a coarse interval's trial (the checkpoint keeps the state it
    // began from), with the time series' length and the decompression evaluations there.
    std::uint32_t in_trial = 0;
    FireProgress relaxation;  // (damped relaxations: the steps alone)
    std::uint64_t trial_series_length = 0;
    std::uint64_t trial_evaluations = 0;
    // Adaptive decompression: the last grid index of the interval being walked at delta_phi
    // (0: none).
    std::uint64_t fine_until = 0;

    /// Adds `evaluations` to the counter of the current phase (none once done).
    void count(std::uint64_t evaluations);
    /// Adds `seconds` to the wall time of the current phase (the decompression's once done).
    void add_seconds(double seconds);
};
// The layout is the block's: a change of either struct is a new version.
static_assert(std::is_trivially_copyable_v<FireProgress> && sizeof(FireProgress) == 32);
static_assert(std::is_trivially_copyable_v<BranchCursor> && sizeof(BranchCursor) == 184);

/// Throws InputError naming `origin` unless `cursor` is a place the branch of `protocol` can be
/// in: a known phase, a relaxation or adaptive interval only where there are some, within the
/// grid and the step limit (a corrupt block read from a checkpoint).
void check_cursor(const BranchCursor& cursor, const ProtocolConfig& protocol,
                  std::uint64_t max_steps, const std::string& origin);

/// summary.json's force evaluations by phase, in its order.
std::vector<std::pair<std::string, std::uint64_t>> force_evaluations(const BranchCursor& cursor);
/// summary.json's wall seconds by phase, in its order.
std::vector<std::pair<std::string, double>> phase_seconds(const BranchCursor& cursor);

/// The cursor as the checkpoint's protocol block, and back (throws InputError naming `origin`
/// when the block is another protocol's or another version's).
ProtocolBlock cursor_block(const BranchCursor& cursor);
BranchCursor read_cursor_block(const ProtocolBlock& block, const std::string& origin);

}  // namespace jamdem
