#pragma once
/// What a RunConfig implies once, before any step: species counts, the contact model and its
/// regimes, time step and skin, checked together (throws InputError naming the key), and the
/// simulation's and the relaxation pool's thread counts. Every protocol starts from these.
#include <cstddef>
#include <vector>

#include "jamdem/config/run_config.hpp"
#include "jamdem/contact/regime.hpp"
#include "jamdem/dynamics/simulation.hpp"

namespace jamdem {

/// Quantities derived once from a RunConfig (checked: throws InputError).
struct ResolvedRun {
    std::size_t large = 0;
    std::size_t small = 0;
    double x_small = 0.0;            // realised after rounding
    std::vector<double> species_mass;
    ContactModel model;
    std::vector<PairRegime> regimes;
    double time_step = 0.0;          // [s]
    double skin = 0.0;               // [m]
    double reference_contact_time = 0.0;  // t_c of the pair of the largest species present [s]
    double energy_scale = 0.0;       // k_n d_L² [J]

    std::size_t particles() const { return large + small; }
};

ResolvedRun resolve_run(const RunConfig& config);

/// The simulation's parameters; dynamics.threads = 0 becomes the hardware threads.
SimulationParams simulation_params(const RunConfig& config, const ResolvedRun& resolved);

/// Relaxation workers: output.threads, or (0) as many as leave each a team of dynamics.threads,
/// so that the branch's team and the relaxing copies' teams do not crowd the cores (more
/// threads than cores make every team wait for descheduled members).
int relaxation_workers(const RunConfig& config, const ResolvedRun& resolved);

}  // namespace jamdem
