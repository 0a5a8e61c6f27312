#pragma once
/// ForceSchedule: how the half-list force loop is split over threads without changing a bit.
/// Particles are grouped into slabs of consecutive indices (neighbor/spatial_order.hpp) whose
/// listed pairs reach at most m slabs away, so two slabs write a common force only if they lie
/// within 2m of each other. The sum order is fixed by the slabs alone: class by class (slab s is
/// in class s mod (2m + 1)), slab by slab, particle by particle. Each thread owns a contiguous
/// run of slabs, balanced by pair count, and takes its slabs in that order; before a slab it
/// waits only for the slabs of lower class within 2m that other threads own (a per-slab flag,
/// no barrier). Every force then receives its terms in the same order whatever the number of
/// threads, so results are bit-identical, and threads wait for each other only at the two ends
/// of their runs.
#include <atomic>
#include <cstdint>
#include <vector>

#include "jamdem/neighbor/pair_list.hpp"

namespace jamdem {

class ForceSchedule {
public:
    /// The slabs of a spatial order (first index of each, then N; classes = 2m + 1, the slab
    /// count a multiple of it) and the list whose pairs the threads share out.
    void set(std::vector<Index> slab_starts, int classes, const PairList& list, int threads);

    /// Slabs owned by `thread` of a team of `team`: [first, last). A team smaller than the
    /// schedule's (OpenMP may grant fewer threads, e.g. inside another parallel region) gives
    /// every slab to its thread 0, which then runs them alone, in the same order.
    struct Share {
        int first = 0;
        int last = 0;
    };
    Share share(int thread, int team) const;
    /// First particle of a slab (slab_count() gives N): a share's particles are
    /// [slab_start(first), slab_start(last)).
    Index slab_start(int slab) const { return slab_starts_[static_cast<std::size_t>(slab)]; }

    /// Starts a pass (one force evaluation): call once, outside the team, before it runs.
    void begin_pass() { ++pass_; }
    /// Runs slab(s) for the slabs of `share` in the schedule's order, each after the slabs it
    /// must follow; marks each done. Called by every thread of the team.
    template <class SlabFn>
    void run(const Share& share, SlabFn&& slab) const {
        const int slabs = slab_count();
        for (int c = 0; c < classes_; ++c) {
            for (int s = share.first + (c - share.first % classes_ + classes_) % classes_;
                 s < share.last; s += classes_) {
                for (int d = 1; d <= 2 * reach_; ++d) {
                    for (int other : {(s + d) % slabs, (s - d + slabs) % slabs}) {
                        if (other % classes_ < c && !owns(share, other)) wait(other);
                    }
                }
                slab(s);
                done_[static_cast<std::size_t>(s)].pass.store(pass_, std::memory_order_release);
            }
        }
    }
    /// Waits until every force of the share's particles is complete: the slabs within m of
    /// the share that other threads own are done.
    void wait_for_borders(const Share& share) const;

    int threads() const { return threads_; }
    int slab_count() const { return static_cast<int>(slab_starts_.size()) - 1; }

private:
    // One per slab, alone in its cache line: the threads poll the flags at their borders.
    struct alignas(64) Flag {
        std::atomic<std::uint64_t> pass{0};
        Flag() = default;
        // A copied schedule starts without finished passes.
        Flag(const Flag&) : pass(0) {}
        Flag& operator=(const Flag&) {
            pass.store(0);
            return *this;
        }
    };
    static bool owns(const Share& share, int slab) {
        return slab >= share.first && slab < share.last;
    }
    void wait(int slab) const;

    std::vector<Index> slab_starts_{0, 0};
    int classes_ = 1;
    int reach_ = 0;  // m
    int threads_ = 1;
    std::vector<int> first_slab_{0, 0};  // per thread, then the slab count
    mutable std::vector<Flag> done_;  // synchronisation state of the current pass
    std::uint64_t pass_ = 0;
};

}  // namespace jamdem
