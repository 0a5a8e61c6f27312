#include "jamdem/protocol/relaxation.hpp"

#include <algorithm>

namespace jamdem {

bool is_static(const Observables& o, std::size_t particles, const RelaxationConfig& config,
               double energy_scale) {
    return o.kinetic_energy <= config.kinetic_ratio * o.potential_energy ||
           o.kinetic_energy <= static_cast<double>(particles) * config.kinetic_floor * energy_scale;
}

RelaxationResult relax(Simulation& sim, const RelaxationConfig& config, double energy_scale,
                       const FireProgress* resume, const FirePause& pause) {
    RelaxationResult result;
    if (config.method == RelaxationMethod::fire) {
        MinimizeSettings settings;
        settings.force_ratio = config.force_ratio;
        settings.energy_floor = config.potential_floor * energy_scale;
        settings.max_steps = config.max_steps;
        settings.check_every = config.check_every;
        const MinimizeResult m = sim.minimize(settings, resume, pause);
        result.steps = m.steps;
        result.converged = m.converged;
        result.final = sim.observe();
        return result;
    }
    const std::size_t n = sim.particles().size();
    result.steps = resume ? resume->steps : 0;
    // A resumed relaxation made its check at this step before it was paused.
    for (bool checked = resume != nullptr;; checked = false) {
        if (!checked) {
            result.final = sim.observe();
            result.converged = is_static(result.final, n, config, energy_scale);
            if (result.converged || result.steps >= config.max_steps) return result;
            if (pause) pause({result.steps});
        }
        const std::uint64_t chunk = std::min(config.check_every, config.max_steps - result.steps);
        sim.run(chunk);
        result.steps += chunk;
    }
}

}  // namespace jamdem
