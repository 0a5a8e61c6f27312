#include "jamdem/io/snapshot_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <initializer_list>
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

namespace {

// Legacy VTK writes binary data big-endian.
template <class T>
void put_big_endian(fmt::memory_buffer& out, T value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if constexpr (std::endian::native == std::endian::little) std::reverse(bytes, bytes + sizeof(T));
    out.append(bytes, bytes + sizeof(T));
}

// The legacy VTK polydata file, its arrays as text or as big-endian binary: one writer for
// both, so that the two carry the same values in the same order.
std::string vtk(const Snapshot& s, const StateAnalysis& a, bool binary) {
    JAMDEM_ASSERT(a.contact_network.degree.size() == s.particles.size() &&
                  a.rattler.size() == s.particles.size());
    const Particles& p = s.particles;
    const auto order = tag_order(p);
    const std::size_t n = p.size();
    fmt::memory_buffer out;
    auto put = std::back_inserter(out);
    auto reals = [&](std::initializer_list<double> values) {  // one row
        const double* const last = values.end() - 1;
        for (const double* x = values.begin(); x != values.end(); ++x) {
            if (binary) {
                put_big_endian(out, *x);
            } else {
                fmt::format_to(put, "{:.17g}{}", *x, x == last ? "\n" : " ");
            }
        }
    };
    auto integer = [&](std::int32_t k) {
        if (binary) {
            put_big_endian(out, k);
        } else {
            fmt::format_to(put, "{}\n", k);
        }
    };
    auto end_block = [&] {
        if (binary) out.push_back('\n');
    };
    fmt::format_to(put, "# vtk DataFile Version 3.0\njamdem snapshot\n{}\nDATASET POLYDATA\n"
                   "POINTS {} double\n", binary ? "BINARY" : "ASCII", n);
    for (std::size_t i : order) {
        const Vec3 r = s.box.wrap(p.position[i]);
        reals({r.x, r.y, r.z});
    }
    end_block();
    fmt::format_to(put, "VERTICES {} {}\n", n, 2 * n);
    for (std::size_t k = 0; k < n; ++k) {
        if (binary) {
            put_big_endian(out, std::int32_t{1});
            put_big_endian(out, static_cast<std::int32_t>(k));
        } else {
            fmt::format_to(put, "1 {}\n", k);
        }
    }
    end_block();
    fmt::format_to(put, "POINT_DATA {}\nFIELD FieldData 5\nradius 1 {} double\n", n, n);
    for (std::size_t i : order) reals({p.radius[i]});
    end_block();
    fmt::format_to(put, "species 1 {} int\n", n);
    for (std::size_t i : order) integer(p.species[i]);
    end_block();
    fmt::format_to(put, "velocity 3 {} double\n", n);
    for (std::size_t i : order) {
        const Vec3& v = p.velocity[i];
        reals({v.x, v.y, v.z});
    }
    end_block();
    fmt::format_to(put, "contacts 1 {} int\n", n);
    for (std::size_t i : order) integer(static_cast<std::int32_t>(a.contact_network.degree[i]));
    end_block();
    fmt::format_to(put, "rattler 1 {} int\n", n);
    for (std::size_t i : order) integer(a.rattler[i]);
    end_block();
    return fmt::to_string(out);
}

}  // namespace

std::string vtk_text(const Snapshot& s, const StateAnalysis& a) { return vtk(s, a, false); }

std::string vtk_binary(const Snapshot& s, const StateAnalysis& a) { return vtk(s, a, true); }

}  // namespace jamdem
