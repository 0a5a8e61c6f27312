#include "jamdem/protocol/health.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "jamdem/core/error.hpp"

namespace jamdem {

void check_health(Simulation& sim, const Observables& o, const RunConfig& config,
                  const ResolvedRun& resolved) {
    const Particles& p = sim.particles();
    const std::uint64_t step = sim.step_count();
    if (!std::isfinite(o.kinetic_energy) || !std::isfinite(o.potential_energy)) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec3& r = p.position[i];
            const Vec3& v = p.velocity[i];
            if (!std::isfinite(r.x + r.y + r.z + v.x + v.y + v.z)) {
                throw SimulationError(fmt::format(
                    "step {}: particle {} has a non-finite position or velocity; lower "
                    "dynamics.time_step (now {:.4g} s) or the rates",
                    step, p.tag[i] + 1, resolved.time_step));
            }
        }
        throw SimulationError(fmt::format("step {}: non-finite energy", step));
    }
    if (o.max_relative_overlap > config.health.max_relative_overlap) {
        // Name the pair: the deepest overlap among the listed pairs.
        const PairList& list = sim.neighbors().pairs();
        const auto shift = image_shifts(sim.box());
        double deepest = -1.0;
        Index a = 0, b = 0;
        for (Index i = 0; i + 1 < list.offsets.size(); ++i) {
            for (Index k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
                const Index j = list.neighbors[k];
                const double r = norm(p.position[i] - p.position[j] + shift[list.image[k]]);
                const double rel = (p.radius[i] + p.radius[j] - r) / std::min(p.radius[i], p.radius[j]);
                if (rel > deepest) {
                    deepest = rel;
                    a = p.tag[i];
                    b = p.tag[j];
                }
            }
        }
        throw SimulationError(fmt::format(
            "step {}: particles {} and {} overlap by {:.3g} of the smaller radius (limit "
            "health.max_relative_overlap = {}) at φ = {:.4f}; compress more slowly "
            "(protocol.compression_rate) or lower protocol.phi_max",
            step, a + 1, b + 1, o.max_relative_overlap, config.health.max_relative_overlap,
            o.packing_fraction));
    }
    const double min_radius = resolved.small > 0
                                  ? config.material.large_radius * config.system.size_ratio
                                  : config.material.large_radius;
    const double blow_up = static_cast<double>(p.size()) * config.material.stiffness *
                           std::pow(0.1 * min_radius, 2);
    if (o.kinetic_energy > blow_up) {
        throw SimulationError(fmt::format(
            "step {}: kinetic energy {:.4g} J exceeds N k_n (0.1 r_min)² = {:.4g} J: the "
            "integration is unstable; lower dynamics.time_step (now {:.4g} s)",
            step, o.kinetic_energy, blow_up, resolved.time_step));
    }
}

}  // namespace jamdem
