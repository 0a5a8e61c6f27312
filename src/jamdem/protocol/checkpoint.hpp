#pragma once
/// checkpoint.bin's bytes: what a run resumes from. The checkpoint knows the simulation's state,
/// the time series and the static states; a protocol's own state (where it is in its schedule,
/// its counters) is an opaque block that the protocol writes and reads itself, tagged with the
/// protocol's name and its own layout version. A new protocol, or a protocol changing its
/// block, changes nothing here.
///
/// A protocol that may have to go back to an earlier state (an adaptive trial) keeps that state
/// beside the simulation's: the checkpoint holds it too.
///
/// Format 4: "JAMDCK4", the run's config (TOML), the block (name, version, bytes), step count,
/// strain rate, solid volume, box, the particle arrays, timeseries.csv's text, the states, then
/// a count (0 or 1) and that many kept states (step count, strain rate, solid volume, box, the
/// particle arrays). Format 3 is format 4 without the kept states. Format 2 (jamdem before the
/// protocol block) held the decompression branch's cursor as its 88 raw bytes in the block's
/// place; it is read as that protocol's block version 1, which has the same bytes. Same machine
/// and build only (io/binary.hpp): for resuming, not archiving.
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/protocol/static_state.hpp"

namespace jamdem {

/// A protocol's state inside a checkpoint, opaque to the checkpoint.
struct ProtocolBlock {
    std::string name;           // the protocol that wrote it
    std::uint64_t version = 0;  // of the protocol's layout of `bytes`
    std::string bytes;
};

struct Checkpoint {
    std::string config;  // TOML of the run's configuration
    ProtocolBlock protocol;
    SimulationState simulation;
    std::string timeseries;  // timeseries.csv as written with it
    std::vector<StaticState> states;
    std::optional<SimulationState> kept;  // the protocol's earlier state, if it keeps one
};

/// A block holding the raw bytes of a trivially copyable `value`, for protocols whose state is a
/// plain struct (a change of the struct is a new `version`).
template <class T>
ProtocolBlock raw_block(std::string name, std::uint64_t version, const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    return {std::move(name), version,
            std::string(reinterpret_cast<const char*>(&value), sizeof(T))};
}

/// Throws InputError naming `origin` unless `block` was written by protocol `name` in layout
/// `version` with `size` bytes: a checkpoint of another protocol or of another layout of it.
void check_block(const ProtocolBlock& block, std::string_view name, std::uint64_t version,
                 std::size_t size, const std::string& origin);

/// The value raw_block() stored, after check_block().
template <class T>
T read_raw_block(const ProtocolBlock& block, std::string_view name, std::uint64_t version,
                 const std::string& origin) {
    static_assert(std::is_trivially_copyable_v<T>);
    check_block(block, name, version, sizeof(T), origin);
    T value;
    std::memcpy(&value, block.bytes.data(), sizeof(T));
    return value;
}

/// Writes a format-4 checkpoint to `path` atomically, streamed field by field (io/text_file.hpp,
/// AtomicFile); returns its size [bytes]. `kept`: the protocol's earlier state, or null.
std::uint64_t write_checkpoint(const std::string& path, const std::string& config,
                               const ProtocolBlock& protocol, const SimulationState& simulation,
                               const std::string& timeseries,
                               const std::vector<StaticState>& states,
                               const SimulationState* kept);

/// Reads format 4, 3 or 2. Throws InputError naming `origin`: not a checkpoint, written by a
/// jamdem of another format (older or newer, with what to do), truncated or corrupt (every
/// length is checked against the bytes left before anything is allocated).
Checkpoint decode_checkpoint(std::string bytes, const std::string& origin);

}  // namespace jamdem
