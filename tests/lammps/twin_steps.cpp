// twin_steps IN.data OUT.data STEPS EVERY FINAL.txt: the jamdem half of the LAMMPS twin check.
// Reads a state, gives it random velocities (so that dashpots and drag act), writes it as
// OUT.data for LAMMPS, advances it STEPS steps at fixed volume with the paper's model and prints
// "step virial_pressure kinetic_energy" every EVERY steps, as in.twin.lmp makes LAMMPS print;
// the first line is the time step, which the LAMMPS run must use. FINAL.txt gets
// "id x y z fx fy fz" of the last step (the forces the last half-kick used), sorted by id.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <exception>

#include "jamdem/contact/regime.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/io/lammps_data.hpp"
#include "jamdem/io/text_file.hpp"
#include "support/scenes.hpp"

int main(int argc, char** argv) {
    using namespace jamdem;
    if (argc != 6) {
        fmt::print(stderr, "usage: twin_steps IN.data OUT.data STEPS EVERY FINAL.txt\n");
        return 2;
    }
    try {
        Snapshot s = read_lammps_data(argv[1]);
        test::randomize_velocities(s.particles, 0.02, 9);
        write_atomically(argv[2], lammps_data_text(s, 0));
        s = read_lammps_data(argv[2]);  // exactly what LAMMPS reads

        const Material material;
        int species = 0;
        for (Species sp : s.particles.species) species = std::max(species, static_cast<int>(sp) + 1);
        const std::vector<double> species_mass = species_min_mass(s.particles, species);
        const ContactModel model = make_contact_model(material, species_mass);
        const double dt = default_time_step(pair_regimes(model, species_mass, material.drag));
        double smallest = s.particles.radius[0];
        for (double r : s.particles.radius) smallest = std::min(smallest, r);
        Simulation sim(std::move(s.particles), s.box, model, {dt, material.drag, smallest});
        const unsigned long steps = std::strtoul(argv[3], nullptr, 10);
        const unsigned long every = std::strtoul(argv[4], nullptr, 10);
        fmt::print("dt {:.17g}\n", dt);
        for (unsigned long step = 0; step <= steps; ++step) {
            if (step % every == 0) {
                const Observables o = sim.observe();
                const double virial = o.pressure - 2.0 * o.kinetic_energy / (3.0 * sim.box().volume());
                fmt::print("{} {:.17g} {:.17g}\n", step, virial, o.kinetic_energy);
            }
            if (step < steps) sim.step();
        }
        const Particles& p = sim.particles();
        std::string final;
        for (std::size_t i : tag_order(p)) {
            const Vec3 r = sim.box().wrap(p.position[i]);
            const Vec3& f = p.force[i];
            final += fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", p.tag[i] + 1,
                                 r.x, r.y, r.z, f.x, f.y, f.z);
        }
        write_atomically(argv[5], final);
    } catch (const std::exception& e) {
        fmt::print(stderr, "twin_steps: {}\n", e.what());
        return 2;
    }
    return 0;
}
