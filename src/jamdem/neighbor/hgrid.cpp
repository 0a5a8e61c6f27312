#include "jamdem/neighbor/hgrid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "jamdem/core/error.hpp"

namespace jamdem {

namespace {

constexpr double kMaxCells = 1 << 24;  // 128 MiB of cell offsets

// Cells of one axis that a reach [x - reach, x + reach] overlaps, each distinct cell once.
struct AxisRange {
    int first = 0;
    int count = 0;  // cells to visit, starting at first (periodic)
};

AxisRange axis_range(double x, double reach, double cell_size, int cells) {
    const int lo = static_cast<int>(std::floor((x - reach) / cell_size));
    const int hi = static_cast<int>(std::floor((x + reach) / cell_size));
    if (hi - lo + 1 >= cells) return {0, cells};
    return {((lo % cells) + cells) % cells, hi - lo + 1};
}

int cell_coordinate(double x, double cell_size, int cells) {
    return std::min(cells - 1, static_cast<int>(x / cell_size));
}

}  // namespace

void HierarchicalGrid::assign_levels(const Particles& particles, double skin) {
    std::vector<double> radii(particles.radius);
    std::sort(radii.begin(), radii.end());
    radii.erase(std::unique(radii.begin(), radii.end()), radii.end());

    // A new level starts when a diameter plus skin exceeds twice that of the level's smallest:
    // cell sizes then grow by ≥ 2 per level, which bounds the cells a fine particle visits in
    // a coarse level and the particles per cell in its own.
    levels_.clear();
    std::vector<double> upper;  // largest radius per level
    double level_base = -1.0;
    for (double r : radii) {
        if (level_base < 0.0 || 2.0 * r + skin > 2.0 * (2.0 * level_base + skin)) {
            level_base = r;
            upper.push_back(r);
        } else {
            upper.back() = r;
        }
    }
    levels_.resize(upper.size());
    for (std::size_t l = 0; l < upper.size(); ++l) levels_[l].max_radius = upper[l];

    level_of_.resize(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const auto it = std::lower_bound(upper.begin(), upper.end(), particles.radius[i]);
        level_of_[i] = static_cast<int>(it - upper.begin());
    }
}

void HierarchicalGrid::bin_levels(const Particles& particles, const PeriodicBox& box,
                                  double skin) {
    const double lengths[3] = {box.lengths().x, box.lengths().y, box.lengths().z};
    for (auto& level : levels_) {
        const double min_cell = 2.0 * level.max_radius + skin;
        // At most kMaxCells cells over all levels: a box vastly wider than its spheres (a
        // dilute or hostile packing) gets coarser cells instead of an unbounded grid. Every
        // box below that bound keeps its cells of side ≥ 2 r_max + skin.
        double cells[3];
        for (int a = 0; a < 3; ++a) cells[a] = std::max(1.0, std::floor(lengths[a] / min_cell));
        const double total = cells[0] * cells[1] * cells[2];
        const double budget = kMaxCells / static_cast<double>(levels_.size());
        const double shrink = total > budget ? std::cbrt(budget / total) : 1.0;
        for (int a = 0; a < 3; ++a) {
            level.cells[a] = static_cast<int>(std::max(1.0, std::floor(cells[a] * shrink)));
            level.cell_size[a] = lengths[a] / level.cells[a];
        }
        const auto n_cells = static_cast<std::size_t>(level.cells[0]) * level.cells[1] *
                             level.cells[2];
        level.cell_start.assign(n_cells + 1, 0);
        level.members.clear();
    }

    cell_of_.resize(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i) {
        Level& level = levels_[static_cast<std::size_t>(level_of_[i])];
        const Vec3& r = particles.position[i];
        const int cx = cell_coordinate(r.x, level.cell_size[0], level.cells[0]);
        const int cy = cell_coordinate(r.y, level.cell_size[1], level.cells[1]);
        const int cz = cell_coordinate(r.z, level.cell_size[2], level.cells[2]);
        cell_of_[i] = static_cast<Index>((cz * level.cells[1] + cy) * level.cells[0] + cx);
        ++level.cell_start[cell_of_[i] + 1];
    }
    // Counting sort: prefix sums give each cell's first slot; particles keep index order.
    std::vector<std::vector<Index>> cursor(levels_.size());
    for (std::size_t l = 0; l < levels_.size(); ++l) {
        Level& level = levels_[l];
        for (std::size_t c = 1; c < level.cell_start.size(); ++c) {
            level.cell_start[c] += level.cell_start[c - 1];
        }
        level.members.resize(level.cell_start.back());
        cursor[l].assign(level.cell_start.begin(), level.cell_start.end() - 1);
    }
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const auto l = static_cast<std::size_t>(level_of_[i]);
        levels_[l].members[cursor[l][cell_of_[i]]++] = static_cast<Index>(i);
    }
}

