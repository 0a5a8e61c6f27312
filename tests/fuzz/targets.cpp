#include "fuzz/targets.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "jamdem/analysis/state_analysis.hpp"
#include "jamdem/core/error.hpp"
#include "jamdem/io/config.hpp"
#include "jamdem/io/lammps_data.hpp"
#include "jamdem/io/lammps_dump.hpp"
#include "jamdem/io/packing_checks.hpp"
#include "jamdem/protocol/bidisperse.hpp"
#include "jamdem/protocol/checkpoint.hpp"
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

// The checkpoint reader (protocol/checkpoint.cpp, formats 3 and 2) on any bytes: it throws
// InputError or returns what it read, and allocates nothing beyond the bytes given.
void checkpoint(const std::uint8_t* data, std::size_t size) {
    try {
        const Checkpoint c = decode_checkpoint(text(data, size), "checkpoint.bin");
        const Particles& p = c.simulation.particles;
        const std::size_t allocated =
            c.config.size() + c.protocol.name.size() + c.protocol.bytes.size() +
            c.timeseries.size() +
            (p.position.size() + p.velocity.size() + p.force.size()) * sizeof(Vec3) +
            (p.radius.size() + p.inv_mass.size()) * sizeof(double) + p.species.size() +
            p.tag.size() * sizeof(Index) + c.states.size() * sizeof(StaticState);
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
