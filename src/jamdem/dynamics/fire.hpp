#pragma once
/// FireMinimizer: FIRE 2.0 energy minimisation with semi-implicit Euler steps (Bitzek et al.,
/// PRL 97, 170201, 2006; Guénolé et al., Comput. Mater. Sci. 175, 109584, 2020, Algorithm 2,
/// with their recommended parameters), one pass of a ParticleTeam per FIRE step.
/// Each particle's inertia is m (R_max/R), so that a large sphere touching many small ones
/// relaxes at the same pace as they do. Sums over particles are taken per slab, then over the
/// slabs in order, so results do not depend on the thread count.
#include <cstdint>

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

class FireMinimizer {
public:
    explicit FireMinimizer(const MinimizeSettings& settings) : settings_(settings) {}

    /// Minimises the energy of `elastic` (a model without dashpots) at fixed box from rest,
    /// and leaves the particles at rest. md_time_step: the MD step of the real masses [s],
    /// which sets FIRE's initial step.
    MinimizeResult minimize(ParticleTeam& team, const ContactModel& elastic,
                            double md_time_step) const;

private:
    MinimizeSettings settings_;
};

}  // namespace jamdem