void HierarchicalGrid::build(const Particles& particles, const PeriodicBox& box, double skin,
                             PairList& out) {
    bin(particles, box, skin);
    rows(particles, box, skin, {0, static_cast<Index>(particles.size())}, out);
}

void HierarchicalGrid::bin(const Particles& particles, const PeriodicBox& box, double skin) {
    assign_levels(particles, skin);
    const double max_reach = 2.0 * (levels_.empty() ? 0.0 : levels_.back().max_radius) + skin;
    const Vec3& len = box.lengths();
    if (std::min({len.x, len.y, len.z}) <= 2.0 * max_reach) {
        throw InputError(fmt::format(
            "box ({:.4g} x {:.4g} x {:.4g} m) is too small: each side must exceed 2 (2 r_max + "
            "skin) = {:.4g} m; use more particles or a smaller skin",
            len.x, len.y, len.z, 2.0 * max_reach));
    }
    bin_levels(particles, box, skin);
}

void HierarchicalGrid::rows(const Particles& particles, const PeriodicBox& box, double skin,
                            ParticleRange range, PairList& out) const {
    out.offsets.assign(1, 0);
    out.offsets.reserve(range.end - range.first + 1);
    out.neighbors.clear();
    out.image.clear();
    for (Index i = range.first; i < range.end; ++i) {
        const Vec3& ri = particles.position[i];
        const double radius_i = particles.radius[i];
        const auto own_level = static_cast<std::size_t>(level_of_[i]);
        for (std::size_t l = own_level; l < levels_.size(); ++l) {
            const Level& level = levels_[l];
            const double reach = radius_i + level.max_radius + skin;
            const AxisRange ax = axis_range(ri.x, reach, level.cell_size[0], level.cells[0]);
            const AxisRange ay = axis_range(ri.y, reach, level.cell_size[1], level.cells[1]);
            const AxisRange az = axis_range(ri.z, reach, level.cell_size[2], level.cells[2]);
            for (int dz = 0; dz < az.count; ++dz) {
                const int cz = (az.first + dz) % level.cells[2];
                for (int dy = 0; dy < ay.count; ++dy) {
                    const int cy = (ay.first + dy) % level.cells[1];
                    for (int dx = 0; dx < ax.count; ++dx) {
                        const int cx = (ax.first + dx) % level.cells[0];
                        const auto cell = static_cast<std::size_t>(
                            (cz * level.cells[1] + cy) * level.cells[0] + cx);
                        for (Index k = level.cell_start[cell]; k < level.cell_start[cell + 1];
                             ++k) {
                            const Index j = level.members[k];
                            if (l == own_level && j <= i) continue;
                            const Vec3 raw = ri - particles.position[j];
                            const Vec3 d = box.minimum_image(raw);
                            const double cut = radius_i + particles.radius[j] + skin;
                            if (norm2(d) < cut * cut) {
                                out.neighbors.push_back(j);
                                out.image.push_back(image_code(box, raw));
                            }
                        }
                    }
                }
            }
        }
        out.offsets.push_back(static_cast<Index>(out.neighbors.size()));
    }
}

}  // namespace jamdem
