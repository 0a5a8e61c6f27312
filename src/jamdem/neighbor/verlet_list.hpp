#pragma once
/// VerletList: the pair list with a skin, in two levels. The outer list (skin) comes from the
/// hierarchical grid and is rebuilt rarely; the inner list, which the force loop reads, keeps
/// only the outer pairs closer than the inner skin (skin / 5) and is refiltered from the outer
/// one, a cheap pass, when it could miss a contact. Near jamming few particles move, so the
/// force loop sees ~4 candidates per particle instead of ~8 (docs/performance.md).
///
/// Validity of a level: displacements are measured in fractional coordinates (so the affine part
/// of a box deformation is not a displacement), and the affine shrinking of gaps is counted
/// separately: after scaling by s = min(L/L_build) every gap of the build is at least
///   s · skin − max(0, 1 − s) · 2 R_max − (u_1 + u_2),
/// with u_1, u_2 the two largest non-affine displacements since that level was built. The inner
/// list is refreshed when its bound reaches zero, from the outer list if the outer bound still
/// exceeds the inner skin (then every pair missing from the outer list is farther apart than
/// that), else the caller rebuilds. Guarantee: while refresh() returns true, every pair in
/// contact is in pairs().
/// Precondition: positions are wrapped for rebuild() and not re-wrapped until the next one.
#include <cstdint>
#include <span>

#include "jamdem/neighbor/hgrid.hpp"

namespace jamdem {

/// The two largest of a set of displacements [m]. Merging two such pairs gives the pair of the
/// union, so the result does not depend on how the set was split over threads.
struct LargestDisplacements {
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
    void merge(const LargestDisplacements& other) {
        add(other.first);
        add(other.second);
    }
};

/// What keeps a VerletList complete now.
enum class ListUpdate : std::uint8_t {
    none,      // the inner list still holds every pair that can touch
    refilter,  // the inner list filtered again from the outer one
    rebuild,   // both levels found again
};

class VerletList {
public:
    /// skin [m] > 0.
    explicit VerletList(double skin) : skin_(skin), inner_skin_(skin / kInnerSkinDivisor) {}

    /// Unconditional rebuild of both levels (after particles were added, removed or reordered).
    void rebuild(const Particles& particles, const PeriodicBox& box);
    /// Keeps pairs() complete, refiltering the inner list if needed. Returns false when only a
    /// rebuild() can: the caller must then call it before using pairs().
    [[nodiscard]] bool refresh(const Particles& particles, const PeriodicBox& box);

    /// The update that keeps pairs() complete for the particles and box now.
    ListUpdate update_needed(const Particles& particles, const PeriodicBox& box) const;
    /// The rows of an update found apart, for a range of particles after the first.
    struct Rows {
        PairList outer;
        PairList inner;
    };
    /// An update shared out over threads, the same lists as rebuild() or a refilter whatever
    /// the split: begin_update() on one thread; update_rows() for consecutive ranges that cover
    /// every particle, on any threads at once, the first range (from particle 0) written into
    /// the list itself (`apart` null), each later one into its own Rows; finish_update() on one
    /// thread with those Rows in range order. begin_update() of a rebuild bins the grid and
    /// throws InputError for a box too small for the list.
    void begin_update(ListUpdate update, const Particles& particles, const PeriodicBox& box);
    void update_rows(ListUpdate update, const Particles& particles, const PeriodicBox& box,
                     ParticleRange range, Rows* apart);
    void finish_update(ListUpdate update, std::span<const Rows> later,
                       const Particles& particles, const PeriodicBox& box);

    /// For a caller that visits every particle anyway (the fused MD step): the non-affine
    /// displacement² of particle i, now at `position`, since the inner list was filtered, and
    /// the bound that the two largest displacements must stay below for the inner list to be
    /// complete in `box`. When they do not, refresh() decides between a refilter and a rebuild.
    double inner_displacement2(Index i, const Vec3& position, const PeriodicBox& box) const {
        return inner_reference_.displacement2(i, position, box);
    }
    double inner_budget(const PeriodicBox& box) const {
        return inner_reference_.budget(box, inner_skin_, max_radius_, 0.0);
    }

    /// The inner list, which the force loop reads: every pair in contact, and the outer pairs
    /// that were within the inner skin when it was filtered.
    const PairList& pairs() const { return inner_; }
    /// The outer list, which every inner list is filtered from.
    const PairList& outer_pairs() const { return outer_; }
    double skin() const { return skin_; }
    std::size_t rebuild_count() const { return rebuilds_; }
    std::size_t refilter_count() const { return refilters_; }

private:
    // The inner skin as a fraction of the outer one: refilters cost a pass over the outer pairs
    // and are needed every ~(skin / 5) / 2 of motion; the force loop then sees mostly contacts.
    static constexpr double kInnerSkinDivisor = 5.0;

    // Positions and box when a level was built.
    struct Reference {
        std::vector<Vec3> fractional;
        Vec3 lengths{};
        void take(const Particles& particles, const PeriodicBox& box);
        // The least gap, less margin, that a pair at least `skin` apart at the build can have
        // reached after the box changed from `lengths`, before any non-affine displacement.
        double budget(const PeriodicBox& box, double skin, double max_radius, double margin) const;
        // Non-affine displacement² of particle i since the build. Positions are not wrapped
        // between builds, so the offset needs no minimum image.
        double displacement2(Index i, const Vec3& position, const PeriodicBox& box) const {
            return norm2(box.from_fractional(box.to_fractional(position) - fractional[i]));
        }
        // Whether every gap that was ≥ skin when the reference was taken still exceeds margin.
        bool gaps_exceed(const Particles& particles, const PeriodicBox& box, double skin,
                         double max_radius, double margin) const;
    };
    // The whole update on the calling thread.
    void update(ListUpdate update, const Particles& particles, const PeriodicBox& box);
    // The inner rows of `range` filtered from `outer`, whose first row is particle outer_first.
    void filter_rows(const Particles& particles, const PeriodicBox& box, const PairList& outer,
                     Index outer_first, ParticleRange range, PairList& inner) const;

    double skin_;
    double inner_skin_;
    HierarchicalGrid grid_;
    PairList outer_;
    PairList inner_;
    Reference outer_reference_;
    Reference inner_reference_;
    double max_radius_ = 0.0;
    std::size_t rebuilds_ = 0;
    std::size_t refilters_ = 0;
};

}  // namespace jamdem
