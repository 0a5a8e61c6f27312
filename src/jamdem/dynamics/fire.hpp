#pragma once
/// FireMinimizer: FIRE 2.0 energy minimisation with semi-implicit Euler steps (Bitzek et al.,
/// PRL 97, 170201, 2006; Guénolé et al., Comput. Mater. Sci. 175, 109584, 2020, Algorithm 2,
/// with their recommended parameters), one pass of a ParticleTeam per FIRE step.
/// Each particle's inertia is m (R_max/R), so that a large sphere touching many small ones
/// relaxes at the same pace as they do. Sums over particles are taken per slab, then over the
/// slabs in order, so results do not depend on the thread count.
#include <cstdint>
#include <functional>

#include "jamdem/dynamics/particle_team.hpp"

namespace jamdem {

/// When FIRE minimisation stops.
struct MinimizeSettings {
    double force_ratio = 1e-4;    // converged: RMS net force ≤ this × mean contact force,
    double energy_floor = 0.0;    // or E_pot ≤ N × this [J], or no contact left (unjammed)
    std::uint64_t max_steps = 0;  // give up after these steps
    std::uint64_t check_every = 100;
};

struct MinimizeResult {
    std::uint64_t steps = 0;
    bool converged = false;
};

/// Where a minimisation is between two steps: with the particles' positions and velocities,
/// what it needs to go on bit for bit (a checkpoint inside a long minimisation).
struct FireProgress {
    std::uint64_t steps = 0;     // FIRE steps taken
    double dt = 0.0;             // the next step's time step [s]
    double alpha = 0.0;          // the next step's mixing
    std::uint64_t positive = 0;  // steps since the power F·v was last negative
};

/// Called at every convergence check that does not end the minimisation, before the next step.
/// A state saved there continues bit for bit only if the list was rebuilt right before saving
/// (a checkpoint does): the minimisation then recomputes the forces from the new list, as one
/// resumed from that state does after building its list on load.
using FirePause = std::function<void(const FireProgress&)>;

class FireMinimizer {
public:
    explicit FireMinimizer(const MinimizeSettings& settings) : settings_(settings) {}

    /// Minimises the energy of `elastic` (a model without dashpots) at fixed box from rest,
    /// and leaves the particles at rest. md_time_step: the MD step of the real masses [s],
    /// which sets FIRE's initial step. With `resume`, goes on from the check at which `pause`
    /// was given that progress instead, the velocities those of the team's particles; the
    /// result's steps count from the minimisation's start.
    MinimizeResult minimize(ParticleTeam& team, const ContactModel& elastic, double md_time_step,
                            const FireProgress* resume = nullptr,
                            const FirePause& pause = {}) const;

private:
    MinimizeSettings settings_;
};

}  // namespace jamdem
