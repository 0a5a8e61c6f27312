#pragma once
/// StaticState: one relaxed state of the decompression branch and what was measured on it.
/// Trivially copyable, so checkpoints store it as raw bytes.
#include <cstdint>
#include <string>
#include <type_traits>

namespace jamdem {

struct StaticState {
    std::uint64_t index = 0;         // 0 at φ_max, then one per Δφ
    std::uint64_t branch_step = 0;   // step of the branch it was copied from
    double phi = 0.0;
    double pressure = 0.0;               // [Pa], virial
    double pressure_scaled = 0.0;        // p d_L / k_n
    double kinetic_energy = 0.0;         // [J]
    double potential_energy = 0.0;       // [J]
    std::uint64_t contacts = 0;
    double contact_number = 0.0;         // Z = 2 C / N, all particles
    std::uint64_t relaxation_steps = 0;
    bool converged = false;
};
static_assert(std::is_trivially_copyable_v<StaticState>);

/// The CSV header and one row (full precision).
std::string static_state_csv_header();
std::string static_state_csv_row(const StaticState& s);

}  // namespace jamdem
