#pragma once
/// VerletList: the pair list with a skin, rebuilt only when a pair that was farther than the skin
/// could have come into contact. Displacements are measured in fractional coordinates (so the
/// affine part of a box deformation is not a displacement), and the affine shrinking of gaps is
/// counted separately: after scaling by s = min(L/L_build) every gap of the build is at least
///   s · skin − max(0, 1 − s) · 2 R_max − (u_1 + u_2),
/// with u_1, u_2 the two largest non-affine displacements. The list is rebuilt when that bound
/// reaches zero. Guarantee: while needs_rebuild() is false, every pair in contact is in pairs().
/// Precondition: positions are wrapped for rebuild() and not re-wrapped until the next one.
#include "jamdem/neighbor/hgrid.hpp"

namespace jamdem {

class VerletList {
public:
    /// skin [m] > 0.
    explicit VerletList(double skin) : skin_(skin) {}

    /// Unconditional rebuild (after particles were added, removed or reordered).
    void rebuild(const Particles& particles, const PeriodicBox& box);
    /// Whether a contact could be missing from the current list.
    bool needs_rebuild(const Particles& particles, const PeriodicBox& box) const;

    const PairList& pairs() const { return pairs_; }
    double skin() const { return skin_; }
    std::size_t rebuild_count() const { return rebuilds_; }

private:
    double skin_;
    HierarchicalGrid grid_;
    PairList pairs_;
    std::vector<Vec3> reference_fractional_;
    Vec3 reference_lengths_{};
    double max_radius_ = 0.0;
    std::size_t rebuilds_ = 0;
};

}  // namespace jamdem
