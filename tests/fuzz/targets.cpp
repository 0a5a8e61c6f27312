#include "fuzz/targets.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "jamdem/analysis/state_analysis.hpp"
#include "jamdem/core/error.hpp"
#include "jamdem/io/binary.hpp"
#include "jamdem/io/config.hpp"
#include "jamdem/io/lammps_data.hpp"
#include "jamdem/io/lammps_dump.hpp"
#include "jamdem/io/packing_checks.hpp"
#include "jamdem/protocol/bidisperse.hpp"
#include "jamdem/protocol/run.hpp"
#include "jamdem/protocol/static_state.hpp"
#include "jamdem/protocol/sweep.hpp"

namespace jamdem::fuzz {

namespace {

std::string text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// Reads the bytes as the next values of a packing, 0 when they run out.
class Bytes {
public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    template <class T>
    T next() {
        T value{};
        const std::size_t n = std::min(sizeof(T), size_ - offset_);
        std::memcpy(&value, data_ + offset_, n);
        offset_ += n;
        return value;
    }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t offset_ = 0;
};

}  // namespace

void run_config(const std::uint8_t* data, std::size_t size) {
    try {
        const RunConfig config = parse_config(text(data, size), "fuzz.toml");
        resolve_run(config);
    } catch (const InputError&) {
    }
}

void sweep_config(const std::uint8_t* data, std::size_t size) {
    try {
        const SweepConfig sweep = parse_sweep_config(text(data, size), "fuzz.toml");
        // Every point is resolved once: bounded by the lists' lengths.
        if (sweep.size_ratios.size() * sweep.x_small.size() * sweep.seeds.size() <= 1000) {
            sweep_points(sweep);
        }
    } catch (const InputError&) {
    }
}

void lammps_dump(const std::uint8_t* data, std::size_t size) {
    try {
        parse_lammps_dump(text(data, size), "fuzz.dump");
    } catch (const InputError&) {
    }
}

void lammps_data(const std::uint8_t* data, std::size_t size) {
    try {
        parse_lammps_data(text(data, size), "fuzz.data");
    } catch (const InputError&) {
    }
}

// The checkpoint's field types in its order (protocol/run.cpp, checkpoint_fields): magic,
// config text, the cursor (raw bytes), step count, strain rate, solid volume, box, the particle
// arrays, the time series and the static states. Nothing may be allocated beyond the bytes given.
void checkpoint(const std::uint8_t* data, std::size_t size) {
    struct CursorBytes {
        std::uint32_t phase;
        std::uint64_t counts[2];
        double logs[2];
        std::uint64_t segment;
        double wall;
        std::uint64_t evaluations[4];
    };
    try {
        BinaryReader r(text(data, size), "checkpoint.bin");
        std::uint64_t magic = 0, steps = 0;
        std::string config, timeseries;
        CursorBytes cursor{};
        double strain_rate = 0.0, solid_volume = 0.0;
        PeriodicBox box;
        std::vector<Vec3> position, velocity, force;
        std::vector<double> radius, inv_mass;
        std::vector<Species> species;
        std::vector<Index> tag;
        std::vector<StaticState> states;
        r.field(magic);
        r.field(config);
        r.field(cursor);
        r.field(steps);
        r.field(strain_rate);
        r.field(solid_volume);
        r.field(box);
        r.field(position);
        r.field(velocity);
        r.field(force);
        r.field(radius);
        r.field(inv_mass);
        r.field(species);
        r.field(tag);
        r.field(timeseries);
        r.field(states);
        const std::size_t allocated =
            config.size() + timeseries.size() +
            (position.size() + velocity.size() + force.size()) * sizeof(Vec3) +
            (radius.size() + inv_mass.size()) * sizeof(double) + species.size() +
            tag.size() * sizeof(Index) + states.size() * sizeof(StaticState);
        if (allocated > size) throw std::logic_error("checkpoint reader allocated past its input");
    } catch (const InputError&) {
    }
}

// A packing from raw bytes: up to 48 particles, box sides, positions and radii as any doubles
// the readers accept (huge, tiny, overlapping, coincident; io/packing_checks.hpp), positions
// wrapped as the readers wrap them.
void analysis(const std::uint8_t* data, std::size_t size) {
    Bytes bytes(data, size);
    const std::size_t n = bytes.next<std::uint8_t>() % 49;
    const Vec3 lengths{bytes.next<double>(), bytes.next<double>(), bytes.next<double>()};
    if (!box_is_usable(lengths)) return;  // the readers accept no other box
    Snapshot s{{}, PeriodicBox(lengths)};
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 r{bytes.next<double>(), bytes.next<double>(), bytes.next<double>()};
        const double radius = bytes.next<double>();
        const auto species = static_cast<Species>(bytes.next<std::uint8_t>() % 2);
        if (!(std::isfinite(r.x + r.y + r.z) && position_is_wrappable(r, lengths))) return;
        if (!(std::isfinite(radius) && radius > 0.0)) return;
        s.particles.add(s.box.wrap(r), radius, 2000.0, species);
    }
    try {
        const ContactModel model = make_contact_model(Material{}, {1.0, 1.0});
        branch_state(analyze_state(s, model));
    } catch (const InputError&) {
    }
}

Target target(std::string_view name) {
    if (name == "run_config") return run_config;
    if (name == "sweep_config") return sweep_config;
    if (name == "lammps_dump") return lammps_dump;
    if (name == "lammps_data") return lammps_data;
    if (name == "checkpoint") return checkpoint;
    if (name == "analysis") return analysis;
    return nullptr;
}

}  // namespace jamdem::fuzz
