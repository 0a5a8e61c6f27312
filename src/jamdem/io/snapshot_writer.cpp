#include "jamdem/io/snapshot_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <numeric>
#include <vector>

namespace jamdem {

std::string lammps_dump_text(const Snapshot& s, std::uint64_t timestep) {
    const Particles& p = s.particles;
    const Vec3& len = s.box.lengths();
    fmt::memory_buffer out;
    fmt::format_to(std::back_inserter(out),
                   "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp pp pp\n"
                   "0 {:.17g}\n0 {:.17g}\n0 {:.17g}\nITEM: ATOMS id type x y z radius\n",
                   timestep, p.size(), len.x, len.y, len.z);
    for (std::size_t i : tag_order(p)) {
        const Vec3 r = s.box.wrap(p.position[i]);
        fmt::format_to(std::back_inserter(out), "{} {} {:.17g} {:.17g} {:.17g} {:.17g}\n",
                       p.tag[i] + 1, p.species[i] + 1, r.x, r.y, r.z, p.radius[i]);
    }
    return fmt::to_string(out);
}

std::string vtk_text(const Snapshot& s) {
    const Particles& p = s.particles;
    const auto order = tag_order(p);
    fmt::memory_buffer out;
    fmt::format_to(std::back_inserter(out),
                   "# vtk DataFile Version 3.0\njamdem snapshot\nASCII\nDATASET POLYDATA\n"
                   "POINTS {} double\n", p.size());
    for (std::size_t i : order) {
        const Vec3 r = s.box.wrap(p.position[i]);
        fmt::format_to(std::back_inserter(out), "{:.17g} {:.17g} {:.17g}\n", r.x, r.y, r.z);
    }
    fmt::format_to(std::back_inserter(out), "POINT_DATA {}\nSCALARS radius double 1\n"
                   "LOOKUP_TABLE default\n", p.size());
    for (std::size_t i : order) fmt::format_to(std::back_inserter(out), "{:.17g}\n", p.radius[i]);
    fmt::format_to(std::back_inserter(out), "SCALARS species int 1\nLOOKUP_TABLE default\n");
    for (std::size_t i : order) fmt::format_to(std::back_inserter(out), "{}\n", int(p.species[i]));
    return fmt::to_string(out);
}

}  // namespace jamdem
