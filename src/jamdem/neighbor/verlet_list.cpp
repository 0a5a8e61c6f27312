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
    update(ListUpdate::rebuild, particles, box);
}

bool VerletList::refresh(const Particles& particles, const PeriodicBox& box) {
    const ListUpdate needed = update_needed(particles, box);
    if (needed == ListUpdate::rebuild) return false;
    if (needed == ListUpdate::refilter) update(needed, particles, box);
    return true;
}

ListUpdate VerletList::update_needed(const Particles& particles, const PeriodicBox& box) const {
    if (inner_reference_.gaps_exceed(particles, box, inner_skin_, max_radius_, 0.0)) {
        return ListUpdate::none;
    }
    if (outer_reference_.gaps_exceed(particles, box, skin_, max_radius_, inner_skin_)) {
        return ListUpdate::refilter;
    }
    return ListUpdate::rebuild;
}

void VerletList::update(ListUpdate update, const Particles& particles, const PeriodicBox& box) {
    begin_update(update, particles, box);
    update_rows(update, particles, box, {0, static_cast<Index>(particles.size())}, nullptr);
    finish_update(update, {}, particles, box);
}

void VerletList::begin_update(ListUpdate update, const Particles& particles,
                              const PeriodicBox& box) {
    if (update != ListUpdate::rebuild) return;
    grid_.bin(particles, box, skin_);
    max_radius_ = largest_radius(particles);
}

void VerletList::update_rows(ListUpdate update, const Particles& particles,
                             const PeriodicBox& box, ParticleRange range, Rows* apart) {
    if (update == ListUpdate::none) return;
    // The first range goes into the lists themselves, in place: with one thread an update
    // needs no memory beyond the lists'. No other range reads what it overwrites: a rebuild's
    // later ranges filter their own outer rows, a refilter reads the outer list only.
    PairList& outer = apart != nullptr ? apart->outer : outer_;
    PairList& inner = apart != nullptr ? apart->inner : inner_;
    if (update == ListUpdate::rebuild) {
        grid_.rows(particles, box, skin_, range, outer);
        filter_rows(particles, box, outer, range.first, range, inner);
    } else {
        filter_rows(particles, box, outer_, 0, range, inner);
    }
}

void VerletList::finish_update(ListUpdate update, std::span<const Rows> later,
                               const Particles& particles, const PeriodicBox& box) {
    if (update == ListUpdate::none) return;
    if (update == ListUpdate::rebuild) {
        for (const Rows& r : later) append_rows(outer_, r.outer);
        outer_reference_.take(particles, box);
        ++rebuilds_;
    }
    for (const Rows& r : later) append_rows(inner_, r.inner);
    inner_reference_.take(particles, box);
    ++refilters_;
}

void VerletList::filter_rows(const Particles& particles, const PeriodicBox& box,
                             const PairList& outer, Index outer_first, ParticleRange range,
                             PairList& inner) const {
    const std::array<Vec3, 27> shift = image_shifts(box);
    inner.offsets.assign(1, 0);
    inner.offsets.reserve(range.end - range.first + 1);
    inner.neighbors.clear();
    inner.image.clear();
    for (Index i = range.first; i < range.end; ++i) {
        const Vec3 ri = particles.position[i];
        const Index row = i - outer_first;
        for (Index k = outer.offsets[row]; k < outer.offsets[row + 1]; ++k) {
            const Index j = outer.neighbors[k];
            const double reach = particles.radius[i] + particles.radius[j] + inner_skin_;
            if (norm2(ri - particles.position[j] + shift[outer.image[k]]) < reach * reach) {
                inner.neighbors.push_back(j);
                inner.image.push_back(outer.image[k]);
            }
        }
        inner.offsets.push_back(static_cast<Index>(inner.neighbors.size()));
    }
}

}  // namespace jamdem
