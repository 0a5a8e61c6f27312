#pragma once
/// StaticState: one relaxed state of the decompression branch and what was measured on it.
/// Trivially copyable, so checkpoints store it as raw bytes.
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "jamdem/analysis/jamming.hpp"
#include "jamdem/analysis/state_analysis.hpp"
#include "jamdem/protocol/relaxation.hpp"

namespace jamdem {

struct StaticState {
    std::uint64_t index = 0;         // 0 at φ_max, then one per Δφ
    std::uint64_t branch_step = 0;   // step of the branch it was copied from
    double phi = 0.0;
    double pressure = 0.0;               // [Pa], virial with kinetic part
    double pressure_scaled = 0.0;        // p d_L / k_n
    double kinetic_energy = 0.0;         // [J]
    double potential_energy = 0.0;       // [J]
    std::uint64_t contacts = 0;
    double z = 0.0;                      // 2 C / N, all particles
    double z_ll = 0.0, z_ls = 0.0, z_sl = 0.0, z_ss = 0.0;  // Z_nm = C_nm / N_n
    double z_mix = 0.0;                  // (C_LS + C_SL) / N
    double n_large = 0.0;                // n_L: fraction of large particles in the network
    double n_small = 0.0;                // n_S
    double z_network = 0.0;              // Z*: mean contact number of the non-rattlers
    std::uint64_t rattlers = 0;
    double max_relative_overlap = 0.0;
    std::uint64_t relaxation_steps = 0;
    bool converged = false;
};
static_assert(std::is_trivially_copyable_v<StaticState>);

/// The one way a static state is made: from the analysis `a` of a state relaxed by `r`, taken
/// as state `index` of the branch at its step `branch_step`.
StaticState static_state(const StateAnalysis& a, std::uint64_t index, std::uint64_t branch_step,
                         const RelaxationResult& r);

/// The branch analysis' view of a state. Without large particles (X_S = 1) the small ones
/// carry the network, so n_S stands in for n_L.
BranchState branch_state(const StaticState& s, bool large_present);

/// φ_J, φ_J^c, ... of `states` (any order) of a run of `large` and `small` spheres.
BranchAnalysis analyze_static_states(const std::vector<StaticState>& states, std::size_t large,
                                     std::size_t small);

/// The CSV header and one row (full precision).
std::string static_state_csv_header();
std::string static_state_csv_row(const StaticState& s);
/// The states of a states.csv text, as written above (bit for bit: %.17g round-trips).
/// Throws InputError naming `origin` and the line when the text is not such a table.
std::vector<StaticState> parse_static_state_csv(const std::string& text, const std::string& origin);

}  // namespace jamdem
