#include "jamdem/io/lammps_dump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>
#include <unordered_set>

#include "jamdem/core/error.hpp"
#include "jamdem/io/packing_checks.hpp"
#include "jamdem/io/text_file.hpp"

namespace jamdem {

namespace {

std::vector<std::string_view> split_lines(std::string_view text) {
    std::vector<std::string_view> lines;
    while (!text.empty()) {
        const auto end = text.find('\n');
        lines.push_back(text.substr(0, end));
        if (end == std::string_view::npos) break;
        text.remove_prefix(end + 1);
    }
    return lines;
}

std::vector<std::string_view> split_words(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t k = 0;
    while (true) {
        k = line.find_first_not_of(" \t\r", k);
        if (k == std::string_view::npos) break;
        const auto end = std::min(line.find_first_of(" \t\r", k), line.size());
        words.push_back(line.substr(k, end - k));
        k = end;
    }
    return words;
}

template <class T>
bool parse(std::string_view word, T& value) {
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    return error == std::errc() && end == word.data() + word.size();
}

// The atom columns a frame's ATOMS line names, by role; -1 where absent.
struct Columns {
    int id = -1, type = -1, size = -1, mass = -1;
    int position[3] = {-1, -1, -1};
    int velocity[3] = {-1, -1, -1};
    bool scaled = false;
    bool diameter = false;
    std::vector<int> extra;
};

class DumpParser {
public:
    DumpParser(std::string text, const std::string& origin, const DumpReadOptions& options)
        : path_(origin), options_(options), text_(std::move(text)), lines_(split_lines(text_)) {}

    std::vector<DumpFrame> frames() {
        std::vector<DumpFrame> out;
        while (skip_blank()) {
            const std::string_view item = item_name(lines_[next_]);
            if (item == "TIMESTEP") {
                out.push_back(frame());
            } else {
                skip_section();
            }
        }
        if (out.empty()) throw fail(lines_.size(), "no 'ITEM: TIMESTEP' frame in the file");
        return out;
    }

private:
    InputError fail(std::size_t line_no, const std::string& what) const {
        return InputError(fmt::format("{}:{}: {}", path_, line_no, what));
    }

    // Moves next_ to the next non-blank line; false at the end of the file.
    bool skip_blank() {
        while (next_ < lines_.size() && split_words(lines_[next_]).empty()) ++next_;
        return next_ < lines_.size();
    }

    // The text after "ITEM: ", or throws when the line is not an ITEM line.
    std::string_view item_name(std::string_view line) const {
        constexpr std::string_view kItem = "ITEM:";
        if (line.substr(0, kItem.size()) != kItem) {
            throw fail(next_ + 1, fmt::format("expected an 'ITEM:' line, found '{}'", line));
        }
        std::string_view rest = line.substr(kItem.size());
        rest.remove_prefix(std::min(rest.find_first_not_of(" \t"), rest.size()));
        while (!rest.empty() && (rest.back() == '\r' || rest.back() == ' ')) rest.remove_suffix(1);
        return rest;
    }

    void skip_section() {
        ++next_;
        while (next_ < lines_.size() && lines_[next_].substr(0, 5) != "ITEM:") ++next_;
    }

    // The words of the line after the current ITEM line; throws at the end of the file.
    std::vector<std::string_view> data_line(const char* what) {
        ++next_;
        if (next_ >= lines_.size()) throw fail(lines_.size(), fmt::format("file ends before {}", what));
        return split_words(lines_[next_]);
    }

    std::string_view expect_item(std::string_view name) {
        if (!skip_blank()) {
            throw fail(lines_.size(), fmt::format("file ends before 'ITEM: {}'", name));
        }
        const std::string_view item = item_name(lines_[next_]);
        if (item.substr(0, name.size()) != name) {
            throw fail(next_ + 1, fmt::format("expected 'ITEM: {}', found 'ITEM: {}'", name, item));
        }
        return item.substr(name.size());
    }

