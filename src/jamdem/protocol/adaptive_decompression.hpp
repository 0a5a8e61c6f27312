#pragma once
/// Adaptive quasistatic decompression (protocol.coarse_delta_phi > 0): the grid φ_max − m Δφ
/// is walked in coarse intervals of k = coarse_delta_phi / delta_phi grid steps, so that the
/// branch spends its relaxations where its state changes. An interval is tried as one coarse
/// jump from its upper state; where the state changed over it (schedule.hpp's state_changes),
/// the trial is undone (its evaluations count as discarded) and the interval walked at
/// delta_phi, so that states.csv holds the path actually taken. Where the interval above was
/// walked fine and changed over its whole width, the branch is inside a change and the interval
/// is walked fine at once. Decided from the states alone, so a resumed run decides the same; a
/// checkpoint inside the interval (in its trial or its fine walk, branch_cursor.hpp) resumes
/// there.
#include <cstdint>
#include <functional>
#include <vector>

#include "jamdem/config/run_config.hpp"
#include "jamdem/protocol/branch.hpp"
#include "jamdem/protocol/relaxation.hpp"
#include "jamdem/protocol/state_sampler.hpp"
#include "jamdem/protocol/static_state.hpp"

namespace jamdem {

/// Walks the next coarse interval below state cursor().segment of `branch` (≤ the last grid
/// index), appending its states to `states` and moving cursor().segment to its end. `jump`
/// moves the branch to a φ and relaxes it (Branch::jump_to with the run's hooks).
void decompress_coarse_interval(Branch& branch, const ProtocolConfig& protocol,
                                StateSampler& sampler, std::vector<StaticState>& states,
                                const std::function<RelaxationResult(double phi)>& jump);

}  // namespace jamdem
