#pragma once
/// Particles: per-particle state as a structure of arrays, one array per field. The arrays are
/// the data model: the pair loop, the integrator and the analysis are functions over them.
/// Invariant: all arrays have the same size. Positions are wrapped into the box except inside a
/// running Simulation between neighbor-list rebuilds (see dynamics/simulation.hpp).
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <numbers>
#include <vector>

#include "jamdem/core/vec3.hpp"

namespace jamdem {

using Index = std::uint32_t;
using Species = std::uint8_t;

/// The particles [first, end) of an array.
struct ParticleRange {
    Index first = 0;
    Index end = 0;
    bool contains(Index i) const { return i - first < end - first; }  // unsigned wrap
};

struct Particles {
    std::vector<Vec3> position;     // [m]
    std::vector<Vec3> velocity;     // [m/s], non-affine (peculiar) part under box deformation
    std::vector<Vec3> force;        // [N], recomputed every step
    std::vector<double> radius;     // [m]
    std::vector<double> inv_mass;   // [1/kg]
    std::vector<Species> species;   // index into the species-pair table
    std::vector<Index> tag;         // original index; survives reordering

    std::size_t size() const { return position.size(); }

    /// Appends a particle at rest; mass from density [kg/m^3] and radius [m].
    void add(const Vec3& r, double rad, double density, Species s) {
        position.push_back(r);
        velocity.push_back({});
        force.push_back({});
        radius.push_back(rad);
        inv_mass.push_back(1.0 / (density * sphere_volume(rad)));
        species.push_back(s);
        tag.push_back(static_cast<Index>(tag.size()));
    }

    static double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }
};

/// Sum of sphere volumes [m^3].
inline double solid_volume(const Particles& p) {
    double v = 0.0;
    for (double r : p.radius) v += Particles::sphere_volume(r);
    return v;
}

inline double largest_radius(const Particles& p) {
    double m = 0.0;
    for (double r : p.radius) m = r > m ? r : m;
    return m;
}

/// Indices in tag order, so that files of a state compare equal whatever the internal order.
inline std::vector<std::size_t> tag_order(const Particles& p) {
    std::vector<std::size_t> order(p.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return p.tag[a] < p.tag[b]; });
    return order;
}

}  // namespace jamdem

namespace jamdem {

/// Reorders every per-particle array so that new index k holds old particle order[k]
/// (tags travel with their particles). order must be a permutation of 0..N-1.
inline void reorder(Particles& p, const std::vector<Index>& order) {
    auto permute = [&](auto& field) {
        auto old = field;
        for (std::size_t k = 0; k < order.size(); ++k) field[k] = old[order[k]];
    };
    permute(p.position);
    permute(p.velocity);
    permute(p.force);
    permute(p.radius);
    permute(p.inv_mass);
    permute(p.species);
    permute(p.tag);
}

}  // namespace jamdem