    DumpFrame frame() {
        DumpFrame out;
        const std::size_t frame_line = next_ + 1;
        auto words = data_line("the timestep");
        if (words.size() != 1 || !parse(words[0], out.timestep)) {
            throw fail(next_ + 1, "expected one integer timestep");
        }
        ++next_;
        expect_item("NUMBER OF ATOMS");
        std::size_t atoms = 0;
        words = data_line("the number of atoms");
        if (words.size() != 1 || !parse(words[0], atoms) || atoms == 0) {
            throw fail(next_ + 1, "expected a positive number of atoms");
        }
        ++next_;
        const auto flags = split_words(expect_item("BOX BOUNDS"));
        if (std::find(flags.begin(), flags.end(), "xy") != flags.end()) {
            throw fail(next_ + 1, "triclinic boxes are not supported");
        }
        for (std::string_view f : flags) {
            if (f != "pp") {
                throw fail(next_ + 1, fmt::format("boundary '{}' is not periodic: jamdem needs "
                                                  "'pp pp pp'", f));
            }
        }
        double lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            words = data_line("the box bounds");
            if (words.size() < 2 || !parse(words[0], lo[a]) || !parse(words[1], hi[a]) ||
                !(hi[a] > lo[a])) {
                throw fail(next_ + 1, "expected box bounds 'lo hi' with hi > lo");
            }
        }
        const Vec3 lengths{hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
        if (!box_is_usable(lengths)) {
            throw fail(next_, fmt::format("box sides {:.4g} x {:.4g} x {:.4g}: each must be "
                                          "finite and above 1e-308", lengths.x, lengths.y, lengths.z));
        }
        ++next_;
        out.snapshot.box = PeriodicBox(lengths);
        const auto names = split_words(expect_item("ATOMS"));
        const Columns columns = find_columns(names);
        for (int c : columns.extra) out.extra_names.emplace_back(names[static_cast<std::size_t>(c)]);
        out.extra.assign(columns.extra.size(), {});

        std::unordered_set<std::int64_t> ids;
        std::vector<double> values(names.size());
        for (std::size_t read = 0; read < atoms; ++read) {
            ++next_;
            if (next_ >= lines_.size()) {
                throw fail(lines_.size(),
                           fmt::format("file ends after {} of {} atoms of the frame at line {}",
                                       read, atoms, frame_line));
            }
            if (lines_[next_].substr(0, 5) == "ITEM:") {
                throw fail(next_ + 1, fmt::format("'ITEM:' after {} of {} atoms of the frame at "
                                                  "line {}", read, atoms, frame_line));
            }
            words = split_words(lines_[next_]);
            if (words.size() != names.size()) {
                throw fail(next_ + 1, fmt::format("expected {} columns, found {}", names.size(),
                                                  words.size()));
            }
            for (std::size_t c = 0; c < words.size(); ++c) {
                if (!parse(words[c], values[c]) || !std::isfinite(values[c])) {
                    throw fail(next_ + 1, fmt::format("column '{}': '{}' is not a finite number",
                                                      names[c], words[c]));
                }
            }
            add_atom(columns, values, lo, out, ids);
            for (std::size_t c = 0; c < columns.extra.size(); ++c) {
                out.extra[c].push_back(values[static_cast<std::size_t>(columns.extra[c])]);
            }
        }
        ++next_;
        return out;
    }

