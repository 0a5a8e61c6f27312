#pragma once
/// The compression/decompression schedule as pure functions of the config and the step: what
/// ln L_x the box should have after each step of a dynamic ramp, where the quasistatic jumps
/// go, the grid φ_max − m Δφ of the measured states, and the adaptive decompression's test of
/// whether the state changed over an interval. Nothing here holds or changes a simulation.
#include <cstdint>
#include <optional>

#include "jamdem/config/run_config.hpp"
#include "jamdem/protocol/static_state.hpp"

namespace jamdem {

/// A dynamic phase: ln L_x goes from `start` to `target` in `steps` steps. Trivially copyable
/// (a protocol's checkpoint holds it as bytes).
struct LogLengthRamp {
    std::uint64_t steps = 0;
    double start = 0.0;   // ln L_x when the ramp began
    double target = 0.0;  // ln L_x at its end
};

/// Where a ramp's shape puts ln L_x after step `step` (1-based, ≤ ramp.steps): linear in the
/// step (constant true strain rate), or along ½ (1 − cos πx) when `cosine`.
double ramp_log_length(const LogLengthRamp& ramp, std::uint64_t step, bool cosine);

/// Compression from φ = `phi` (box side e^`log_length`) to φ_max at protocol.compression_rate
/// (in units of 1/t_c, the reference contact time; `time_step` in seconds).
LogLengthRamp compression_ramp(const ProtocolConfig& p, double phi, double log_length,
                               double contact_time, double time_step);

/// Decompression segment `segment` (1-based) from φ_max − (segment − 1) Δφ to
/// φ_max − segment Δφ at protocol.decompression_rate, starting from box side e^`log_length`; none when its end
/// falls below φ_end.
std::optional<LogLengthRamp> decompression_ramp(const ProtocolConfig& p, std::uint64_t segment,
                                                double log_length, double contact_time,
                                                double time_step);

/// Simulated time a dynamic branch still needs [s]: the rest of the compression ramp
/// (`compression_steps_left`, 0 once past it) and the decompression from `phi` (φ_max while
/// compressing) to φ_end.
double remaining_dynamic_time(const ProtocolConfig& p, std::uint64_t compression_steps_left,
                              double phi, double contact_time, double time_step);

/// φ of the next quasistatic compression jump from `phi`: by compression_delta_phi (or Δφ),
/// at most to φ_max. The jumps stop once φ_max − φ ≤ 1e-9 (compression_done).
double next_compression_phi(const ProtocolConfig& p, double phi);
bool compression_done(const ProtocolConfig& p, double phi);

/// φ of decompression state m on the grid φ_max − m Δφ, and the last m whose φ ≥ φ_end.
double grid_phi(const ProtocolConfig& p, std::uint64_t m);
std::uint64_t last_grid_index(const ProtocolConfig& p);

/// Adaptive decompression: whether the state changed from `upper` to `lower` (both on the grid,
/// `lower` below): n_L or n_S by protocol.refine_fraction_change, or dp/dφ against the interval
/// from `above` to `upper` (if any) by protocol.refine_slope_change.
bool state_changes(const ProtocolConfig& p, const StaticState& upper, const StaticState& lower,
                   const StaticState* above);

}  // namespace jamdem
