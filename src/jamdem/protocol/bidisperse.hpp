#pragma once
/// The paper's system from its Material (config/material.hpp): the contact model and the
/// bidisperse particle set. Species 0 = large, 1 = small.
#include <vector>

#include "jamdem/config/material.hpp"
#include "jamdem/contact/contact_law.hpp"
#include "jamdem/state/initial_packing.hpp"

namespace jamdem {

/// The particles to place, large first (the insertion order of the random start); small radius
/// δ r_L.
std::vector<ParticleKind> bidisperse_kinds(std::size_t large, std::size_t small, double size_ratio,
                                           const Material& material);

/// The contact model; with `restitution` set, γ_n of each pair follows from e and the pair's
/// reduced mass (species_mass: smallest mass per species, as from species_min_mass()).
ContactModel make_contact_model(const Material& material, const std::vector<double>& species_mass);

}  // namespace jamdem