    Columns find_columns(const std::vector<std::string_view>& names) const {
        Columns out;
        std::vector<bool> used(names.size(), false);
        auto find = [&](std::string_view name) {
            const auto it = std::find(names.begin(), names.end(), name);
            if (it == names.end()) return -1;
            used[static_cast<std::size_t>(it - names.begin())] = true;
            return static_cast<int>(it - names.begin());
        };
        out.id = find("id");
        out.type = find("type");
        out.size = find("radius");
        if (out.size < 0) {
            out.size = find("diameter");
            out.diameter = out.size >= 0;
        }
        out.mass = find("mass");
        constexpr const char* kAxes[3] = {"x", "y", "z"};
        // Wrapped, then unwrapped, then scaled coordinates, whichever comes first in full.
        for (const char* suffix : {"", "u", "s", "su"}) {
            int found[3];
            for (int a = 0; a < 3; ++a) {
                found[a] = static_cast<int>(std::find(names.begin(), names.end(),
                                                      std::string(kAxes[a]) + suffix) -
                                            names.begin());
            }
            const auto n = static_cast<int>(names.size());
            if (found[0] < n && found[1] < n && found[2] < n) {
                for (int a = 0; a < 3; ++a) out.position[a] = find(std::string(kAxes[a]) + suffix);
                out.scaled = suffix[0] == 's';
                break;
            }
        }
        for (int a = 0; a < 3; ++a) out.velocity[a] = find(std::string("v") + kAxes[a]);
        const bool some_velocity = out.velocity[0] >= 0 || out.velocity[1] >= 0 || out.velocity[2] >= 0;
        const bool all_velocity = out.velocity[0] >= 0 && out.velocity[1] >= 0 && out.velocity[2] >= 0;
        if (out.id < 0 || out.type < 0 || out.size < 0 || out.position[0] < 0 ||
            (some_velocity && !all_velocity)) {
            throw fail(next_ + 1, "ATOMS needs columns id, type, radius (or diameter), x y z (or "
                                  "xs ys zs, xu yu zu, xsu ysu zsu), and vx vy vz together if any");
        }
        for (std::size_t c = 0; c < names.size(); ++c) {
            if (!used[c]) out.extra.push_back(static_cast<int>(c));
        }
        return out;
    }

    void add_atom(const Columns& columns, const std::vector<double>& values, const double lo[3],
                  DumpFrame& frame, std::unordered_set<std::int64_t>& ids) const {
        auto at = [&](int c) { return values[static_cast<std::size_t>(c)]; };
        const double id = at(columns.id), type = at(columns.type);
        if (id != std::floor(id) || id < 1 || id > 4e9 ||
            !ids.insert(static_cast<std::int64_t>(id)).second) {
            throw fail(next_ + 1, fmt::format("atom id {} is not a positive integer or repeated", id));
        }
        if (type != std::floor(type) || type < 1 || type > 255) {
            throw fail(next_ + 1, fmt::format("type {} is not an integer in [1, 255]", type));
        }
        const double radius = columns.diameter ? 0.5 * at(columns.size) : at(columns.size);
        const double mass = columns.mass >= 0 ? at(columns.mass)
                                              : options_.density * Particles::sphere_volume(radius);
        if (!(radius > 0.0) || !(mass > 0.0)) {
            throw fail(next_ + 1, "radius and mass must be positive");
        }
        const PeriodicBox& box = frame.snapshot.box;
        Vec3 r{at(columns.position[0]), at(columns.position[1]), at(columns.position[2])};
        r = columns.scaled ? box.from_fractional(r) : r - Vec3{lo[0], lo[1], lo[2]};
        if (!(std::isfinite(r.x + r.y + r.z) && position_is_wrappable(r, box.lengths()))) {
            throw fail(next_ + 1, fmt::format("atom {} lies more than 1e15 box lengths outside "
                                              "the box", id));
        }
        Particles& p = frame.snapshot.particles;
        p.add(box.wrap(r), radius, 1.0, static_cast<Species>(type - 1));
        p.inv_mass.back() = 1.0 / mass;
        p.tag.back() = static_cast<Index>(id - 1);
        if (columns.velocity[0] >= 0) {
            p.velocity.back() = {at(columns.velocity[0]), at(columns.velocity[1]),
                                 at(columns.velocity[2])};
        }
    }

    std::string path_;
    DumpReadOptions options_;
    std::string text_;
    std::vector<std::string_view> lines_;
    std::size_t next_ = 0;  // index of the line being read
};

}  // namespace

std::vector<DumpFrame> read_lammps_dump(const std::string& path, const DumpReadOptions& options) {
    return parse_lammps_dump(read_maybe_gzipped(path), path, options);
}

std::vector<DumpFrame> parse_lammps_dump(std::string text, const std::string& origin,
                                         const DumpReadOptions& options) {
    return DumpParser(std::move(text), origin, options).frames();
}

}  // namespace jamdem
