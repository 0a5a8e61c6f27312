#include "jamdem/protocol/adaptive_decompression.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "jamdem/core/error.hpp"
#include "jamdem/protocol/schedule.hpp"

namespace jamdem {

namespace {

const StaticState* state_at(const std::vector<StaticState>& states, std::uint64_t m) {
    for (auto s = states.rbegin(); s != states.rend(); ++s) {
        if (s->index == m) return &*s;
    }
    return nullptr;
}

}  // namespace

void decompress_coarse_interval(Branch& branch, const ProtocolConfig& protocol,
                                StateSampler& sampler, std::vector<StaticState>& states,
                                const std::function<RelaxationResult(double phi)>& jump) {
    sampler.collect(/*wait_all=*/true);  // the state at φ_max comes from a worker
    BranchCursor& cursor = branch.cursor();
    // The interval's decision and its fine walk, each resumable from the cursor: a checkpoint
    // inside a relaxation leaves the cursor in the trial (in_trial) or in the walk (fine_until),
    // and calling this again goes on there.
    if (cursor.fine_until == 0) {
        const auto k = static_cast<std::uint64_t>(
            std::llround(protocol.coarse_delta_phi / protocol.delta_phi));
        const std::uint64_t from = cursor.segment;
        const std::uint64_t to = std::min(from + k, last_grid_index(protocol));
        auto at = [&](std::uint64_t m) { return state_at(states, m); };
        bool walked_fine_above = from >= k;
        for (std::uint64_t m = from + 1 - std::min(from, k); walked_fine_above && m <= from; ++m) {
            walked_fine_above = at(m) != nullptr;
        }
        if (cursor.in_trial == 0 && walked_fine_above &&
            state_changes(protocol, *at(from - k), *at(from),
                          from >= 2 * k ? at(from - 2 * k) : nullptr)) {
            cursor.fine_until = to;
        } else {
            if (cursor.in_trial == 0) branch.begin_trial();
            const RelaxationResult r = jump(grid_phi(protocol, to));
            const StaticState coarse = sampler.measure(branch.sim(), to, r);
            const StaticState* upper = at(from);
            JAMDEM_ASSERT(upper != nullptr);
            if (!state_changes(protocol, *upper, coarse, from >= k ? at(from - k) : nullptr)) {
                branch.keep_trial();
                states.push_back(coarse);
                cursor.segment = to;
                return;
            }
            branch.undo_trial();
            cursor.fine_until = to;
        }
    }
    while (cursor.segment < cursor.fine_until) {
        const std::uint64_t m = cursor.segment + 1;
        const RelaxationResult fine = jump(grid_phi(protocol, m));
        states.push_back(sampler.measure(branch.sim(), m, fine));
        cursor.segment = m;
    }
    cursor.fine_until = 0;
}

}  // namespace jamdem
