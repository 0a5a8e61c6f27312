#pragma once
/// Command-line options shared by the subcommands that build a bidisperse system, and the
/// checks of their ranges (one-line errors naming the option).
#include <CLI/CLI.hpp>

#include <string>

#include "jamdem/contact/regime.hpp"
#include "jamdem/protocol/bidisperse.hpp"

namespace jamdem::cli {

struct SystemOptions {
    BidisperseSpec spec;
    Material material;
    double restitution = 0.0;  // 0: use the damping γ_n
};

void add_system_options(CLI::App& command, SystemOptions& options);

/// Range checks and the derived material (restitution applied).
Material checked_material(const SystemOptions& options);

/// Species masses, regimes and the regime table for the species present.
struct SystemSummary {
    BidisperseCounts counts;
    std::vector<double> species_mass;
    ContactModel model;
    std::vector<PairRegime> regimes;
};
SystemSummary summarize_system(const BidisperseSpec& spec, const Material& material);
std::string describe(const SystemSummary& summary, const BidisperseSpec& spec, double dt);

}  // namespace jamdem::cli
