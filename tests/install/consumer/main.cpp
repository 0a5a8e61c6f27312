// A program that knows jamdem only as installed: a simple cubic lattice of 6 x 6 x 6 spheres,
// radius 0.501 at spacing 1, touches each of its 6 neighbours: Z = 6, no rattler.
#include <jamdem/jamdem.hpp>

#include <cstdio>

int main() {
    jamdem::Snapshot s;
    s.box = jamdem::PeriodicBox({6.0, 6.0, 6.0});
    for (int x = 0; x < 6; ++x)
        for (int y = 0; y < 6; ++y)
            for (int z = 0; z < 6; ++z) s.particles.add({x + 0.5, y + 0.5, z + 0.5}, 0.501, 1.0, 0);
    const jamdem::ContactModel model = jamdem::make_contact_model({}, {1.0});
    const jamdem::StateAnalysis a = jamdem::analyze_state(s, model);
    std::printf("jamdem %s: %zu contacts, Z = %g, rattlers %zu\n",
                std::string(jamdem::version).c_str(), a.contacts, a.by_species.z_total(),
                a.rattlers);
    return a.contacts == 648 && a.by_species.z_total() == 6.0 && a.rattlers == 0 ? 0 : 1;
}
