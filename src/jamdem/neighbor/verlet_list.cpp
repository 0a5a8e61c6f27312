#include "jamdem/neighbor/verlet_list.hpp"

#include <algorithm>

namespace jamdem {

void VerletList::rebuild(const Particles& particles, const PeriodicBox& box) {
    grid_.build(particles, box, skin_, pairs_);
    reference_fractional_.resize(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i) {
        reference_fractional_[i] = box.to_fractional(particles.position[i]);
    }
    reference_lengths_ = box.lengths();
    max_radius_ = largest_radius(particles);
    ++rebuilds_;
}

bool VerletList::needs_rebuild(const Particles& particles, const PeriodicBox& box) const {
    if (reference_fractional_.size() != particles.size()) return true;
    const Vec3& len = box.lengths();
    const double s = std::min({len.x / reference_lengths_.x, len.y / reference_lengths_.y,
                               len.z / reference_lengths_.z});
    const double budget = s * skin_ - std::max(0.0, 1.0 - s) * 2.0 * max_radius_;
    if (budget <= 0.0) return true;
    double first = 0.0;
    double second = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        // Positions are not wrapped between builds, so the offset needs no minimum image.
        const Vec3 moved =
            box.from_fractional(box.to_fractional(particles.position[i]) - reference_fractional_[i]);
        const double u2 = norm2(moved);
        if (u2 > second * second) {
            const double u = std::sqrt(u2);
            if (u > first) {
                second = first;
                first = u;
            } else {
                second = u;
            }
            if (first + second >= budget) return true;
        }
    }
    return false;
}

}  // namespace jamdem
