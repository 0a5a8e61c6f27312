#pragma once
/// The pair-force loop, written once for every contact law (HOOMD's PotentialPair<Evaluator>).
/// For each listed pair with overlap α = R_i + R_j − |r_ij| > 0 it applies +F to i and −F to j,
/// so total momentum is conserved to round-off, then adds the background drag −γ_b v.
/// The overlap rate includes the affine part of the deformation: with r_ij = x_i − x_j and an
/// isotropic true strain rate ε̇, dα/dt = −n̂·(v_i − v_j) − ε̇ |r_ij|.
#include <cmath>
#include <variant>

#include "jamdem/contact/contact_law.hpp"
#include "jamdem/neighbor/pair_list.hpp"

namespace jamdem {

/// Sums over the contacts of one force evaluation.
struct ForceTotals {
    double potential_energy = 0.0;  // Σ U(α) [J]
    double virial = 0.0;            // Σ f_ij · r_ij over contacts [J]; P = (2 E_kin + W) / (3V)
    std::size_t contacts = 0;       // pairs with α > 0
    double max_relative_overlap = 0.0;  // max α / min(R_i, R_j)
};

template <class Law>
ForceTotals compute_forces(const Law& law, const ContactTable& table, const PeriodicBox& box,
                           double strain_rate, double drag, const PairList& list,
                           Particles& p) {
    ForceTotals totals;
    const auto n = static_cast<Index>(p.size());
    for (auto& f : p.force) f = {};
    for (Index i = 0; i < n; ++i) {
        const Vec3 ri = p.position[i];
        const Vec3 vi = p.velocity[i];
        const double radius_i = p.radius[i];
        const Species si = p.species[i];
        Vec3 fi{};
        for (Index k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const Index j = list.neighbors[k];
            const Vec3 d = box.minimum_image(ri - p.position[j]);
            const double sum_radii = radius_i + p.radius[j];
            const double r2 = norm2(d);
            if (r2 >= sum_radii * sum_radii) continue;
            const double r = std::sqrt(r2);
            const Vec3 normal = d * (1.0 / r);
            const double overlap = sum_radii - r;
            const double rate = -dot(normal, vi - p.velocity[j]) - strain_rate * r;
            const PairCoefficients& c = table(si, p.species[j]);
            const double f = law.force(c, overlap, rate);
            const Vec3 fij = normal * f;
            fi += fij;
            p.force[j] -= fij;
            totals.potential_energy += law.energy(c, overlap);
            totals.virial += f * r;
            ++totals.contacts;
            const double relative = overlap / std::min(radius_i, p.radius[j]);
            if (relative > totals.max_relative_overlap) totals.max_relative_overlap = relative;
        }
        p.force[i] += fi - drag * vi;
    }
    return totals;
}

inline ForceTotals compute_forces(const ContactModel& model, const PeriodicBox& box,
                                  double strain_rate, double drag, const PairList& list,
                                  Particles& p) {
    return std::visit(
        [&](const auto& law) {
            return compute_forces(law, model.table, box, strain_rate, drag, list, p);
        },
        model.law);
}

}  // namespace jamdem
