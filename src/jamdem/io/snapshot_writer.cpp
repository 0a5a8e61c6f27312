#include "jamdem/io/snapshot_writer.hpp"

#include <fmt/format.h>

#include <iterator>
#include <vector>

#include "jamdem/core/error.hpp"

namespace jamdem {

std::string lammps_dump_text(const Snapshot& s, const StateAnalysis& a, std::uint64_t timestep) {
    JAMDEM_ASSERT(a.contact_network.degree.size() == s.particles.size() &&
                  a.rattler.size() == s.particles.size());
    const Particles& p = s.particles;
    const Vec3& len = s.box.lengths();
    fmt::memory_buffer out;
    fmt::format_to(std::back_inserter(out),
                   "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp pp pp\n"
                   "0 {:.17g}\n0 {:.17g}\n0 {:.17g}\n"
                   "ITEM: ATOMS id type x y z radius vx vy vz contacts rattler\n",
                   timestep, p.size(), len.x, len.y, len.z);
    for (std::size_t i : tag_order(p)) {
        const Vec3 r = s.box.wrap(p.position[i]);
        const Vec3& v = p.velocity[i];
        fmt::format_to(std::back_inserter(out),
                       "{} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {} {}\n",
                       p.tag[i] + 1, p.species[i] + 1, r.x, r.y, r.z, p.radius[i], v.x, v.y, v.z,
                       a.contact_network.degree[i], int(a.rattler[i]));
    }
    return fmt::to_string(out);
}

std::string vtk_text(const Snapshot& s, const StateAnalysis& a) {
    JAMDEM_ASSERT(a.contact_network.degree.size() == s.particles.size() &&
                  a.rattler.size() == s.particles.size());
    const Particles& p = s.particles;
    const auto order = tag_order(p);
    const std::size_t n = p.size();
    fmt::memory_buffer out;
    auto put = std::back_inserter(out);
    fmt::format_to(put,
                   "# vtk DataFile Version 3.0\njamdem snapshot\nASCII\nDATASET POLYDATA\n"
                   "POINTS {} double\n",
                   n);
    for (std::size_t i : order) {
        const Vec3 r = s.box.wrap(p.position[i]);
        fmt::format_to(put, "{:.17g} {:.17g} {:.17g}\n", r.x, r.y, r.z);
    }
    fmt::format_to(put, "VERTICES {} {}\n", n, 2 * n);
    for (std::size_t k = 0; k < n; ++k) fmt::format_to(put, "1 {}\n", k);
    fmt::format_to(put, "POINT_DATA {}\nFIELD FieldData 5\nradius 1 {} double\n", n, n);
    for (std::size_t i : order) fmt::format_to(put, "{:.17g}\n", p.radius[i]);
    fmt::format_to(put, "species 1 {} int\n", n);
    for (std::size_t i : order) fmt::format_to(put, "{}\n", int(p.species[i]));
    fmt::format_to(put, "velocity 3 {} double\n", n);
    for (std::size_t i : order) {
        const Vec3& v = p.velocity[i];
        fmt::format_to(put, "{:.17g} {:.17g} {:.17g}\n", v.x, v.y, v.z);
    }
    fmt::format_to(put, "contacts 1 {} int\n", n);
    for (std::size_t i : order) fmt::format_to(put, "{}\n", a.contact_network.degree[i]);
    fmt::format_to(put, "rattler 1 {} int\n", n);
    for (std::size_t i : order) fmt::format_to(put, "{}\n", int(a.rattler[i]));
    return fmt::to_string(out);
}

}  // namespace jamdem
