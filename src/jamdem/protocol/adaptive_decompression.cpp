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
    const auto k =
        static_cast<std::uint64_t>(std::llround(protocol.coarse_delta_phi / protocol.delta_phi));
    const std::uint64_t from = branch.cursor().segment;
    const std::uint64_t to = std::min(from + k, last_grid_index(protocol));
    auto at = [&](std::uint64_t m) { return state_at(states, m); };
    auto walk_fine = [&] {
        for (std::uint64_t m = from + 1; m <= to; ++m) {
            const RelaxationResult fine = jump(grid_phi(protocol, m));
            states.push_back(sampler.measure(branch.sim(), m, fine));
        }
        branch.cursor().segment = to;
    };
    bool walked_fine_above = from >= k;
    for (std::uint64_t m = from + 1 - std::min(from, k); walked_fine_above && m <= from; ++m) {
        walked_fine_above = at(m) != nullptr;
    }
    if (walked_fine_above && state_changes(protocol, *at(from - k), *at(from),
                                           from >= 2 * k ? at(from - 2 * k) : nullptr)) {
        walk_fine();
        return;
    }
    Branch::Trial trial = branch.begin_trial();
    const RelaxationResult r = jump(grid_phi(protocol, to));
    const StaticState coarse = sampler.measure(branch.sim(), to, r);
    const StaticState* upper = at(from);
    JAMDEM_ASSERT(upper != nullptr);
    if (state_changes(protocol, *upper, coarse, from >= k ? at(from - k) : nullptr)) {
        branch.undo(std::move(trial));
        walk_fine();
    } else {
        states.push_back(coarse);
        branch.cursor().segment = to;
    }
}

}  // namespace jamdem
