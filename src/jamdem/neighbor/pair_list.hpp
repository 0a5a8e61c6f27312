#pragma once
/// PairList: candidate pairs in compressed-row form. The pairs of particle i are
/// neighbors[offsets[i] .. offsets[i+1]); every unordered pair appears once, under one of its
/// two particles. Contract of every builder: all pairs whose surfaces are closer than the skin
/// under the minimum image, i.e. |r_ij| < R_i + R_j + skin, and no other pair.
///
/// Each pair also stores which periodic image of j was nearest at build time (image[k], one of
/// 27 codes), so the pair loop computes r_ij = x_i − x_j + shift without rounding. This stays
/// valid while positions are left unwrapped between builds (the simulation wraps them only when
/// it rebuilds, as LAMMPS does on reneighboring steps) and under affine scaling, since the
/// shifts scale with the box.
#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "jamdem/state/box.hpp"
#include "jamdem/state/particles.hpp"

namespace jamdem {

/// Listed pair k of particle i: its partner is neighbors[k].
struct ListedPair {
    Index i = 0;
    Index k = 0;
};

struct PairList {
    std::vector<Index> offsets{0};
    std::vector<Index> neighbors;
    std::vector<std::uint8_t> image;  // per neighbor: shift code, see image_shifts()

    std::size_t pair_count() const { return neighbors.size(); }
};

/// Code of the periodic shift that takes x_i − x_j (both wrapped) to its minimum image.
inline std::uint8_t image_code(const PeriodicBox& box, const Vec3& raw) {
    const Vec3 shift = box.minimum_image(raw) - raw;  // each component −L, 0 or +L
    auto axis = [](double s, double length) { return s > 0.5 * length ? 2 : (s < -0.5 * length ? 0 : 1); };
    const Vec3& len = box.lengths();
    return static_cast<std::uint8_t>(axis(shift.x, len.x) + 3 * axis(shift.y, len.y) +
                                     9 * axis(shift.z, len.z));
}

/// The 27 shift vectors of the current box, indexed by image code.
inline std::array<Vec3, 27> image_shifts(const PeriodicBox& box) {
    std::array<Vec3, 27> shifts{};
    const Vec3& len = box.lengths();
    for (int code = 0; code < 27; ++code) {
        shifts[static_cast<std::size_t>(code)] = {(code % 3 - 1) * len.x, (code / 3 % 3 - 1) * len.y,
                                                  (code / 9 - 1) * len.z};
    }
    return shifts;
}

/// Appends to `out` the rows of the particles after its last row, found apart (`part`, its
/// offsets counted from 0): rows found for consecutive ranges and appended in order make the
/// list one pass over all of them gives.
inline void append_rows(PairList& out, const PairList& part) {
    const Index base = out.offsets.back();
    for (std::size_t r = 1; r < part.offsets.size(); ++r) {
        out.offsets.push_back(base + part.offsets[r]);
    }
    out.neighbors.insert(out.neighbors.end(), part.neighbors.begin(), part.neighbors.end());
    out.image.insert(out.image.end(), part.image.begin(), part.image.end());
}

/// The pairs as sorted (min, max) index pairs, for comparisons in tests and checks.
inline std::vector<std::pair<Index, Index>> sorted_pairs(const PairList& list) {
    std::vector<std::pair<Index, Index>> pairs;
    pairs.reserve(list.pair_count());
    for (Index i = 0; i + 1 < list.offsets.size(); ++i) {
        for (Index k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const Index j = list.neighbors[k];
            pairs.emplace_back(std::min(i, j), std::max(i, j));
        }
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

/// The O(N²) twin of every pair-list builder: checks all pairs i < j.
PairList brute_force_pairs(const Particles& particles, const PeriodicBox& box, double skin);

/// For boxes too small for the minimum image (a side below 2 (2 R_max + skin)): every pair
/// i < j once per periodic image of j, among the 27 nearest, with |r_ij| < R_i + R_j + skin, so
/// a pair may appear twice or more. Complete while every side is at least 2 R_max + skin: then
/// no sphere reaches its own image and every image within reach is one of those 27. O(27 N²).
PairList periodic_image_pairs(const Particles& particles, const PeriodicBox& box, double skin);

}  // namespace jamdem
