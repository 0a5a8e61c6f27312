#include "jamdem/analysis/state_analysis.hpp"

#include <cmath>
#include <utility>
#include <variant>

#include "jamdem/dynamics/pair_kernel.hpp"

namespace jamdem {

StateAnalysis analyze_state(const Snapshot& snapshot, const ContactModel& model,
                            const StateAnalysisOptions& options) {
    const Particles& p = snapshot.particles;
    StateAnalysis out;
    out.particles = p.size();
    out.phi = solid_volume(p) / snapshot.box.volume();

    const PairList candidates = contact_candidates(snapshot, options.threshold);
    ContactNetwork contacts = find_contacts(snapshot, candidates, options.threshold);
    out.contacts = contacts.pairs.size();
    out.by_species = count_by_species(p, contacts);

    // The pair loop counts every pair with α > 0 (the force law's support), whatever the
    // contact threshold: the pressure is a property of the forces, not of the network rule.
    const ForceTotals totals =
        measure_contacts(model, snapshot.box, candidates, p, options.strain_rate);
    const bool no_network = totals.potential_energy <=
                            static_cast<double>(p.size()) * options.network_energy_floor;
    const ForceNetwork force_network =
        no_network ? ForceNetwork{std::vector<std::uint8_t>(p.size(), 0), {}, 0, 0}
                   : remove_rattlers(contacts, options.min_contacts);
    out.rattlers = p.size() - force_network.size;
    out.z_network = force_network.size == 0
                        ? 0.0
                        : 2.0 * static_cast<double>(force_network.contacts) /
                              static_cast<double>(force_network.size);
    out.network.resize(static_cast<std::size_t>(out.by_species.count));
    for (Index i = 0; i < p.size(); ++i) {
        SpeciesNetwork& s = out.network[p.species[i]];
        ++s.particles;
        s.network += force_network.in_network[i];
    }
    for (SpeciesNetwork& s : out.network) {
        s.fraction = s.particles == 0 ? 0.0
                                      : static_cast<double>(s.network) /
                                            static_cast<double>(s.particles);
    }

    for (Index i = 0; i < p.size(); ++i) {
        out.kinetic_energy += 0.5 * norm2(p.velocity[i]) / p.inv_mass[i];
    }
    out.potential_energy = totals.potential_energy;
    out.max_relative_overlap = totals.max_relative_overlap;
    const double volume = snapshot.box.volume();
    out.virial_pressure = totals.virial / (3.0 * volume);
    out.pressure = (2.0 * out.kinetic_energy + totals.virial) / (3.0 * volume);
    out.large_diameter =
        options.large_diameter > 0.0 ? options.large_diameter : 2.0 * largest_radius(p);
    out.stiffness = options.stiffness > 0.0 ? options.stiffness : linear_stiffness(model, 0, 0);
    out.pressure_dimensionless = out.pressure * out.large_diameter / out.stiffness;
    out.rattler.resize(p.size());
    for (Index i = 0; i < p.size(); ++i) out.rattler[i] = force_network.in_network[i] == 0 ? 1 : 0;
    out.contact_network = std::move(contacts);
    return out;
}

ContactForces contact_forces(const Snapshot& snapshot, const ContactModel& model,
                             const ContactNetwork& network, double strain_rate) {
    const Particles& p = snapshot.particles;
    ContactForces out;
    out.overlap.reserve(network.pairs.size());
    out.force.reserve(network.pairs.size());
    std::visit(
        [&](const auto& law) {
            // The pair loop's arithmetic (dynamics/pair_kernel.hpp), on the minimum image.
            for (const auto& [i, j] : network.pairs) {
                const Vec3 d = snapshot.box.minimum_image(p.position[i] - p.position[j]);
                const NormalContact n = normal_contact(
                    law, model.table(p.species[i], p.species[j]), d, norm2(d),
                    p.radius[i] + p.radius[j], p.velocity[i] - p.velocity[j], strain_rate);
                out.overlap.push_back(n.overlap);
                out.force.push_back(n.force);
            }
        },
        model.law);
    return out;
}

BranchState branch_state(const StateAnalysis& state) {
    auto fraction = [&](std::size_t species) {
        return species < state.network.size() ? state.network[species].fraction : 0.0;
    };
    // Without large particles (X_S = 1) the small ones carry the network.
    const bool large_present = !state.network.empty() && state.network[0].particles > 0;
    return {state.phi, large_present ? fraction(0) : fraction(1), fraction(1), state.z_network,
            state.pressure_dimensionless};
}

}  // namespace jamdem
