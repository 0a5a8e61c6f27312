#include "jamdem/protocol/branch_cursor.hpp"

namespace jamdem {

namespace {

constexpr const char* kProtocol = "branch";
constexpr std::uint64_t kCursorVersion = 1;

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

std::vector<std::pair<std::string, std::uint64_t>> force_evaluations(const BranchCursor& cursor) {
    return {{"compression", cursor.compression_evaluations},
            {"relaxation_at_phi_max", cursor.relaxation_evaluations},
            {"decompression", cursor.decompression_evaluations},
            {"discarded", cursor.discarded_evaluations}};
}

ProtocolBlock cursor_block(const BranchCursor& cursor) {
    return raw_block(kProtocol, kCursorVersion, cursor);
}

BranchCursor read_cursor_block(const ProtocolBlock& block, const std::string& origin) {
    return read_raw_block<BranchCursor>(block, kProtocol, kCursorVersion, origin);
}

}  // namespace jamdem
