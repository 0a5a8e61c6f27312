#include "jamdem/protocol/bidisperse.hpp"

#include "jamdem/contact/regime.hpp"

namespace jamdem {

std::vector<ParticleKind> bidisperse_kinds(std::size_t large, std::size_t small, double size_ratio,
                                           const Material& material) {
    std::vector<ParticleKind> kinds;
    kinds.reserve(large + small);
    kinds.insert(kinds.end(), large, {material.large_radius, material.density, 0});
    kinds.insert(kinds.end(), small, {material.large_radius * size_ratio, material.density, 1});
    return kinds;
}

ContactModel make_contact_model(const Material& material,
                                const std::vector<double>& species_mass) {
    ContactModel model;
    if (material.law == LawKind::linear) {
        model.law = LinearSpringDashpot{material.clip_tensile};
    } else {
        model.law = Hertz{material.clip_tensile, material.hertz_reference_overlap};
    }
    const int n = static_cast<int>(species_mass.size());
    model.table = ContactTable(n, {material.stiffness, material.damping});
    if (!material.restitution) return model;
    for (int a = 0; a < n; ++a) {
        for (int b = a; b < n; ++b) {
            const double ma = species_mass[static_cast<std::size_t>(a)];
            const double mb = species_mass[static_cast<std::size_t>(b)];
            if (ma <= 0.0 || mb <= 0.0) continue;
            const auto sa = static_cast<Species>(a), sb = static_cast<Species>(b);
            const double k = linear_stiffness(model, sa, sb);
            model.table.set(sa, sb,
                            {material.stiffness,
                             damping_for_restitution(*material.restitution, ma * mb / (ma + mb), k)});
        }
    }
    return model;
}

}  // namespace jamdem
