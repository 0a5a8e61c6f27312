#include "jamdem/neighbor/spatial_order.hpp"

#include <algorithm>

namespace jamdem {

namespace {

int cell_of(double fractional, int cells) {
    return std::min(cells - 1, static_cast<int>(fractional * cells));
}

}  // namespace

SpatialOrder spatial_order(const Particles& particles, const PeriodicBox& box, double cell_size,
                           double reach) {
    const Vec3& len = box.lengths();
    const int nx = std::max(1, static_cast<int>(len.x / cell_size));
    const int ny = std::max(1, static_cast<int>(len.y / cell_size));
    // Slabs of at least reach/m, a multiple of 2m + 1 of them: the smallest m that gives every
    // class 4 slabs (work for 2 or 4 threads, few barriers), else the m that gives the most.
    int slabs = 1, classes = 1, best = 0;
    for (int m = 1; m <= 6 && best < 4; ++m) {
        const int c = 2 * m + 1;
        const int per_class = std::min(4, static_cast<int>(len.z / (reach / m)) / c);
        if (per_class > best) {
            best = per_class;
            classes = c;
            slabs = c * per_class;
        }
    }
    const int layers_per_slab =
        std::max(1, static_cast<int>(len.z / static_cast<double>(slabs) / cell_size));
    const int nz = slabs * layers_per_slab;

    const std::size_t n = particles.size();
    std::vector<std::size_t> cell(n);
    std::vector<Index> start(static_cast<std::size_t>(nx) * ny * nz + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 f = box.to_fractional(particles.position[i]);
        const int cx = cell_of(f.x, nx);
        const int cy = cell_of(f.y, ny);
        const int cz = cell_of(f.z, nz);
        cell[i] = (static_cast<std::size_t>(cz) * ny + cy) * nx + cx;
        ++start[cell[i] + 1];
    }
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    SpatialOrder out;
    out.slab_classes = classes;
    const std::size_t per_slab = static_cast<std::size_t>(nx) * ny * layers_per_slab;
    for (int s = 0; s <= slabs; ++s) out.slab_starts.push_back(start[s * per_slab]);
    out.order.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.order[start[cell[i]]++] = static_cast<Index>(i);
    return out;
}

}  // namespace jamdem
