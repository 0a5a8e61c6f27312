#include "jamdem/neighbor/verlet_list.hpp"

#include <algorithm>
#include <cmath>

namespace jamdem {

void VerletList::Reference::take(const Particles& particles, const PeriodicBox& box) {
    fractional.resize(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i) {
        fractional[i] = box.to_fractional(particles.position[i]);
    }
    lengths = box.lengths();
}

double VerletList::Reference::budget(const PeriodicBox& box, double skin, double max_radius,
                                     double margin) const {
    const Vec3& len = box.lengths();
    const double s = std::min({len.x / lengths.x, len.y / lengths.y, len.z / lengths.z});
    return s * skin - std::max(0.0, 1.0 - s) * 2.0 * max_radius - margin;
}

bool VerletList::Reference::gaps_exceed(const Particles& particles, const PeriodicBox& box,
                                        double skin, double max_radius, double margin) const {
    if (fractional.size() != particles.size()) return false;
    const double allowed = budget(box, skin, max_radius, margin);
    if (allowed <= 0.0) return false;
    LargestDisplacements top;
    for (Index i = 0; i < particles.size(); ++i) {
        const double u2 = displacement2(i, particles.position[i], box);
        if (u2 > top.second * top.second) top.add(std::sqrt(u2));
    }
    return top.first + top.second < allowed;
}

void VerletList::rebuild(const Particles& particles, const PeriodicBox& box) {
    grid_.build(particles, box, skin_, outer_);
    outer_reference_.take(particles, box);
    max_radius_ = largest_radius(particles);
    ++rebuilds_;
    refilter(particles, box);
}

bool VerletList::refresh(const Particles& particles, const PeriodicBox& box) {
    if (inner_reference_.gaps_exceed(particles, box, inner_skin_, max_radius_, 0.0)) {
        return true;
    }
    if (!outer_reference_.gaps_exceed(particles, box, skin_, max_radius_, inner_skin_)) {
        return false;
    }
    refilter(particles, box);
    return true;
}

void VerletList::refilter(const Particles& particles, const PeriodicBox& box) {
    const auto n = static_cast<Index>(particles.size());
    const std::array<Vec3, 27> shift = image_shifts(box);
    inner_.offsets.assign(1, 0);
    inner_.offsets.reserve(n + 1);
    inner_.neighbors.clear();
    inner_.image.clear();
    for (Index i = 0; i < n; ++i) {
        const Vec3 ri = particles.position[i];
        for (Index k = outer_.offsets[i]; k < outer_.offsets[i + 1]; ++k) {
            const Index j = outer_.neighbors[k];
            const double reach = particles.radius[i] + particles.radius[j] + inner_skin_;
            if (norm2(ri - particles.position[j] + shift[outer_.image[k]]) < reach * reach) {
                inner_.neighbors.push_back(j);
                inner_.image.push_back(outer_.image[k]);
            }
        }
        inner_.offsets.push_back(static_cast<Index>(inner_.neighbors.size()));
    }
    inner_reference_.take(particles, box);
    ++refilters_;
}

}  // namespace jamdem
