#include "jamdem/protocol/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace jamdem {

double ramp_log_length(const LogLengthRamp& ramp, std::uint64_t step, bool cosine) {
    const double x = static_cast<double>(step) / static_cast<double>(ramp.steps);
    const double shape = cosine ? 0.5 * (1.0 - std::cos(std::numbers::pi * x)) : x;
    return ramp.start + (ramp.target - ramp.start) * shape;
}

LogLengthRamp compression_ramp(const ProtocolConfig& p, double phi, double log_length,
                               double contact_time, double time_step) {
    LogLengthRamp ramp;
    ramp.start = log_length;
    ramp.target = ramp.start - std::log(p.phi_max / phi) / 3.0;
    const double duration = std::log(p.phi_max / phi) * contact_time / p.compression_rate;
    ramp.steps = static_cast<std::uint64_t>(std::ceil(duration / time_step));
    return ramp;
}

std::optional<LogLengthRamp> decompression_ramp(const ProtocolConfig& p, std::uint64_t segment,
                                                double log_length, double contact_time,
                                                double time_step) {
    const double phi_from = p.phi_max - static_cast<double>(segment - 1) * p.delta_phi;
    const double phi_to = p.phi_max - static_cast<double>(segment) * p.delta_phi;
    if (phi_to < p.phi_end - 1e-12) return std::nullopt;
    LogLengthRamp ramp;
    ramp.start = log_length;
    ramp.target = ramp.start + std::log(phi_from / phi_to) / 3.0;
    const double duration = std::log(phi_from / phi_to) * contact_time / p.decompression_rate;
    ramp.steps = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::ceil(duration / time_step)));
    return ramp;
}

double remaining_dynamic_time(const ProtocolConfig& p, std::uint64_t compression_steps_left,
                              double phi, double contact_time, double time_step) {
    return static_cast<double>(compression_steps_left) * time_step +
           std::log(phi / p.phi_end) * contact_time / p.decompression_rate;
}

double next_compression_phi(const ProtocolConfig& p, double phi) {
    const double jump = p.compression_delta_phi > 0.0 ? p.compression_delta_phi : p.delta_phi;
    return std::min(phi + jump, p.phi_max);
}

bool compression_done(const ProtocolConfig& p, double phi) { return p.phi_max - phi <= 1e-9; }

double grid_phi(const ProtocolConfig& p, std::uint64_t m) {
    return p.phi_max - static_cast<double>(m) * p.delta_phi;
}

std::uint64_t last_grid_index(const ProtocolConfig& p) {
    std::uint64_t m = 0;
    while (grid_phi(p, m + 1) >= p.phi_end - 1e-12) ++m;
    return m;
}

bool state_changes(const ProtocolConfig& p, const StaticState& upper, const StaticState& lower,
                   const StaticState* above) {
    if (std::abs(lower.n_large - upper.n_large) >= p.refine_fraction_change ||
        std::abs(lower.n_small - upper.n_small) >= p.refine_fraction_change) {
        return true;
    }
    // The pressure falls linearly with φ while the network stays the same; a change of slope
    // against the interval above marks a change of the network (spheres leaving it, or its
    // end at φ_J, where p reaches 0 inside the interval).
    if (above == nullptr) return false;
    const double slope_above =
        (above->pressure_scaled - upper.pressure_scaled) / (above->phi - upper.phi);
    const double slope = (upper.pressure_scaled - lower.pressure_scaled) / (upper.phi - lower.phi);
    return std::abs(slope - slope_above) >= p.refine_slope_change * std::abs(slope_above);
}

}  // namespace jamdem
