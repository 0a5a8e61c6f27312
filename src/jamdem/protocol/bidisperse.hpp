#pragma once
/// The paper's system: material and contact parameters (defaults are Petit et al. 2020, SI) and
/// the bidisperse particle set. Species 0 = large, 1 = small.
#include <optional>
#include <vector>

#include "jamdem/contact/contact_law.hpp"
#include "jamdem/state/initial_packing.hpp"

namespace jamdem {

enum class LawKind { linear, hertz };

struct Material {
    double large_radius = 1.5e-3;        // r_L [m]
    double density = 2000.0;             // ρ [kg/m^3], both species
    LawKind law = LawKind::linear;
    bool clip_tensile = false;           // f = max(f, 0) instead of keeping the tensile part
    double stiffness = 1e5;              // k_n [N/m] (Hertz: [N/m^{3/2}])
    double damping = 1.0;                // γ_n [kg/s], all pairs
    std::optional<double> restitution;   // if set, γ_n per pair from e instead of `damping`
    double drag = 1.0;                   // background drag γ_b [kg/s]
    double hertz_reference_overlap = 1e-5;  // α_ref [m] for Hertz contact times
    bool operator==(const Material&) const = default;
};

/// The particles to place, large first (the insertion order of the random start); small radius
/// δ r_L.
std::vector<ParticleKind> bidisperse_kinds(std::size_t large, std::size_t small, double size_ratio,
                                           const Material& material);

/// The contact model; with `restitution` set, γ_n of each pair follows from e and the pair's
/// reduced mass (species_mass: smallest mass per species, as from species_min_mass()).
ContactModel make_contact_model(const Material& material, const std::vector<double>& species_mass);

}  // namespace jamdem
