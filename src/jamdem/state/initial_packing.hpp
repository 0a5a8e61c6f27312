#pragma once
/// Building a system: species counts from (δ, X_S, N) and an overlap-free random start.
/// Species 0 is large (L), species 1 small (S), as in the paper.
#include <cstdint>
#include <vector>

#include "jamdem/state/snapshot.hpp"

namespace jamdem {

struct BidisperseCounts {
    std::size_t large = 0;
    std::size_t small = 0;
    double x_small = 0.0;  // X_S realised after rounding
};

/// N_L = round(N / (1 + X_S δ⁻³ / (1 − X_S))), N_S = N − N_L, from
/// X_S = N_S δ³ / (N_L + N_S δ³). δ = 1 or X_S = 0 gives one species.
BidisperseCounts bidisperse_counts(std::size_t total, double size_ratio, double x_small);

/// Realised X_S = N_S δ³ / (N_L + N_S δ³).
double small_volume_fraction(std::size_t large, std::size_t small, double size_ratio);

/// A particle to be placed: radius [m], density [kg/m^3], species.
struct ParticleKind {
    double radius = 0.0;
    double density = 0.0;
    Species species = 0;
};

/// Random sequential insertion without overlaps into a cubic box sized for packing fraction phi,
/// in the order given (put large particles first); velocity components uniform in
/// [−speed, speed]. Throws InputError if a particle finds no free spot in `max_attempts`.
Snapshot random_packing(const std::vector<ParticleKind>& kinds, double phi, double speed,
                             std::uint64_t seed, int max_attempts = 100000);

}  // namespace jamdem
