#pragma once
/// Relaxation to a static state at fixed volume, by one of two methods (RelaxationConfig):
/// damped: plain damped dynamics (the drag and dashpots of the model) until
///   E_kin ≤ kinetic_ratio · E_pot   (a state with a force network), or
///   E_kin ≤ N · kinetic_floor · k_n d_L²   (a state without one: E_pot ≈ 0);
/// fire: FIRE energy minimisation (Simulation::minimize) until the RMS net force is
///   force_ratio × the mean contact force, or E_pot ≤ N · potential_floor · k_n d_L², or no
///   contact is left.
/// Checked every check_every steps, at most max_steps steps.
#include <cstdint>

#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/config/run_config.hpp"

namespace jamdem {

struct RelaxationResult {
    std::uint64_t steps = 0;
    bool converged = false;
    Observables final;  // of the relaxed state
};

/// Relaxes `sim` in place. energy_scale = k_n d_L² [J] sets the absolute floor. `pause` is
/// called at every check that does not end the relaxation, with where it is (for damped
/// dynamics only the steps count); given that progress as `resume`, a relaxation of the state
/// saved there goes on bit for bit. step_count() is up to date when `pause` is called.
RelaxationResult relax(Simulation& sim, const RelaxationConfig& config, double energy_scale,
                       const FireProgress* resume = nullptr, const FirePause& pause = {});

/// Whether `o` satisfies the static criterion.
bool is_static(const Observables& o, std::size_t particles, const RelaxationConfig& config,
               double energy_scale);

}  // namespace jamdem
