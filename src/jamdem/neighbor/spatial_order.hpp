#pragma once
/// Spatial ordering for memory locality: particles sorted by the cell (row-major, x fastest) of
/// a uniform grid, stable within a cell. Particles that touch then sit close in memory, so the
/// pair loop's reads of partner data hit the cache.
#include <vector>

#include "jamdem/state/box.hpp"
#include "jamdem/state/particles.hpp"

namespace jamdem {

/// The permutation (new index → old index) that sorts particles by cells of about cell_size.
std::vector<Index> spatial_order(const Particles& particles, const PeriodicBox& box,
                                 double cell_size);

}  // namespace jamdem
