#pragma once
/// The analysis results as text for a terminal and as JSON for run summaries and scripts
/// (`jamdem analyze`, the run directory). Keys and units are listed in docs/analysis.md.
/// Species are named L and S when there are at most two (species 0 = large, 1 = small), and
/// s0, s1, ... otherwise.
#include <nlohmann/json.hpp>

#include <string>

#include "jamdem/analysis/jamming.hpp"
#include "jamdem/analysis/state_analysis.hpp"

namespace jamdem {

/// "L", "S" for two species or fewer, else "s<index>".
std::string species_name(int species, int species_count);

/// One state as JSON: counts, C_nm and Z_nm keyed by pair name ("LS"), network fractions,
/// Z*, pressures [Pa] and p·d_L/k_n, energies [J].
nlohmann::json to_json(const StateAnalysis& state);

/// A branch's φ_J (bracket, resolution, pressure cross-check) and second transition.
nlohmann::json to_json(const BranchAnalysis& branch);

/// One state as a few lines for a terminal (what `jamdem analyze` prints per frame).
std::string format_state(const StateAnalysis& state);

/// φ_J with its bracket and pressure fit, and the second transition or its absence.
std::string format_branch(const BranchAnalysis& branch);

}  // namespace jamdem
