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
#include "jamdem/core/error.hpp"
#include "jamdem/core/flush_denormals.hpp"
#include "jamdem/core/thread_team.hpp"
#include "jamdem/dynamics/force_schedule.hpp"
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

/// The one pair kernel. PairMode::forces adds the contact forces of particle i's listed pairs
/// to F_i and F_j, and −γ_b v_i to F_i, for the integrator; PairMode::measure writes nothing
/// and sums the totals, so that observing a state never changes its trajectory.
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
          shift_(image_shifts(box)), force_(forces) {}

    /// The pairs of particles [first, end); the totals in PairMode::measure (empty otherwise).
    /// Forces go to i and, if in `writes`, to j (a thread's border slabs write only its own).
    /// Members are copied to locals first: through the team's shared data the compiler would
    /// otherwise reload them after every force store.
    template <PairMode kMode>
    ForceTotals particles(Index first, Index end, ForceSchedule::ParticleRange writes) const {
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
                const PairCoefficients& c = table_(si, species[j]);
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
                    if (writes.contains(j)) force[j] -= fij;
                }
            }
            if constexpr (!kMeasure) force[i] += fi - drag * vi;
        }
        return totals;
    }

    /// One thread's force pass, after the forces of its particles were zeroed: its slabs and
    /// their ghosts in the schedule's order (dynamics/force_schedule.hpp). Inlined into the
    /// step's team, so that the one-thread pair loop is compiled in place (jamdem_bench).
    [[gnu::always_inline]] void forces(const ForceSchedule& schedule,
                                       const ForceSchedule::Share& share) const {
        const ForceSchedule::ParticleRange own = schedule.particles_of(share);
        const ForceSchedule::ParticleRange everyone{0, schedule.slab_start(schedule.slab_count())};
        schedule.run(share, [&](const ForceSchedule::Visit& v) {
            if (v.role == SlabRole::ghost) {
                ghost_pairs(schedule, share, v);
            } else {
                particles<PairMode::forces>(schedule.slab_start(v.slab),
                                            schedule.slab_start(v.slab + 1),
                                            v.role == SlabRole::border ? own : everyone);
            }
        });
    }

    /// A ghost slab's pairs into the thread's own particles: −F to j only. The pair force is
    /// written out as in particles(), term for term, so that both ends of a pair across a
    /// thread border get the same bits (the thread-count determinism tests hold the two
    /// equal); it is not shared with particles() and not inlined, so that the plain loop's code
    /// stays what the compiler makes of it alone (jamdem_bench's one-thread cases).
    [[gnu::noinline]] void ghost_pairs(const ForceSchedule& schedule,
                                       const ForceSchedule::Share& share,
                                       const ForceSchedule::Visit& ghost) const {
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
        for (const ForceSchedule::ListedPair& p : schedule.ghost_pairs(share, ghost)) {
            const Index i = p.i, k = p.k;
            const Index j = neighbors[k];
            const Vec3 d = position[i] - position[j] + shift[image[k]];
            const double sum_radii = radius[i] + radius[j];
            const double r2 = norm2(d);
            if (r2 >= sum_radii * sum_radii) continue;
            const double r = std::sqrt(r2);
            const double inverse_r = 1.0 / r;
            const double overlap = sum_radii - r;
            const double rate = -dot(d, velocity[i] - velocity[j]) * inverse_r - strain_rate * r;
            const PairCoefficients& c = table_(species[i], species[j]);
            const double f = law.force(c, overlap, rate);
            force[j] -= d * (f * inverse_r);
        }
    }

private:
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
};

/// Runs body(law, thread) on each thread of `team`, the contact law of `model` resolved once
/// outside it, with subnormals flushed (core/flush_denormals.hpp).
template <class Body>
void run_team(ThreadTeam& team, const ContactModel& model, Body&& body) {
    std::visit(
        [&](const auto& law) {
            team.run([&](int thread) {
                const ScopedFlushDenormals flush;
                body(law, thread);
            });
        },
        model.law);
}

/// Forces for the integrator: F_i = Σ_j contact forces − γ_b v_i, on the schedule's threads
/// (`team` has as many). Each thread clears and writes only its own particles' forces, so the
/// pass needs no barrier.
inline void compute_forces(const ContactModel& model, const PeriodicBox& box, double strain_rate,
                           double drag, const PairList& list, Particles& p,
                           ForceSchedule& schedule, ThreadTeam& team) {
    JAMDEM_ASSERT(team.size() == schedule.threads());
    schedule.begin_pass(list);
    Vec3* const force = p.force.data();
    run_team(team, model, [&](const auto& law, int thread) {
        const PairKernel kernel(law, model.table, box, strain_rate, drag, list, p, force);
        const ForceSchedule::Share share = schedule.share(thread);
        const ForceSchedule::ParticleRange mine = schedule.particles_of(share);
        for (Index i = mine.first; i < mine.end; ++i) force[i] = {};
        kernel.forces(schedule, share);
    });
}

/// Contact totals of a state; reads the particles only.
inline ForceTotals measure_contacts(const ContactModel& model, const PeriodicBox& box,
                                    double strain_rate, const PairList& list,
                                    const Particles& p) {
    return std::visit(
        [&](const auto& law) {
            const PairKernel kernel(law, model.table, box, strain_rate, 0.0, list, p, nullptr);
            const auto n = static_cast<Index>(list.offsets.size() - 1);
            return kernel.template particles<PairMode::measure>(0, n, {0, n});
        },
        model.law);
}

}  // namespace jamdem
