#pragma once
/// The contact network of a static state and its statistics by species: contacts, partial
/// contact numbers (Petit et al., PRL 125, 215501 (2020), Fig. 2) and the force network left
/// after iterative rattler removal. Pure functions over a snapshot: nothing here changes a
/// particle. Works for any number of species (the species index of each particle).
///
/// Precondition of every function: positions wrapped into the box (PeriodicBox::wrap). A box
/// wider than 2 (2 R_max + max(0, −threshold)) per axis is searched with HierarchicalGrid, a
/// narrower one over all 27 nearest periodic images (periodic_image_pairs): there a pair may
/// touch through two images, which are two contacts.
/// Conventions: C_nm is the number of contact ends of species-n particles that touch a
/// species-m particle, summed over the species-n particles, so C_nm = C_mn, and an n–n contact
/// counts twice in C_nn. Z_nm = C_nm / N_n, hence N_L Z_LS = N_S Z_SL (docs/analysis.md).
#include <cstdint>
#include <utility>
#include <vector>

#include "jamdem/neighbor/pair_list.hpp"
#include "jamdem/state/snapshot.hpp"

namespace jamdem {

/// Contacts as an undirected graph: each contact once as (i, j) with i < j (twice for a pair
/// touching through two periodic images of a small box), plus per-particle contact counts.
struct ContactNetwork {
    std::vector<std::pair<Index, Index>> pairs;  // i < j, sorted
    std::vector<Index> degree;                   // contacts of each particle
};

/// Candidate pairs for contacts with overlap α > threshold [m] with skin max(0, −threshold):
/// HierarchicalGrid; all pairs when they are fewer than the grid's cells (a few spheres in a
/// vast box); all periodic images in a small box. Shared with the pressure
/// measurement so the search runs once. Throws InputError when a box side is below the
/// largest diameter plus that skin (a sphere would reach its own image).
PairList contact_candidates(const Snapshot& snapshot, double threshold);

/// Contacts with overlap α = R_i + R_j − |r_ij| > threshold [m] among `candidates`, which must
/// hold every such pair (as contact_candidates() builds them). Throws InputError naming the
/// atoms when two candidates coincide.
ContactNetwork find_contacts(const Snapshot& snapshot, const PairList& candidates,
                             double threshold = 0.0);

/// Contacts with overlap α > threshold [m] (default 0: touching or overlapping spheres).
ContactNetwork find_contacts(const Snapshot& snapshot, double threshold = 0.0);

/// Number of species classes: 1 + the largest species index (0 for no particles).
int species_count(const Particles& particles);

/// Contact counts by species pair, for `count` species.
struct SpeciesContacts {
    int count = 0;                         // number of species S
    std::vector<std::size_t> particles;    // N_n, size S
    std::vector<std::size_t> contact_ends; // C_nm, row-major S × S (see the header contract)

    /// C_nm.
    std::size_t c(int n, int m) const {
        return contact_ends[static_cast<std::size_t>(n * count + m)];
    }
    /// Z_nm = C_nm / N_n; 0 when species n has no particle.
    double z(int n, int m) const;
    /// Z = Σ_nm C_nm / N = 2 × contacts / N.
    double z_total() const;
    /// Z_mix = Σ_{n≠m} C_nm / N; for two species (C_LS + C_SL) / N, the reading of the paper's
    /// "(Z_LS + Z_SL)/N" that is dimensionless (docs/analysis.md).
    double z_mix() const;
};

/// Counts of `network` by species, for species_count(particles) species. `included` (optional,
/// size N) restricts the count to particles with included[i] != 0 and to contacts between two
/// of them; N_n then counts the included particles only.
SpeciesContacts count_by_species(const Particles& particles, const ContactNetwork& network,
                                 const std::vector<std::uint8_t>* included = nullptr);

/// The force network: in_network[i] = 1 unless i is a rattler. Rattlers are removed iteratively:
/// every particle with fewer than min_contacts contacts among the remaining particles is removed,
/// until none is left (the (min_contacts)-core of the contact graph; d + 1 = 4 in 3D).
/// degree[i] is i's contact count within the network (0 for rattlers).
struct ForceNetwork {
    std::vector<std::uint8_t> in_network;
    std::vector<Index> degree;
    std::size_t size = 0;      // particles in the network
    std::size_t contacts = 0;  // contacts between two network particles
};

/// Iterative rattler removal by a work queue, O(N + contacts). min_contacts ≥ 1.
ForceNetwork remove_rattlers(const ContactNetwork& network, int min_contacts = 4);

}  // namespace jamdem
