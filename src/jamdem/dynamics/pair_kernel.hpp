#pragma once
/// The pair force, written once for every contact law (HOOMD's PotentialPair<Evaluator>), and
/// the loops over a pair list that apply it: PairKernel. Separations come from the list's image
/// codes (neighbor/pair_list.hpp), so positions may be unwrapped by up to the skin since the
/// last list build. For each listed pair with overlap α = R_i + R_j − |r_ij| > 0 it applies +F
/// to i and −F to j, so total momentum is conserved to round-off, then adds the background drag
/// −γ_b v. The overlap rate includes the affine part of the deformation: with r_ij = x_i − x_j
/// and an isotropic true strain rate ε̇, dα/dt = −n̂·(v_i − v_j) − ε̇ |r_ij|.
/// Nothing here knows about threads: dynamics/force_pass.hpp runs the kernel on a ForceSchedule.
#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <variant>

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

/// The normal contact of spheres i and j at separation d = x_i − x_j (the listed image), with
/// r² = |d|² < (R_i + R_j)²: the law's force at the overlap and its rate. The one place the
/// pair's arithmetic is written: the pair loops below and analysis (contact_forces) call it.
/// kMoving = false, for a model without dashpots: the law's dashpot term is 0 · rate, which adds
/// nothing to a non-zero spring force, so the rate is taken as 0 and no velocity is needed.
struct NormalContact {
    double r = 0.0;
    double inverse_r = 0.0;
    double overlap = 0.0;
    double force = 0.0;  // along d: positive = repulsive [N]
};
template <bool kMoving = true, class Law>
inline NormalContact normal_contact(const Law& law, const PairCoefficients& c, const Vec3& d,
                                    double r2, double sum_radii, const Vec3& relative_velocity,
                                    double strain_rate) {
    const double r = std::sqrt(r2);
    const double inverse_r = 1.0 / r;
    const double overlap = sum_radii - r;
    const double rate =
        kMoving ? -dot(d, relative_velocity) * inverse_r - strain_rate * r : 0.0;
    return {r, inverse_r, overlap, law.force(c, overlap, rate)};
}

/// The one pair kernel. PairMode::forces adds the contact forces of particle i's listed pairs
/// to F_i and F_j, and −γ_b v_i to F_i, for the integrator; PairMode::measure writes nothing
/// and sums the totals, so that observing a state never changes its trajectory. Without
/// dashpots and drag (energy minimisation) the loops read no velocities: the same forces, and
/// a velocity array less to stream per step.
enum class PairMode { forces, measure };

template <class Law>
class PairKernel {
public:
    PairKernel(const Law& law, const ContactTable& table, const PeriodicBox& box,
               double strain_rate, double drag, const PairList& list, const Particles& p,
               Vec3* forces)
        : PairKernel(law, table, box, strain_rate, drag, list, p, p.position.data(),
                     p.velocity.data(), forces) {}
    /// With the positions and velocities read from a thread's view (dynamics/thread_views.hpp).
    PairKernel(const Law& law, const ContactTable& table, const PeriodicBox& box,
               double strain_rate, double drag, const PairList& list, const Particles& p,
               const Vec3* position, const Vec3* velocity, Vec3* forces)
        : law_(law), table_(table), strain_rate_(strain_rate), drag_(drag),
          // Raw pointers keep the hot loop in registers (no aliasing through vectors).
          position_(position), velocity_(velocity), radius_(p.radius.data()),
          species_(p.species.data()), offsets_(list.offsets.data()),
          neighbors_(list.neighbors.data()), image_(list.image.data()),
          shift_(image_shifts(box)), force_(forces),
          moving_(drag != 0.0 || table.damped()) {}

    /// The pairs of particles [first, end); the totals in PairMode::measure (empty otherwise).
    /// Forces go to i and, if in `writes`, to j (a thread's border slabs write only its own).
    /// Members are copied to locals first: through the team's shared data the compiler would
    /// otherwise reload them after every force store.
    template <PairMode kMode>
    ForceTotals particles(Index first, Index end, ParticleRange writes) const {
        return moving_ ? rows<kMode, true>(first, end, writes)
                       : rows<kMode, false>(first, end, writes);
    }

