#pragma once
/// PairList: candidate pairs in compressed-row form. The pairs of particle i are
/// neighbors[offsets[i] .. offsets[i+1]); every unordered pair appears once, under one of its
/// two particles. Contract of every builder: all pairs whose surfaces are closer than the skin
/// under the minimum image, i.e. |r_ij| < R_i + R_j + skin, and no other pair.
#include <algorithm>
#include <utility>
#include <vector>

#include "jamdem/state/box.hpp"
#include "jamdem/state/particles.hpp"

namespace jamdem {

struct PairList {
    std::vector<Index> offsets{0};
    std::vector<Index> neighbors;

    std::size_t pair_count() const { return neighbors.size(); }
};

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

}  // namespace jamdem
