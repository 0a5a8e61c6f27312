#pragma once
/// A thread's force pass: the pair kernel (dynamics/pair_kernel.hpp) over the visits of a
/// ForceSchedule share, and the team that runs one body per thread with the contact law resolved
/// once outside it.
#include <variant>

#include "jamdem/core/flush_denormals.hpp"
#include "jamdem/core/thread_team.hpp"
#include "jamdem/dynamics/force_schedule.hpp"
#include "jamdem/dynamics/pair_kernel.hpp"

namespace jamdem {

/// One thread's force pass, after the forces of its particles were zeroed: its slabs and their
/// ghosts in the schedule's order (dynamics/force_schedule.hpp), timed as its own work.
template <class Law>
void force_pass(const PairKernel<Law>& kernel, ForceSchedule& schedule,
                const ForceSchedule::Share& share) {
    const ParticleRange own = schedule.particles_of(share);
    const ParticleRange everyone{0, schedule.slab_start(schedule.slab_count())};
    schedule.run(share, [&](const ForceSchedule::Visit& v) {
        if (v.role == SlabRole::ghost) {
            kernel.pairs_into_partners(schedule.ghost_pairs(share, v));
        } else {
            kernel.template particles<PairMode::forces>(
                schedule.slab_start(v.slab), schedule.slab_start(v.slab + 1),
                v.role == SlabRole::border ? own : everyone);
        }
    });
}

/// Runs body(law, thread) on each thread of `team`, the contact law of `model` resolved once
/// outside it, with subnormals flushed (core/flush_denormals.hpp).
template <class Body>
void run_team(ThreadTeam& team, const ContactModel& model, Body&& body) {
    std::visit(
        [&](const auto& law) {
            team.run([&](int thread) {
                const ScopedFlushDenormals flush;
                body(law, thread);
            });
        },
        model.law);
}

}  // namespace jamdem