    /// Listed pairs (i, k) applied to j = neighbors[k] only, −F: a thread's share of the pairs
    /// whose i another thread owns (dynamics/force_schedule.hpp). Each term is the one
    /// particles() gives the pair, so both ends of a pair across a thread border get the same
    /// bits.
    void pairs_into_partners(std::span<const ListedPair> pairs) const {
        moving_ ? partners<true>(pairs) : partners<false>(pairs);
    }

private:
    template <PairMode kMode, bool kMoving>
    ForceTotals rows(Index first, Index end, ParticleRange writes) const {
        constexpr bool kMeasure = kMode == PairMode::measure;
        const Law law = law_;
        const double strain_rate = strain_rate_;
        const double drag = drag_;
        const Vec3* const position = position_;
        const Vec3* const velocity = velocity_;
        const double* const radius = radius_;
        const Species* const species = species_;
        const Index* const offsets = offsets_;
        const Index* const neighbors = neighbors_;
        const std::uint8_t* const image = image_;
        const std::array<Vec3, 27> shift = shift_;
        Vec3* const force = force_;
        ForceTotals totals;
        for (Index i = first; i < end; ++i) {
            const Vec3 ri = position[i];
            const Vec3 vi = kMoving ? velocity[i] : Vec3{};
            const double radius_i = radius[i];
            const Species si = species[i];
            Vec3 fi{};
            for (Index k = offsets[i]; k < offsets[i + 1]; ++k) {
                const Index j = neighbors[k];
                const Vec3 d = ri - position[j] + shift[image[k]];
                const double sum_radii = radius_i + radius[j];
                const double r2 = norm2(d);
                if (r2 >= sum_radii * sum_radii) continue;
                const PairCoefficients& c = table_(si, species[j]);
                const NormalContact n = normal_contact<kMoving>(
                    law, c, d, r2, sum_radii, kMoving ? vi - velocity[j] : Vec3{}, strain_rate);
                if constexpr (kMeasure) {
                    totals.potential_energy += law.energy(c, n.overlap);
                    totals.virial += n.force * n.r;
                    totals.force_sum += std::abs(n.force);
                    ++totals.contacts;
                    totals.max_relative_overlap = std::max(
                        totals.max_relative_overlap, n.overlap / std::min(radius_i, radius[j]));
                } else {
                    const Vec3 fij = d * (n.force * n.inverse_r);
                    fi += fij;
                    if (writes.contains(j)) force[j] -= fij;
                }
            }
            if constexpr (!kMeasure) {
                if constexpr (kMoving) fi -= drag * vi;
                force[i] += fi;
            }
        }
        return totals;
    }

    template <bool kMoving>
    void partners(std::span<const ListedPair> pairs) const {
        const Law law = law_;
        const double strain_rate = strain_rate_;
        const Vec3* const position = position_;
        const Vec3* const velocity = velocity_;
        const double* const radius = radius_;
        const Species* const species = species_;
        const Index* const neighbors = neighbors_;
        const std::uint8_t* const image = image_;
        const std::array<Vec3, 27> shift = shift_;
        Vec3* const force = force_;
        for (const ListedPair& p : pairs) {
            const Index i = p.i, k = p.k;
            const Index j = neighbors[k];
            const Vec3 d = position[i] - position[j] + shift[image[k]];
            const double sum_radii = radius[i] + radius[j];
            const double r2 = norm2(d);
            if (r2 >= sum_radii * sum_radii) continue;
            const NormalContact n = normal_contact<kMoving>(
                law, table_(species[i], species[j]), d, r2, sum_radii,
                kMoving ? velocity[i] - velocity[j] : Vec3{}, strain_rate);
            force[j] -= d * (n.force * n.inverse_r);
        }
    }

    const Law& law_;
    const ContactTable& table_;
    double strain_rate_;
    double drag_;
    const Vec3* position_;
    const Vec3* velocity_;
    const double* radius_;
    const Species* species_;
    const Index* offsets_;
    const Index* neighbors_;
    const std::uint8_t* image_;
    std::array<Vec3, 27> shift_;
    Vec3* force_;
    bool moving_;  // forces depend on velocities (dashpots or drag)
};

/// Forces for the integrator on all particles, in index order on the calling thread:
/// F_i = Σ_j contact forces − γ_b v_i at strain rate ε̇ and drag γ_b (a Simulation's threads
/// take the same terms in the ForceSchedule's order: equal to round-off).
inline void compute_forces(const ContactModel& model, const PeriodicBox& box, const PairList& list,
                           Particles& p, double strain_rate = 0.0, double drag = 0.0) {
    std::visit(
        [&](const auto& law) {
            for (Vec3& f : p.force) f = {};
            const PairKernel kernel(law, model.table, box, strain_rate, drag, list, p,
                                    p.force.data());
            const auto n = static_cast<Index>(list.offsets.size() - 1);
            kernel.template particles<PairMode::forces>(0, n, {0, n});
        },
        model.law);
}

/// Contact totals of a state; reads the particles only.
inline ForceTotals measure_contacts(const ContactModel& model, const PeriodicBox& box,
                                    const PairList& list, const Particles& p,
                                    double strain_rate = 0.0) {
    return std::visit(
        [&](const auto& law) {
            const PairKernel kernel(law, model.table, box, strain_rate, 0.0, list, p, nullptr);
            const auto n = static_cast<Index>(list.offsets.size() - 1);
            return kernel.template particles<PairMode::measure>(0, n, {0, n});
        },
        model.law);
}

}  // namespace jamdem
