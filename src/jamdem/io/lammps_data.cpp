#include "jamdem/io/lammps_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <sstream>
#include <vector>

#include "jamdem/core/error.hpp"
#include "jamdem/io/packing_checks.hpp"
#include "jamdem/io/text_file.hpp"

namespace jamdem {

namespace {

std::string strip_comment(const std::string& line) {
    const auto hash = line.find('#');
    return hash == std::string::npos ? line : line.substr(0, hash);
}

bool is_blank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace

Snapshot read_lammps_data(const std::string& path) {
    return parse_lammps_data(read_maybe_gzipped(path), path);
}

Snapshot parse_lammps_data(std::string text, const std::string& origin) {
    // Each atom takes a line of at least two characters: a bound on N before anything is sized
    // by it.
    const std::size_t max_atoms = text.size() / 2;
    std::istringstream in(std::move(text));
    auto fail = [&](std::size_t line, const std::string& what) {
        return InputError(fmt::format("{}:{}: {}", origin, line, what));
    };

    std::string line;
    std::size_t line_no = 1;
    std::getline(in, line);  // title line
    std::size_t atoms = 0;
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    bool have_box[3] = {false, false, false};
    std::string section;
    // Header: counts and box, up to the first section keyword.
    while (std::getline(in, line)) {
        ++line_no;
        const std::string s = strip_comment(line);
        if (is_blank(s)) continue;
        std::istringstream words(s);
        if (s.find("atoms") != std::string::npos && s.find("atom types") == std::string::npos) {
            long long count = 0;
            words >> count;
            if (!words.fail() && (count < 1 || static_cast<unsigned long long>(count) > max_atoms)) {
                throw fail(line_no, fmt::format("{} atoms: the count must be in [1, {}] (one "
                                                "line per atom in this file)", count, max_atoms));
            }
            atoms = static_cast<std::size_t>(count);
        } else if (s.find("xlo xhi") != std::string::npos) {
            words >> lo[0] >> hi[0];
            have_box[0] = true;
        } else if (s.find("ylo yhi") != std::string::npos) {
            words >> lo[1] >> hi[1];
            have_box[1] = true;
        } else if (s.find("zlo zhi") != std::string::npos) {
            words >> lo[2] >> hi[2];
            have_box[2] = true;
        } else if (s.find("xy xz yz") != std::string::npos) {
            throw fail(line_no, "triclinic boxes are not supported");
        } else if (std::isalpha(static_cast<unsigned char>(s[s.find_first_not_of(" \t")]))) {
            words >> section;
            break;
        }
        if (words.fail()) throw fail(line_no, "cannot read header line '" + s + "'");
    }
    if (atoms == 0) throw fail(line_no, "no 'N atoms' line in the header");
    for (int a = 0; a < 3; ++a) {
        if (!have_box[a] || !(hi[a] > lo[a])) throw fail(line_no, "missing or empty box bounds");
    }

    const Vec3 lengths{hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
    if (!box_is_usable(lengths)) {
        throw fail(line_no, fmt::format("box sides {:.4g} x {:.4g} x {:.4g}: each must be finite "
                                        "and above 1e-308", lengths.x, lengths.y, lengths.z));
    }
    Snapshot out;
    out.box = PeriodicBox(lengths);
    std::vector<std::size_t> slot_of_id(atoms + 1, atoms);
    bool have_atoms = false;
    while (!section.empty()) {
        std::string next;
        if (section == "Atoms") {
            if (line.find("sphere") == std::string::npos && line.find('#') != std::string::npos) {
                throw fail(line_no, "Atoms section is not atom_style sphere");
            }
            std::size_t read = 0;
            while (read < atoms && std::getline(in, line)) {
                ++line_no;
                const std::string s = strip_comment(line);
                if (is_blank(s)) continue;
                std::istringstream words(s);
                std::size_t id = 0;
                int type = 0;
                double diameter = 0, density = 0, x = 0, y = 0, z = 0;
                words >> id >> type >> diameter >> density >> x >> y >> z;
                if (words.fail()) throw fail(line_no, "expected 'id type diameter density x y z'");
                if (id < 1 || id > atoms || slot_of_id[id] != atoms) {
                    throw fail(line_no, fmt::format("atom id {} is out of range or repeated", id));
                }
                if (type < 1 || type > 255 || !(diameter > 0) || !(density > 0) ||
                    !std::isfinite(diameter * density)) {
                    throw fail(line_no, "type must be in [1, 255], diameter and density > 0");
                }
                const Vec3 r{x - lo[0], y - lo[1], z - lo[2]};
                if (!(std::isfinite(r.x + r.y + r.z) && position_is_wrappable(r, lengths))) {
                    throw fail(line_no, fmt::format("atom {} lies more than 1e15 box lengths "
                                                    "outside the box", id));
                }
                slot_of_id[id] = out.particles.size();
                out.particles.add(r, 0.5 * diameter, density,
                                  static_cast<Species>(type - 1));
                out.particles.tag.back() = static_cast<Index>(id - 1);
                ++read;
            }
            if (read < atoms) {
                throw fail(line_no, fmt::format("file ends after {} of {} atoms", read, atoms));
            }
            have_atoms = true;
        } else if (section == "Velocities") {
            if (!have_atoms) throw fail(line_no, "Velocities before Atoms");
            std::size_t read = 0;
            while (read < atoms && std::getline(in, line)) {
                ++line_no;
                const std::string s = strip_comment(line);
                if (is_blank(s)) continue;
                std::istringstream words(s);
                std::size_t id = 0;
                Vec3 v;
                words >> id >> v.x >> v.y >> v.z;
                if (words.fail() || id < 1 || id > atoms) {
                    throw fail(line_no, "expected 'id vx vy vz' with a known id");
                }
                out.particles.velocity[slot_of_id[id]] = v;
                ++read;
            }
            if (read < atoms) {
                throw fail(line_no, fmt::format("file ends after {} of {} velocities", read, atoms));
            }
        } else {
            // Sections jamdem does not use (Masses, Bonds, ...): skip to the next keyword.
        }
        section.clear();
        while (std::getline(in, line)) {
            ++line_no;
            const std::string s = strip_comment(line);
            if (is_blank(s)) continue;
            const auto first = s.find_first_not_of(" \t");
            if (std::isalpha(static_cast<unsigned char>(s[first]))) {
                std::istringstream(s) >> next;
                section = next;
                break;
            }
        }
    }
    if (!have_atoms) throw fail(line_no, "no Atoms section");
    for (auto& r : out.particles.position) r = out.box.wrap(r);
    return out;
}

std::string lammps_data_text(const Snapshot& s, std::uint64_t timestep) {
    const Particles& p = s.particles;
    int types = 2;
    for (Species sp : p.species) types = std::max(types, static_cast<int>(sp) + 1);
    const Vec3& len = s.box.lengths();
    fmt::memory_buffer out;
    const auto put = std::back_inserter(out);
    fmt::format_to(put, "LAMMPS data file written by jamdem, step {}\n\n{} atoms\n{} atom types\n\n"
        "0 {:.17g} xlo xhi\n0 {:.17g} ylo yhi\n0 {:.17g} zlo zhi\n\nAtoms # sphere\n\n",
        timestep, p.size(), types, len.x, len.y, len.z);
    const auto order = tag_order(p);
    for (std::size_t i : order) {
        const Vec3 r = s.box.wrap(p.position[i]);
        const double density = 1.0 / (p.inv_mass[i] * Particles::sphere_volume(p.radius[i]));
        fmt::format_to(put, "{} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} 0 0 0\n", p.tag[i] + 1,
            p.species[i] + 1, 2.0 * p.radius[i], density, r.x, r.y, r.z);
    }
    fmt::format_to(put, "\nVelocities\n\n");
    for (std::size_t i : order) {
        const Vec3& v = p.velocity[i];
        fmt::format_to(put, "{} {:.17g} {:.17g} {:.17g} 0 0 0\n", p.tag[i] + 1, v.x, v.y, v.z);
    }
    return fmt::to_string(out);
}

}  // namespace jamdem
