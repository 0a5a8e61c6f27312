#include "jamdem/protocol/branch_cursor.hpp"

#include <cstring>

#include "jamdem/core/error.hpp"

namespace jamdem {

namespace {

constexpr const char* kProtocol = "branch";
constexpr std::uint64_t kCursorVersion = 3;
// Version 2: the cursor's first 120 bytes, up to its seconds by phase.
constexpr std::size_t kVersion2Size = 120;

// Version 1: the cursor without its seconds by phase.
struct CursorV1 {
    BranchPhase phase;
    std::uint64_t phase_steps;
    LogLengthRamp ramp;
    std::uint64_t segment;
    double wall_seconds;
    std::uint64_t compression_evaluations;
    std::uint64_t relaxation_evaluations;
    std::uint64_t decompression_evaluations;
    std::uint64_t discarded_evaluations;
};
static_assert(sizeof(CursorV1) == 88);

}  // namespace

const char* phase_name(BranchPhase phase) {
    switch (phase) {
        case BranchPhase::compress: return "compress";
        case BranchPhase::relax_max: return "relax at phi_max";
        case BranchPhase::decompress: return "decompress";
        case BranchPhase::done: return "done";
    }
    return "?";
}

void BranchCursor::count(std::uint64_t evaluations) {
    std::uint64_t* counts[] = {&compression_evaluations, &relaxation_evaluations,
                               &decompression_evaluations, nullptr};
    if (std::uint64_t* c = counts[static_cast<int>(phase)]) *c += evaluations;
}

void BranchCursor::add_seconds(double seconds) {
    double* buckets[] = {&compression_seconds, &relaxation_seconds, &decompression_seconds,
                         &decompression_seconds};
    *buckets[static_cast<int>(phase)] += seconds;
}

std::vector<std::pair<std::string, double>> phase_seconds(const BranchCursor& cursor) {
    return {{"random_start", cursor.start_seconds},
            {"compression", cursor.compression_seconds},
            {"relaxation_at_phi_max", cursor.relaxation_seconds},
            {"decompression", cursor.decompression_seconds}};
}

std::vector<std::pair<std::string, std::uint64_t>> force_evaluations(const BranchCursor& cursor) {
    return {{"compression", cursor.compression_evaluations},
            {"relaxation_at_phi_max", cursor.relaxation_evaluations},
            {"decompression", cursor.decompression_evaluations},
            {"discarded", cursor.discarded_evaluations}};
}

void check_cursor(const BranchCursor& cursor, const ProtocolConfig& protocol,
                  std::uint64_t max_steps, const std::string& origin) {
    const bool quasistatic = protocol.kind == ProtocolKind::quasistatic;
    const bool adaptive = quasistatic && protocol.coarse_delta_phi > 0.0;
    const bool decompressing = cursor.phase == BranchPhase::decompress;
    const bool relaxation_here =
        cursor.phase == BranchPhase::relax_max ||
        (quasistatic && (cursor.phase == BranchPhase::compress || decompressing));
    bool valid = static_cast<std::uint32_t>(cursor.phase) <=
                 static_cast<std::uint32_t>(BranchPhase::done);
    valid = valid && cursor.relaxing <= 1 && cursor.in_trial <= 1;
    valid = valid && (cursor.relaxing == 0 ||
                      (relaxation_here && cursor.relaxation.steps <= max_steps));
    valid = valid && (cursor.in_trial == 0 || (adaptive && decompressing && cursor.relaxing != 0));
    valid = valid && (cursor.fine_until == 0 ||
                      (adaptive && decompressing && cursor.in_trial == 0 &&
                       cursor.segment < cursor.fine_until &&
                       cursor.fine_until <= last_grid_index(protocol)));
    if (!valid) throw InputError(origin + ": truncated or corrupt; delete it to start afresh");
}

ProtocolBlock cursor_block(const BranchCursor& cursor) {
    return raw_block(kProtocol, kCursorVersion, cursor);
}

BranchCursor read_cursor_block(const ProtocolBlock& block, const std::string& origin) {
    if (block.name == kProtocol && block.version == 2) {
        check_block(block, kProtocol, 2, kVersion2Size, origin);
        BranchCursor cursor;  // outside a relaxation and an interval: the fields after are 0
        std::memcpy(static_cast<void*>(&cursor), block.bytes.data(), kVersion2Size);
        return cursor;
    }
    if (block.name != kProtocol || block.version != 1) {
        return read_raw_block<BranchCursor>(block, kProtocol, kCursorVersion, origin);
    }
    const auto old = read_raw_block<CursorV1>(block, kProtocol, 1, origin);
    BranchCursor cursor;  // no seconds by phase
    cursor.phase = old.phase;
    cursor.phase_steps = old.phase_steps;
    cursor.ramp = old.ramp;
    cursor.segment = old.segment;
    cursor.wall_seconds = old.wall_seconds;
    cursor.compression_evaluations = old.compression_evaluations;
    cursor.relaxation_evaluations = old.relaxation_evaluations;
    cursor.decompression_evaluations = old.decompression_evaluations;
    cursor.discarded_evaluations = old.discarded_evaluations;
    return cursor;
}

}  // namespace jamdem
