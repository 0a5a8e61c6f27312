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
#include "jamdem/neighbor/hgrid.hpp"

namespace jamdem {

class VerletList {
public:
    /// skin [m] > 0; threads for the displacement check (no effect on results).
    explicit VerletList(double skin, int threads = 1)
        : skin_(skin), inner_skin_(skin / kInnerSkinDivisor), threads_(threads) {}

    /// Unconditional rebuild of both levels (after particles were added, removed or reordered).
    void rebuild(const Particles& particles, const PeriodicBox& box);
    /// Keeps pairs() complete, refiltering the inner list if needed. Returns false when only a
    /// rebuild() can: the caller must then call it before using pairs().
    [[nodiscard]] bool refresh(const Particles& particles, const PeriodicBox& box);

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
        // Whether every gap that was ≥ skin when the reference was taken still exceeds margin.
        bool gaps_exceed(const Particles& particles, const PeriodicBox& box, double skin,
                         double max_radius, double margin, int threads) const;
    };
    void refilter(const Particles& particles, const PeriodicBox& box);

    double skin_;
    double inner_skin_;
    int threads_;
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
