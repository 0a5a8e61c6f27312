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
/// of their runs. Since the runs do not change a bit, they follow the threads' measured speed:
/// on a shared host one core may run at two thirds of the other's pace for seconds at a time.
#include <atomic>
#include <chrono>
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
        int thread = -1;  // whose speed run() measures; −1 in a smaller team
    };
    Share share(int thread, int team) const;
    /// First particle of a slab (slab_count() gives N).
    Index slab_start(int slab) const { return slab_starts_[static_cast<std::size_t>(slab)]; }
    /// The particles of a share: [first, end).
    struct ParticleRange {
        Index first = 0;
        Index end = 0;
    };
    ParticleRange particles_of(const Share& share) const {
        return {slab_start(share.first), slab_start(share.last)};
    }

    /// Starts a pass (one force evaluation): call once, outside the team, before it runs.
    /// Every kPassesPerBalance passes the runs are moved to the threads' measured speed.
    void begin_pass();
    /// Runs work() as part of the thread's own work: its duration counts towards the balance.
    template <class Work>
    void timed(const Share& share, Work&& work) const {
        const Clock::time_point start = Clock::now();
        work();
        add_work(share, Clock::now() - start);
    }
    /// Runs slab(s) for the slabs of `share` in the schedule's order, each after the slabs it
    /// must follow; marks each done. Called by every thread of the team. Timed as the thread's
    /// own work, waits excluded.
    template <class SlabFn>
    void run(const Share& share, SlabFn&& slab) const {
        const Clock::time_point start = Clock::now();
        Clock::duration waited{};
        const int slabs = slab_count();
        for (int c = 0; c < classes_; ++c) {
            for (int s = share.first + (c - share.first % classes_ + classes_) % classes_;
                 s < share.last; s += classes_) {
                for (int d = 1; d <= 2 * reach_; ++d) {
                    for (int other : {(s + d) % slabs, (s - d + slabs) % slabs}) {
                        if (other % classes_ < c && !owns(share, other)) waited += wait(other);
                    }
                }
                slab(s);
                done_[static_cast<std::size_t>(s)].pass.store(pass_, std::memory_order_release);
            }
        }
        add_work(share, Clock::now() - start - waited);
    }
    /// Waits until every force of the share's particles is complete: the slabs within m of
    /// the share that other threads own are done.
    void wait_for_borders(const Share& share) const;

    int threads() const { return threads_; }
    int slab_count() const { return static_cast<int>(slab_starts_.size()) - 1; }

    using Clock = std::chrono::steady_clock;
    /// Passes between two moves of the runs: long enough to average over the host's
    /// scheduling noise (~15 ms of steps at N = 6000), short next to its speed changes.
    static constexpr int kPassesPerBalance = 128;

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
    void add_work(const Share& share, Clock::duration work) const {
        if (share.thread >= 0) busy_[static_cast<std::size_t>(share.thread)].time += work;
    }
    // Returns the time spent waiting.
    Clock::duration wait(int slab) const;
    // Work of the slabs before `slab`: their particles plus their listed pairs.
    double cost_before(int slab) const { return cost_before_[static_cast<std::size_t>(slab)]; }
    // Runs of contiguous slabs with costs in the proportions of weight_.
    void assign_runs();
    // Per thread, alone in its cache line: its own work since the last balance.
    struct alignas(64) Busy {
        Clock::duration time{};
    };

    std::vector<Index> slab_starts_{0, 0};
    int classes_ = 1;
    int reach_ = 0;  // m
    int threads_ = 1;
    std::vector<double> cost_before_{0.0, 0.0};
    std::vector<double> weight_{1.0};  // per thread: its part of the work, by its speed
    std::vector<int> first_slab_{0, 0};  // per thread, then the slab count
    mutable std::vector<Flag> done_;  // synchronisation state of the current pass
    mutable std::vector<Busy> busy_{1};
    std::uint64_t pass_ = 0;
    int passes_since_balance_ = 0;
};

}  // namespace jamdem
