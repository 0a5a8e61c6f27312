#include "jamdem/state/initial_packing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "jamdem/core/error.hpp"
#include "jamdem/core/rng.hpp"

namespace jamdem {

BidisperseCounts bidisperse_counts(std::size_t total, double size_ratio, double x_small) {
    BidisperseCounts c;
    if (size_ratio >= 1.0 || x_small <= 0.0) {
        c.large = total;
    } else if (x_small >= 1.0) {
        c.small = total;
    } else {
        const double small_per_large = x_small / (1.0 - x_small) / std::pow(size_ratio, 3);
        c.large = static_cast<std::size_t>(
            std::llround(static_cast<double>(total) / (1.0 + small_per_large)));
        c.small = total - c.large;
    }
    c.x_small = small_volume_fraction(c.large, c.small, size_ratio);
    return c;
}

double small_volume_fraction(std::size_t large, std::size_t small, double size_ratio) {
    const double vs = static_cast<double>(small) * std::pow(size_ratio, 3);
    return vs / (static_cast<double>(large) + vs);
}

Snapshot random_packing(const std::vector<ParticleKind>& kinds, double phi, double speed,
                             std::uint64_t seed, int max_attempts) {
    double solid = 0.0;
    double max_radius = 0.0;
    for (const auto& k : kinds) {
        solid += Particles::sphere_volume(k.radius);
        max_radius = std::max(max_radius, k.radius);
    }
    const double side = std::cbrt(solid / phi);
    Snapshot out{{}, PeriodicBox({side, side, side})};

    // One grid of cells at least 2 R_max wide: a particle checks the cells its reach
    // R_i + R_max overlaps. Each cell keeps its particles' positions and radii itself, so that
    // a check reads one buffer per cell instead of one random place in the particle arrays per
    // neighbour (at 10⁶ particles those are cache misses, one per neighbour).
    struct Placed {
        Vec3 position;
        double radius;
    };
    const int cells = std::max(1, static_cast<int>(side / (2.0 * max_radius)));
    const double cell_size = side / cells;
    std::vector<std::vector<Placed>> grid(static_cast<std::size_t>(cells) * cells * cells);
    auto cell_of = [&](double x) { return std::min(cells - 1, static_cast<int>(x / cell_size)); };
    auto wrap_cell = [&](int c) { return ((c % cells) + cells) % cells; };

    Rng rng(seed);
    for (std::size_t n = 0; n < kinds.size(); ++n) {
        const ParticleKind& kind = kinds[n];
        const double reach = kind.radius + max_radius;
        const int span = std::min(cells, 2 * static_cast<int>(std::ceil(reach / cell_size)) + 1);
        bool placed = false;
        for (int attempt = 0; attempt < max_attempts && !placed; ++attempt) {
            const Vec3 r{rng.uniform(0.0, side), rng.uniform(0.0, side), rng.uniform(0.0, side)};
            const int cx = cell_of(r.x), cy = cell_of(r.y), cz = cell_of(r.z);
            const int lo = -(span / 2);
            bool free = true;
            for (int dz = lo; dz < lo + span && free; ++dz) {
                for (int dy = lo; dy < lo + span && free; ++dy) {
                    for (int dx = lo; dx < lo + span && free; ++dx) {
                        const auto cell = static_cast<std::size_t>(
                            (wrap_cell(cz + dz) * cells + wrap_cell(cy + dy)) * cells +
                            wrap_cell(cx + dx));
                        for (const Placed& other : grid[cell]) {
                            const Vec3 d = out.box.minimum_image(r - other.position);
                            const double contact = kind.radius + other.radius;
                            if (norm2(d) < contact * contact) {
                                free = false;
                                break;
                            }
                        }
                    }
                }
            }
            if (!free) continue;
            out.particles.add(r, kind.radius, kind.density, kind.species);
            out.particles.velocity.back() = {rng.uniform(-speed, speed),
                                             rng.uniform(-speed, speed),
                                             rng.uniform(-speed, speed)};
            grid[static_cast<std::size_t>((cz * cells + cy) * cells + cx)].push_back(
                {r, kind.radius});
            placed = true;
        }
        if (!placed) {
            throw InputError(fmt::format(
                "initial_phi = {} is too high: particle {} of {} (radius {:.4g} m) found no free "
                "spot in {} random tries; lower initial_phi (random sequential insertion "
                "saturates near 0.38 for monodisperse spheres)",
                phi, n + 1, kinds.size(), kind.radius, max_attempts));
        }
    }
    return out;
}

}  // namespace jamdem
