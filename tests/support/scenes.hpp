#pragma once
/// Scenes shared by tests and benchmarks: random systems built directly from arrays (overlaps
/// allowed where a test wants contacts) and the paper's parameters.
#include <cmath>

#include "jamdem/core/rng.hpp"
#include "jamdem/protocol/bidisperse.hpp"

namespace jamdem::test {

/// N spheres at uniformly random positions (overlaps allowed) in a cube sized for packing
/// fraction phi. Bidisperse from (δ, X_S) when polydisperse is false; otherwise radii uniform
/// in [δ r_L, r_L], each its own species class by size (species 0 above the middle, 1 below).
inline Snapshot random_system(std::size_t n, double size_ratio, double x_small, double phi,
                                   std::uint64_t seed, bool polydisperse = false) {
    const Material material;
    Rng rng(seed);
    std::vector<ParticleKind> kinds;
    if (polydisperse) {
        for (std::size_t i = 0; i < n; ++i) {
            const double r = material.large_radius * rng.uniform(size_ratio, 1.0);
            const Species s = r > 0.5 * (1.0 + size_ratio) * material.large_radius ? 0 : 1;
            kinds.push_back({r, material.density, s});
        }
    } else {
        const BidisperseCounts c = bidisperse_counts(n, size_ratio, x_small);
        kinds = bidisperse_kinds(c.large, c.small, size_ratio, material);
    }
    double solid = 0.0;
    for (const auto& k : kinds) solid += Particles::sphere_volume(k.radius);
    const double side = std::cbrt(solid / phi);
    Snapshot out{{}, PeriodicBox({side, side, side})};
    for (const auto& k : kinds) {
        out.particles.add({rng.uniform(0, side), rng.uniform(0, side), rng.uniform(0, side)},
                          k.radius, k.density, k.species);
    }
    return out;
}

/// An FCC crystal of cells³ × 4 spheres of one radius [m] and density 2000 kg/m³, lattice
/// constant a [m], shifted by `shift` (in units of a) and wrapped into its cubic periodic box.
inline Snapshot fcc_crystal(int cells, double a, double radius, Vec3 shift = {}) {
    Snapshot s{{}, PeriodicBox({cells * a, cells * a, cells * a})};
    const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    for (int i = 0; i < cells; ++i) {
        for (int j = 0; j < cells; ++j) {
            for (int k = 0; k < cells; ++k) {
                for (const Vec3& b : basis) {
                    const Vec3 r = (Vec3{double(i), double(j), double(k)} + b + shift) * a;
                    s.particles.add(s.box.wrap(r), radius, 2000.0, 0);
                }
            }
        }
    }
    return s;
}

/// Velocities with components uniform in [−speed, speed].
inline void randomize_velocities(Particles& p, double speed, std::uint64_t seed) {
    Rng rng(seed);
    for (auto& v : p.velocity) {
        v = {rng.uniform(-speed, speed), rng.uniform(-speed, speed), rng.uniform(-speed, speed)};
    }
}

inline Vec3 total_momentum(const Particles& p) {
    Vec3 m{};
    for (std::size_t i = 0; i < p.size(); ++i) m += p.velocity[i] * (1.0 / p.inv_mass[i]);
    return m;
}

}  // namespace jamdem::test
