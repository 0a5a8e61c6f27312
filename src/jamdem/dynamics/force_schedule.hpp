#pragma once
/// ForceSchedule: how the half-list force loop is split over threads without changing a bit.
/// Particles are grouped into slabs of consecutive indices (neighbor/spatial_order.hpp) whose
/// listed pairs reach at most m slabs away. The sum order is fixed by the slabs alone: class by
/// class (slab s is in class s mod (2m + 1)), slab by slab, particle by particle; a particle
/// receives terms from slabs within m only, so from at most one slab per class.
/// Each thread owns a contiguous run of slabs, balanced by its measured speed, and writes the
/// forces of its own particles only (LAMMPS's "newton off" at processor borders): in class
/// order it takes its own slabs and, as ghosts, the other threads' slabs within m of its run,
/// of which it evaluates only the pairs into its own particles (found again whenever the list
/// or the runs change, list_changed). A pair across a thread border
/// is evaluated on both sides, identically; every force receives its terms in the one-thread
/// order whatever the number of threads, so results are bit-identical, and no force cache line
/// ever changes core. The pass needs no waits; the team's end, before the next step's kick,
/// keeps the velocities and positions that other threads read from changing under them.
/// Since the runs do not change a bit, they follow the threads' measured speed: on a shared
/// host one core may run at two thirds of the other's pace for seconds at a time.
#include <chrono>
#include <cstdint>
#include <span>
#include <vector>

#include "jamdem/neighbor/pair_list.hpp"

namespace jamdem {

/// How a thread takes a slab in its force pass.
enum class SlabRole : std::uint8_t {
    own,     // its own slab, every partner slab its own too: forces on both ends of each pair
    border,  // its own slab, partner slabs of other threads: forces on its own particles only
    ghost,   // another thread's slab within m of its run: only the pairs into its particles
};

class ForceSchedule {
public:
    /// The slabs of a spatial order (first index of each, then N; classes = 2m + 1, the slab
    /// count a multiple of it) and the list whose pairs the threads share out.
    void set(std::vector<Index> slab_starts, int classes, const PairList& list, int threads);

    /// Slabs owned by `thread`: [first, last).
    struct Share {
        int first = 0;
        int last = 0;
        int thread = 0;  // whose speed run() measures
    };
    Share share(int thread) const;
    /// First particle of a slab (slab_count() gives N).
    Index slab_start(int slab) const { return slab_starts_[static_cast<std::size_t>(slab)]; }
    /// The particles of a share.
    ParticleRange particles_of(const Share& share) const {
        return {slab_start(share.first), slab_start(share.last)};
    }

    /// Starts a pass (one force evaluation) over `list`: call once, outside the team, before
    /// it runs. Every kPassesPerBalance passes the runs are moved to the threads' measured speed.
    void begin_pass(const PairList& list);
    /// Runs work() as part of the thread's own work: its duration counts towards the balance.
    template <class Work>
    void timed(const Share& share, Work&& work) {
        const Clock::time_point start = Clock::now();
        work();
        add_work(share, Clock::now() - start);
    }
    /// A thread's force pass: slab(visit) for its own slabs and their ghosts, in the
    /// schedule's order, timed as its own work.
    template <class SlabFn>
    void run(const Share& share, SlabFn&& slab) {
        timed(share, [&] {
            for (const Visit& v : plan_of(share)) slab(v);
        });
    }

    /// A slab as a thread's pass takes it.
    struct Visit {
        int slab = 0;
        SlabRole role = SlabRole::own;
        // A ghost's pairs into the thread's particles: [first_pair, end_pair) of its list.
        std::size_t first_pair = 0;
        std::size_t end_pair = 0;
    };
    /// The pairs of a ghost visit of a share's plan into the share's own particles.
    std::span<const ListedPair> ghost_pairs(const Share& share, const Visit& ghost) const {
        return std::span(cross_pairs_[static_cast<std::size_t>(share.thread)])
            .subspan(ghost.first_pair, ghost.end_pair - ghost.first_pair);
    }
    /// Finds the ghosts' pairs in `list` again: call after it changed.
    void list_changed(const PairList& list);
    /// The other threads' particles that a share's pass reads, in index order.
    const std::vector<Index>& reads_of(const Share& share) const {
        return reads_[static_cast<std::size_t>(share.thread)];
    }
    /// Changes whenever the plans or their pairs do (a new list, or runs moved).
    std::uint64_t version() const { return version_; }
    /// The visits of a share's pass, in order.
    const std::vector<Visit>& plan_of(const Share& share) const {
        return plans_[static_cast<std::size_t>(share.thread)];
    }

    int threads() const { return threads_; }
    int slab_count() const { return static_cast<int>(slab_starts_.size()) - 1; }

    using Clock = std::chrono::steady_clock;
    /// Passes between two moves of the runs: long enough to average over the host's
    /// scheduling noise, short next to the minutes over which a shared host's cores change
    /// speed.
    static constexpr int kPassesPerBalance = 128;

private:
    void add_work(const Share& share, Clock::duration work) {
        busy_[static_cast<std::size_t>(share.thread)].time += work;
    }
    // Work of the slabs before `slab`: their particles plus their listed pairs.
    double cost_before(int slab) const { return cost_before_[static_cast<std::size_t>(slab)]; }
    // First slab of each thread's run (then the slab count): contiguous slabs with costs in
    // the proportions of weight_.
    std::vector<int> balanced_runs() const;
    // Those runs and their plans.
    void assign_runs(const PairList& list);
    // The visits, in class order, of a thread that owns the slabs [first, last).
    std::vector<Visit> plan(int first, int last) const;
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
    std::vector<std::vector<Visit>> plans_{{}};  // per thread
    std::vector<std::vector<ListedPair>> cross_pairs_{{}};  // per thread, for its ghost visits
    std::vector<std::vector<Index>> reads_{{}};  // per thread: reads_of()
    std::uint64_t version_ = 0;
    std::vector<Busy> busy_{1};
    int passes_since_balance_ = 0;
};

}  // namespace jamdem
