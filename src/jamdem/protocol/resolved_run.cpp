#include "jamdem/protocol/resolved_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "jamdem/core/error.hpp"
#include "jamdem/protocol/bidisperse.hpp"

namespace jamdem {

ResolvedRun resolve_run(const RunConfig& config) {
    const SystemConfig& sys = config.system;
    const Material& mat = config.material;
    ResolvedRun r;
    if (sys.large_particles > 0) {
        r.large = sys.large_particles;
        const double per_large = sys.size_ratio >= 1.0 || sys.x_small <= 0.0
                                     ? 0.0
                                     : sys.x_small / (1.0 - sys.x_small) / std::pow(sys.size_ratio, 3);
        r.small = static_cast<std::size_t>(std::llround(static_cast<double>(r.large) * per_large));
    } else {
        const BidisperseCounts c = bidisperse_counts(sys.particles, sys.size_ratio, sys.x_small);
        r.large = c.large;
        r.small = c.small;
    }
    if (r.large + r.small < 2) {
        throw InputError("system.particles: the run needs at least 2 particles");
    }
    r.x_small = small_volume_fraction(r.large, r.small, sys.size_ratio);
    const double large_mass = mat.density * Particles::sphere_volume(mat.large_radius);
    r.species_mass = {r.large > 0 ? large_mass : 0.0,
                      r.small > 0 ? large_mass * std::pow(sys.size_ratio, 3) : 0.0};
    r.model = make_contact_model(mat, r.species_mass);
    r.regimes = pair_regimes(r.model, r.species_mass, mat.drag);
    r.time_step = config.dynamics.time_step > 0.0 ? config.dynamics.time_step
                                                  : default_time_step(r.regimes);
    check_time_step(r.time_step, r.regimes, "dynamics.time_step");
    const double smallest_radius = r.small > 0 ? mat.large_radius * sys.size_ratio : mat.large_radius;
    r.skin = config.dynamics.skin > 0.0 ? config.dynamics.skin : 0.5 * 2.0 * smallest_radius;
    // Regimes are listed large-large first; with no large particles the first row is small-small.
    r.reference_contact_time = r.regimes.front().contact_time;
    r.energy_scale = mat.stiffness * 4.0 * mat.large_radius * mat.large_radius;

    // The densest box must still hold the minimum-image convention of the neighbor search.
    const double solid = static_cast<double>(r.large) * Particles::sphere_volume(mat.large_radius) +
                         static_cast<double>(r.small) *
                             Particles::sphere_volume(mat.large_radius * sys.size_ratio);
    const double side = std::cbrt(solid / config.protocol.phi_max);
    const double needed = 2.0 * (2.0 * (r.large > 0 ? mat.large_radius : smallest_radius) + r.skin);
    if (side <= needed) {
        throw InputError(fmt::format(
            "system.particles: {} large and {} small spheres make a box of {:.3g} large "
            "diameters at protocol.phi_max; at least {:.3g} are needed: use more particles",
            r.large, r.small, side / (2.0 * mat.large_radius), needed / (2.0 * mat.large_radius)));
    }
    return r;
}

SimulationParams simulation_params(const RunConfig& config, const ResolvedRun& resolved) {
    const int threads = config.dynamics.threads > 0
                            ? config.dynamics.threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    return {resolved.time_step, config.material.drag, resolved.skin, threads,
            config.dynamics.exchange};
}

int relaxation_workers(const RunConfig& config, const ResolvedRun& resolved) {
    if (config.output.threads > 0) return config.output.threads;
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()) /
                           simulation_params(config, resolved).threads);
}

}  // namespace jamdem
