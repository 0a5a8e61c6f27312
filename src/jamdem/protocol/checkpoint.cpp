#include "jamdem/protocol/checkpoint.hpp"

#include <fmt/format.h>

#include <array>

#include "jamdem/core/error.hpp"
#include "jamdem/io/binary.hpp"

namespace jamdem {

namespace {

// "JAMDCK" and the format's digit.
constexpr std::uint64_t kMark = 0x4b43444d414a;  // "JAMDCK"
constexpr std::uint64_t magic_of(std::uint64_t format) { return kMark | (('0' + format) << 48); }
constexpr std::uint64_t kFormat = 4;
constexpr std::uint64_t kOldestFormat = 2;
// What format 2 held in the block's place: the branch protocol's cursor, as raw bytes.
constexpr const char* kFormat2Protocol = "branch";
constexpr std::uint64_t kFormat2BlockVersion = 1;
constexpr std::size_t kFormat2BlockSize = 88;

// A simulation's state, listed once for writing (BinaryWriter, const data) and reading
// (BinaryReader).
template <class Io, class State>
void state_fields(Io& io, State& st) {
    io.field(st.step_count);
    io.field(st.strain_rate);
    io.field(st.solid_volume);
    io.field(st.box);
    io.field(st.particles.position);
    io.field(st.particles.velocity);
    io.field(st.particles.force);
    io.field(st.particles.radius);
    io.field(st.particles.inv_mass);
    io.field(st.particles.species);
    io.field(st.particles.tag);
}

}  // namespace

void check_block(const ProtocolBlock& block, std::string_view name, std::uint64_t version,
                 std::size_t size, const std::string& origin) {
    if (block.name != name || block.version != version) {
        throw InputError(fmt::format(
            "{}: holds the state of protocol {} (version {}), this run needs {} (version {}); "
            "use another directory, or delete the file to start the run afresh",
            origin, block.name, block.version, name, version));
    }
    if (block.bytes.size() != size) {
        throw InputError(origin + ": truncated or corrupt; delete it to start the run afresh");
    }
}

std::uint64_t write_checkpoint(const std::string& path, const std::string& config,
                               const ProtocolBlock& protocol, const SimulationState& simulation,
                               const std::string& timeseries,
                               const std::vector<StaticState>& states,
                               const SimulationState* kept) {
    AtomicFile file(path);
    BinaryWriter w(file);
    w.field(magic_of(kFormat));
    w.field(config);
    w.field(protocol.name);
    w.field(protocol.version);
    w.field(protocol.bytes);
    state_fields(w, simulation);
    w.field(timeseries);
    w.field(states);
    w.field(std::uint64_t{kept != nullptr});
    if (kept) state_fields(w, *kept);
    const std::uint64_t bytes = file.size();
    file.commit();
    return bytes;
}

Checkpoint decode_checkpoint(std::string bytes, const std::string& origin) {
    BinaryReader r(std::move(bytes), origin);
    std::uint64_t magic = 0;
    r.field(magic);
    if ((magic & 0xffffffffffff) != kMark) {
        throw InputError(origin + ": not a jamdem checkpoint");
    }
    const int format = static_cast<int>((magic >> 48) & 0xff) - '0';
    if (format < static_cast<int>(kOldestFormat) || format > static_cast<int>(kFormat) ||
        magic != magic_of(static_cast<std::uint64_t>(format))) {
        throw InputError(fmt::format(
            "{}: written by {} jamdem (checkpoint format {}; this jamdem reads formats {} to "
            "{}); finish the run with the jamdem that wrote it, or delete the file to start the "
            "run afresh",
            origin, format < static_cast<int>(kOldestFormat) ? "an older" : "a newer", format,
            kOldestFormat, kFormat));
    }
    Checkpoint c;
    r.field(c.config);
    if (format >= 3) {
        r.field(c.protocol.name);
        r.field(c.protocol.version);
        r.field(c.protocol.bytes);
    } else {
        std::array<char, kFormat2BlockSize> cursor{};
        r.field(cursor);
        c.protocol = {kFormat2Protocol, kFormat2BlockVersion,
                      std::string(cursor.data(), cursor.size())};
    }
    state_fields(r, c.simulation);
    r.field(c.timeseries);
    r.field(c.states);
    std::uint64_t kept = 0;
    if (format >= 4) r.field(kept);
    if (kept > 1) throw InputError(origin + ": truncated or corrupt; delete it to start afresh");
    if (kept == 1) state_fields(r, c.kept.emplace());
    if (!r.at_end()) throw InputError(origin + ": trailing data; delete it to start afresh");
    return c;
}

}  // namespace jamdem
