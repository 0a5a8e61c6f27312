#pragma once
/// HierarchicalGrid: the multilevel cell grid of Ogarko & Luding (CPC 183, 931, 2012), one level
/// per size class. Level cell sizes grow by at least a factor 2 (finest first); a particle is
/// binned in the finest level whose cells fit its diameter plus the skin. A particle scans its own
/// level (27 cells, partner index greater than its own) and, for every coarser level, only the
/// cells that its reach overlaps; a coarse particle never scans fine levels, so every pair is
/// found once. Cells are dense per-level arrays filled by a counting sort.
///
/// Guarantees the PairList contract for a box at least 2 (2 R_max + skin) wide in every direction
/// (so that the minimum image is the only interacting image); levels with fewer than 3 cells per
/// side visit each distinct cell once. Does not own particles; build() reads them.
#include <vector>

#include "jamdem/neighbor/pair_list.hpp"

namespace jamdem {

class HierarchicalGrid {
public:
    struct Level {
        double max_radius = 0.0;    // largest radius binned here [m]
        int cells[3] = {1, 1, 1};   // cells per side
        double cell_size[3] = {};   // [m]
        std::vector<Index> cell_start;  // size cells + 1
        std::vector<Index> members;     // particle indices sorted by cell
    };

    /// Fills `out` with all pairs closer than the skin: bin() then rows() of every particle.
    void build(const Particles& particles, const PeriodicBox& box, double skin, PairList& out);
    /// Sorts the particles into the cells. Throws InputError if the box is too small for the
    /// minimum-image convention.
    void bin(const Particles& particles, const PeriodicBox& box, double skin);
    /// The rows [first, end) of the list, after bin() (offsets from 0): threads may find
    /// disjoint rows at once, and append_rows() (neighbor/pair_list.hpp) joins them in order
    /// into the list build() gives.
    void rows(const Particles& particles, const PeriodicBox& box, double skin,
              ParticleRange range, PairList& out) const;

    const std::vector<Level>& levels() const { return levels_; }

private:
    void assign_levels(const Particles& particles, double skin);
    void bin_levels(const Particles& particles, const PeriodicBox& box, double skin);

    std::vector<Level> levels_;
    std::vector<int> level_of_;         // per particle
    std::vector<Index> cell_of_;        // per particle, within its level
    std::vector<Index> fill_;           // scratch for the counting sort
};

}  // namespace jamdem
