#include "jamdem/neighbor/spatial_order.hpp"

#include <algorithm>

namespace jamdem {

std::vector<Index> spatial_order(const Particles& particles, const PeriodicBox& box,
                                 double cell_size) {
    const Vec3& len = box.lengths();
    const int nx = std::max(1, static_cast<int>(len.x / cell_size));
    const int ny = std::max(1, static_cast<int>(len.y / cell_size));
    const int nz = std::max(1, static_cast<int>(len.z / cell_size));
    const std::size_t n = particles.size();
    std::vector<std::size_t> cell(n);
    std::vector<Index> start(static_cast<std::size_t>(nx) * ny * nz + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 f = box.to_fractional(particles.position[i]);
        const int cx = std::min(nx - 1, static_cast<int>(f.x * nx));
        const int cy = std::min(ny - 1, static_cast<int>(f.y * ny));
        const int cz = std::min(nz - 1, static_cast<int>(f.z * nz));
        cell[i] = (static_cast<std::size_t>(cz) * ny + cy) * nx + cx;
        ++start[cell[i] + 1];
    }
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    std::vector<Index> order(n);
    for (std::size_t i = 0; i < n; ++i) order[start[cell[i]]++] = static_cast<Index>(i);
    return order;
}

}  // namespace jamdem
