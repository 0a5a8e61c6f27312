#pragma once
/// ContactTable: contact coefficients for every pair of species, stored once (never per
/// particle). Symmetric: set(a, b) also sets (b, a).
#include <vector>

#include "jamdem/core/error.hpp"
#include "jamdem/state/particles.hpp"

namespace jamdem {

struct PairCoefficients {
    double stiffness = 0.0;  // k_n, [N/m] for the linear law
    double damping = 0.0;    // γ_n [kg/s], dashpot on the overlap rate
};

class ContactTable {
public:
    ContactTable() = default;
    /// All pairs of n_species start with the same coefficients.
    ContactTable(int n_species, PairCoefficients all)
        : n_(n_species), coefficients_(static_cast<std::size_t>(n_species * n_species), all) {}

    int species_count() const { return n_; }
    /// Whether any pair has a dashpot: without one, forces do not depend on velocities.
    bool damped() const {
        for (const PairCoefficients& c : coefficients_) {
            if (c.damping != 0.0) return true;
        }
        return false;
    }
    const PairCoefficients& operator()(Species a, Species b) const {
        JAMDEM_ASSERT(a < n_ && b < n_);
        return coefficients_[static_cast<std::size_t>(a * n_ + b)];
    }
    void set(Species a, Species b, PairCoefficients c) {
        coefficients_[static_cast<std::size_t>(a * n_ + b)] = c;
        coefficients_[static_cast<std::size_t>(b * n_ + a)] = c;
    }

private:
    int n_ = 0;
    std::vector<PairCoefficients> coefficients_;
};

}  // namespace jamdem
