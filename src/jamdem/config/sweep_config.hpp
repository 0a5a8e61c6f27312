#pragma once
/// SweepConfig: a sweep file's [sweep] section (the grid of δ, X_S and seeds) and its base run
/// config; protocol/sweep.hpp runs it, io/config.hpp reads it.
#include <cstdint>
#include <string>
#include <vector>

#include "jamdem/config/run_config.hpp"

namespace jamdem {

struct SweepConfig {
    RunConfig base;                  // every [section] of the sweep file but [sweep]
    std::vector<double> size_ratios;
    std::vector<double> x_small;
    std::vector<std::uint64_t> seeds;
    std::string directory = "sweep";
    double furnas_phi_rcp = 0.64;    // φ_RCP of the Furnas curve written beside the results
};

}  // namespace jamdem
