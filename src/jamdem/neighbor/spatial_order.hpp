#pragma once
/// Spatial ordering for memory locality and for threads: particles sorted by the cell (row-major,
/// x fastest, z slowest) of a uniform grid, stable within a cell. Particles that touch then sit
/// close in memory, so the pair loop's reads of partner data hit the cache. The z layers of
/// cells are grouped into slabs of consecutive indices, each at least reach/m thick, so that a
/// listed pair joins particles at most m slabs apart: dynamics/force_schedule.hpp orders the
/// force loop's slabs by it, class (s mod 2m + 1) by class. m is chosen from the box alone
/// (never from a thread count) to give each of the 2m + 1 classes as many slabs as the box
/// allows.
#include <vector>

#include "jamdem/state/box.hpp"
#include "jamdem/state/particles.hpp"

namespace jamdem {

struct SpatialOrder {
    std::vector<Index> order;        // new index → old index
    std::vector<Index> slab_starts;  // first new index of each slab, then N
    int slab_classes = 1;            // 2m + 1; the slab count is a multiple of it (or 1 slab)
};

/// Sorts by cells of about cell_size (thinner along z where the slabs need it); `reach` bounds
/// the distance of any pair the neighbor list will hold (2 R_max + skin).
SpatialOrder spatial_order(const Particles& particles, const PeriodicBox& box, double cell_size,
                           double reach);

}  // namespace jamdem
