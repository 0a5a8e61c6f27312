#pragma once
/// Normal contact laws for frictionless spheres, as small value types that the one generic pair
/// loop (dynamics/pair_kernel.hpp) inlines. A law maps (coefficients, overlap α > 0, overlap rate dα/dt)
/// to the normal force magnitude along n̂ (positive = repulsive) and α to the elastic energy.
/// Laws hold no scratch state; per-pair coefficients come from the ContactTable.
///
/// To add a law: write a struct with force(), energy() and linear_stiffness() like the two below,
/// add it to ContactLaw, and give it a name in io/config (docs/ARCHITECTURE.md).
#include <algorithm>
#include <cmath>
#include <variant>

#include "jamdem/contact/contact_table.hpp"

namespace jamdem {

/// Linear spring-dashpot, f = k α + γ dα/dt (Cundall & Strack 1979; the paper's Eq. in the text;
/// MercuryDPM's LinearViscoelasticNormalSpecies). By default the tensile part near the end of a
/// damped contact is kept, as MercuryDPM does; clip_tensile = true sets f = max(f, 0).
struct LinearSpringDashpot {
    bool clip_tensile = false;

    double force(const PairCoefficients& c, double overlap, double rate) const {
        const double f = c.stiffness * overlap + c.damping * rate;
        return clip_tensile ? std::max(f, 0.0) : f;
    }
    double energy(const PairCoefficients& c, double overlap) const {
        return 0.5 * c.stiffness * overlap * overlap;
    }
    /// Stiffness of the linearised law [N/m], used for contact times and the time step.
    double linear_stiffness(const PairCoefficients& c) const { return c.stiffness; }
};

/// Hertz-like law with a constant dashpot, f = k α^{3/2} + γ dα/dt, k in [N/m^{3/2}]
/// (for elastic spheres k = (4/3) E* √R*, Johnson, Contact Mechanics, Eq. 4.22).
/// Its stiffness grows with overlap, so contact times are quoted for the linearisation
/// df/dα = (3/2) k √α_ref at a reference overlap α_ref [m].
struct Hertz {
    bool clip_tensile = false;
    double reference_overlap = 1e-5;

    double force(const PairCoefficients& c, double overlap, double rate) const {
        const double f = c.stiffness * overlap * std::sqrt(overlap) + c.damping * rate;
        return clip_tensile ? std::max(f, 0.0) : f;
    }
    double energy(const PairCoefficients& c, double overlap) const {
        return 0.4 * c.stiffness * overlap * overlap * std::sqrt(overlap);
    }
    double linear_stiffness(const PairCoefficients& c) const {
        return 1.5 * c.stiffness * std::sqrt(reference_overlap);
    }
};

using ContactLaw = std::variant<LinearSpringDashpot, Hertz>;

/// The law and its per-species-pair coefficients: everything the pair loop needs.
struct ContactModel {
    ContactLaw law;
    ContactTable table;
};

inline double linear_stiffness(const ContactModel& model, Species a, Species b) {
    return std::visit([&](const auto& law) { return law.linear_stiffness(model.table(a, b)); },
                      model.law);
}

}  // namespace jamdem
