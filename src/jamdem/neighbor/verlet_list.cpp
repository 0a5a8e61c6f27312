#include "jamdem/neighbor/verlet_list.hpp"

#include <algorithm>

namespace jamdem {

void VerletList::Reference::take(const Particles& particles, const PeriodicBox& box) {
    fractional.resize(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i) {
        fractional[i] = box.to_fractional(particles.position[i]);
    }
    lengths = box.lengths();
}

namespace {

// The two largest of a set of displacements; merging two such pairs gives the pair of the union,
// so the result does not depend on how the set was split over threads.
struct TopTwo {
    double first = 0.0;
    double second = 0.0;
    void add(double u) {
        if (u > first) {
            second = first;
            first = u;
        } else if (u > second) {
            second = u;
        }
    }
};

}  // namespace

bool VerletList::Reference::gaps_exceed(const Particles& particles, const PeriodicBox& box,
                                        double skin, double max_radius, double margin,
                                        int threads) const {
    if (fractional.size() != particles.size()) return false;
    const Vec3& len = box.lengths();
    const double s = std::min({len.x / lengths.x, len.y / lengths.y, len.z / lengths.z});
    const double budget = s * skin - std::max(0.0, 1.0 - s) * 2.0 * max_radius - margin;
    if (budget <= 0.0) return false;
    const auto n = static_cast<long>(particles.size());
    const Vec3* const position = particles.position.data();
    const Vec3* const reference = fractional.data();
    TopTwo top;
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        TopTwo mine;
#pragma omp for schedule(static) nowait
        for (long i = 0; i < n; ++i) {
            // Positions are not wrapped between builds, so the offset needs no minimum image.
            const Vec3 moved = box.from_fractional(box.to_fractional(position[i]) - reference[i]);
            const double u2 = norm2(moved);
            if (u2 > mine.second * mine.second) mine.add(std::sqrt(u2));
        }
#pragma omp critical
        {
            top.add(mine.first);
            top.add(mine.second);
        }
    }
    return top.first + top.second < budget;
}

void VerletList::rebuild(const Particles& particles, const PeriodicBox& box) {
    grid_.build(particles, box, skin_, outer_);
    outer_reference_.take(particles, box);
    max_radius_ = largest_radius(particles);
    ++rebuilds_;
    refilter(particles, box);
}

bool VerletList::refresh(const Particles& particles, const PeriodicBox& box) {
    if (inner_reference_.gaps_exceed(particles, box, inner_skin_, max_radius_, 0.0, threads_)) {
        return true;
    }
    if (!outer_reference_.gaps_exceed(particles, box, skin_, max_radius_, inner_skin_, threads_)) {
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
