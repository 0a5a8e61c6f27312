#pragma once
/// Everything measured on one static state: contacts and partial contact numbers by species,
/// the force network after rattler removal, pressure and energies. A pure function of the
/// snapshot and the contact model (HOOMD's Compute, jax-md's quantity.py): re-running it on a
/// saved state gives the same numbers. The pressure reuses the engine's one pair loop
/// (dynamics/pair_kernel.hpp, PairMode::measure) on the same candidate list as the contacts.
///
/// Preconditions: positions wrapped; the model's table covers every species present.
#include <cstdint>
#include <vector>

#include "jamdem/analysis/contacts.hpp"
#include "jamdem/analysis/jamming.hpp"
#include "jamdem/contact/contact_law.hpp"

namespace jamdem {

struct StateAnalysisOptions {
    double threshold = 0.0;       // a contact needs overlap α > threshold [m]
    int min_contacts = 4;         // rattler rule: fewer than d + 1 contacts
    double large_diameter = 0.0;  // d_L [m] for p·d_L/k_n; 0: twice the largest radius
    double stiffness = 0.0;       // k_n [N/m] for p·d_L/k_n; 0: the model's linearised L–L value
    double strain_rate = 0.0;     // isotropic true strain rate [1/s] for the dashpot's affine part
    /// A state with E_pot ≤ N × this [J] has no force network (every particle a rattler),
    /// whatever its residual overlaps: O'Hern et al. (PRE 68, 011306, 2003)'s jamming criterion
    /// for minimised states. 0: the rattler rule alone decides.
    double network_energy_floor = 0.0;
};

/// Per-species share of the force network.
struct SpeciesNetwork {
    std::size_t particles = 0;  // N_n
    std::size_t network = 0;    // non-rattlers of species n
    double fraction = 0.0;      // n_n = network / particles (0 for an empty species)
};

struct StateAnalysis {
    std::size_t particles = 0;
    double phi = 0.0;                       // solid volume / box volume
    std::size_t contacts = 0;               // pairs with α > threshold
    SpeciesContacts by_species;             // C_nm and Z_nm of all particles
    std::vector<SpeciesNetwork> network;    // n_L, n_S, ... per species
    std::size_t rattlers = 0;
    double z_network = 0.0;                 // Z*: mean contact number of the non-rattlers
    double pressure = 0.0;                  // (2 E_kin + W) / (3V) [Pa]
    double virial_pressure = 0.0;           // W / (3V) [Pa], contact forces only
    double pressure_dimensionless = 0.0;    // pressure · d_L / k_n
    double potential_energy = 0.0;          // Σ U(α) over overlapping pairs [J]
    double kinetic_energy = 0.0;            // Σ m v² / 2 of the peculiar velocities [J]
    double max_relative_overlap = 0.0;      // max α / min(R_i, R_j)
    double large_diameter = 0.0;            // d_L used [m]
    double stiffness = 0.0;                 // k_n used [N/m]
    ContactNetwork contact_network;         // each contact (i < j) and each particle's count
    std::vector<std::uint8_t> rattler;      // per particle: 1 for a rattler, 0 in the network
};

/// Measures one state. Throws InputError when a box side is below the largest diameter or two
/// particles coincide (contacts.hpp).
StateAnalysis analyze_state(const Snapshot& snapshot, const ContactModel& model,
                            const StateAnalysisOptions& options = {});

/// Overlap α = R_i + R_j − |r_ij| [m] and normal force f [N] (the law's force at α and the
/// overlap rate, positive = repulsive: what the pair loop applies) of each contact of
/// `network`, in its order.
struct ContactForces {
    std::vector<double> overlap;
    std::vector<double> force;
};
ContactForces contact_forces(const Snapshot& snapshot, const ContactModel& model,
                             const ContactNetwork& network, double strain_rate = 0.0);

/// The record analyze_branch() reads: n_L (species 0; n_S when there are no large particles,
/// so that a packing of small spheres alone jams too), n_S (species 1; 0 if absent), Z* and
/// p·d_L/k_n.
BranchState branch_state(const StateAnalysis& state);

}  // namespace jamdem
