#pragma once
/// The pair-force loop, written once for every contact law (HOOMD's PotentialPair<Evaluator>).
/// Separations come from the list's image codes (neighbor/pair_list.hpp), so positions may be
/// unwrapped by up to the skin since the last list build.
/// For each listed pair with overlap α = R_i + R_j − |r_ij| > 0 it applies +F to i and −F to j,
/// so total momentum is conserved to round-off, then adds the background drag −γ_b v.
/// The overlap rate includes the affine part of the deformation: with r_ij = x_i − x_j and an
/// isotropic true strain rate ε̇, dα/dt = −n̂·(v_i − v_j) − ε̇ |r_ij|.
#include <algorithm>
#include <cmath>
#include <variant>
#include <vector>

#include "jamdem/contact/contact_law.hpp"
#include "jamdem/neighbor/pair_list.hpp"

namespace jamdem {

/// Sums over the contacts of one force evaluation.
struct ForceTotals {
    double potential_energy = 0.0;  // Σ U(α) [J]
    double virial = 0.0;            // Σ f_ij · r_ij over contacts [J]; P = (2 E_kin + W) / (3V)
    std::size_t contacts = 0;       // pairs with α > 0
    double force_sum = 0.0;         // Σ |f_ij| over contacts [N]
    double max_relative_overlap = 0.0;  // max α / min(R_i, R_j)
};

/// The one pair loop. Mode::forces writes F_i (contacts + drag) for the integrator and sums
/// nothing; Mode::measure writes nothing and returns the totals, so that observing a state never
/// changes its trajectory.
enum class PairMode { forces, measure };

/// How Mode::forces may split the work over threads without changing a bit. Particles are
/// grouped into slabs of consecutive indices (neighbor/spatial_order.hpp) whose listed pairs
/// reach at most m slabs away. Slabs s, s + 2m + 1, … then write disjoint forces: the loop
/// takes the 2m + 1 classes one after the other and the slabs of a class in parallel. Every
/// force is summed in the same order — class by class, slab by slab, particle by particle —
/// whatever the number of threads, so results are bit-identical.
struct ForceSchedule {
    std::vector<Index> slab_starts;  // K + 1 entries, K a multiple of classes; empty: one slab
    int classes = 1;                 // 2m + 1
    int threads = 1;
};

template <PairMode kMode, class Law>
ForceTotals pair_loop(const Law& law, const ContactTable& table, const PeriodicBox& box,
                      double strain_rate, double drag, const PairList& list, const Particles& p,
                      std::vector<Vec3>* forces, const ForceSchedule& schedule = {}) {
    constexpr bool kMeasure = kMode == PairMode::measure;
    const auto n = static_cast<Index>(p.size());
    // Raw pointers and local sums keep the hot loop in registers (no aliasing through vectors).
    const Vec3* const position = p.position.data();
    const Vec3* const velocity = p.velocity.data();
    const double* const radius = p.radius.data();
    const Species* const species = p.species.data();
    const Index* const offsets = list.offsets.data();
    const Index* const neighbors = list.neighbors.data();
    const std::uint8_t* const image = list.image.data();
    const std::array<Vec3, 27> shift = image_shifts(box);
    Vec3* const force = kMeasure ? nullptr : forces->data();
    ForceTotals totals;
    auto particle = [&](Index i) {
        const Vec3 ri = position[i];
        const Vec3 vi = velocity[i];
        const double radius_i = radius[i];
        const Species si = species[i];
        Vec3 fi{};
        for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
            const Index j = neighbors[k];
            const Vec3 d = ri - position[j] + shift[image[k]];
            const double sum_radii = radius_i + radius[j];
            const double r2 = norm2(d);
            if (r2 >= sum_radii * sum_radii) continue;
            const double r = std::sqrt(r2);
            const double inverse_r = 1.0 / r;
            const double overlap = sum_radii - r;
            const double rate = -dot(d, vi - velocity[j]) * inverse_r - strain_rate * r;
            const PairCoefficients& c = table(si, species[j]);
            const double f = law.force(c, overlap, rate);
            if constexpr (kMeasure) {
                totals.potential_energy += law.energy(c, overlap);
                totals.virial += f * r;
                totals.force_sum += std::abs(f);
                ++totals.contacts;
                totals.max_relative_overlap = std::max(
                    totals.max_relative_overlap, overlap / std::min(radius_i, radius[j]));
            } else {
                const Vec3 fij = d * (f * inverse_r);
                fi += fij;
                force[j] -= fij;
            }
        }
        if constexpr (!kMeasure) force[i] += fi - drag * vi;
    };
    const std::size_t slabs = schedule.slab_starts.empty() ? 0 : schedule.slab_starts.size() - 1;
    const auto classes = static_cast<long>(schedule.classes);
    const auto count = static_cast<long>(slabs);
    const Index* const starts = schedule.slab_starts.data();
    auto slab = [&](long s) {
        for (Index i = starts[s]; i < starts[s + 1]; ++i) particle(i);
    };
    if (kMeasure || slabs == 0 || schedule.threads <= 1) {
        if constexpr (!kMeasure) {
            for (Index i = 0; i < n; ++i) force[i] = {};
        }
        if (kMeasure || slabs == 0) {
            for (Index i = 0; i < n; ++i) particle(i);
        } else {  // the order of the threaded loop below, without a team
            for (long c = 0; c < classes; ++c) {
                for (long s = c; s < count; s += classes) slab(s);
            }
        }
        return totals;
    }
    // One team for all classes; each class ends at the barrier of its work-sharing loop. Static
    // chunks give each thread the same stretch of z in every class, in the zeroing and in the
    // integration loops (particles are sorted by z), so its particles stay in its own cache
    // instead of moving between cores.
#pragma omp parallel num_threads(schedule.threads)
    {
#pragma omp for schedule(static)
        for (long i = 0; i < static_cast<long>(n); ++i) force[i] = {};
        for (long c = 0; c < classes; ++c) {
#pragma omp for schedule(static)
            for (long s = c; s < count; s += classes) slab(s);
        }
    }
    return totals;
}

/// Forces for the integrator: F_i = Σ_j contact forces − γ_b v_i.
inline void compute_forces(const ContactModel& model, const PeriodicBox& box, double strain_rate,
                           double drag, const PairList& list, Particles& p,
                           const ForceSchedule& schedule = {}) {
    std::visit(
        [&](const auto& law) {
            pair_loop<PairMode::forces>(law, model.table, box, strain_rate, drag, list, p,
                                        &p.force, schedule);
        },
        model.law);
}

/// Contact totals of a state; reads the particles only.
inline ForceTotals measure_contacts(const ContactModel& model, const PeriodicBox& box,
                                    double strain_rate, const PairList& list,
                                    const Particles& p) {
    return std::visit(
        [&](const auto& law) {
            return pair_loop<PairMode::measure>(law, model.table, box, strain_rate, 0.0, list,
                                                p, nullptr);
        },
        model.law);
}

}  // namespace jamdem
