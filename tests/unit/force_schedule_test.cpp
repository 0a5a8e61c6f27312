#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include <omp.h>

#include "jamdem/dynamics/force_schedule.hpp"

namespace jamdem {
namespace {

// 20 slabs of 10 particles, 5 classes (m = 2); particle i lists i % 7 pairs (uneven work).
struct TwentySlabs {
    std::vector<Index> starts;
    PairList list;
    TwentySlabs() {
        for (Index s = 0; s <= 20; ++s) starts.push_back(10 * s);
        for (Index i = 0; i < 200; ++i) {
            for (Index k = 0; k < i % 7; ++k) list.neighbors.push_back(i);
            list.offsets.push_back(static_cast<Index>(list.neighbors.size()));
        }
    }
};

TEST(ForceSchedule, SharesAreContiguousAndBalancedByPairs) {
    const TwentySlabs t;
    for (int threads : {1, 2, 3, 4}) {
        ForceSchedule schedule;
        schedule.set(t.starts, 5, t.list, threads);
        int next = 0;
        for (int thread = 0; thread < threads; ++thread) {
            const ForceSchedule::Share share = schedule.share(thread, threads);
            EXPECT_EQ(share.first, next) << threads << " threads";
            next = share.last;
            // Each slab costs about 10 particles + 30 pairs: a share is within a slab of 1/T.
            const Index particles =
                schedule.slab_start(share.last) - schedule.slab_start(share.first);
            EXPECT_NEAR(static_cast<double>(particles), 200.0 / threads, 10.0) << threads;
        }
        EXPECT_EQ(next, 20);
    }
}

TEST(ForceSchedule, ATeamSmallerThanPlannedRunsEverySlabOnItsFirstThread) {
    const TwentySlabs t;
    ForceSchedule schedule;
    schedule.set(t.starts, 5, t.list, 4);
    const ForceSchedule::Share first = schedule.share(0, 2);
    EXPECT_EQ(first.first, 0);
    EXPECT_EQ(first.last, 20);
    const ForceSchedule::Share second = schedule.share(1, 2);
    EXPECT_EQ(second.first, second.last);
}

// Work that takes `factor` times longer on a slow thread, as on a host whose cores run at
// different speeds.
void slab_work(int slab, double factor) {
    volatile double work = 0.0;
    for (int k = 0; k < static_cast<int>(2000 * factor) * (slab % 3 + 1); ++k) work = work + k;
}

int slabs_of(const ForceSchedule& schedule, int thread, int team) {
    const ForceSchedule::Share share = schedule.share(thread, team);
    return share.last - share.first;
}

TEST(ForceSchedule, RunsMoveToTheFasterThread) {
    const TwentySlabs t;
    ForceSchedule schedule;
    schedule.set(t.starts, 5, t.list, 2);
    ASSERT_EQ(slabs_of(schedule, 0, 2), 10);
    for (int pass = 0; pass < 8 * ForceSchedule::kPassesPerBalance; ++pass) {
        schedule.begin_pass();
#pragma omp parallel num_threads(2)
        {
            const int thread = omp_get_thread_num();
            const ForceSchedule::Share share = schedule.share(thread, omp_get_num_threads());
            schedule.run(share, [&](int s) { slab_work(s, thread == 1 ? 3.0 : 1.0); });
        }
    }
    // Thread 1 takes three times longer per slab: balanced, thread 0 would run 15 slabs. Other
    // tests running at once stretch the measured times at random, so only the direction is
    // asserted (a loaded CI run gave 12).
    EXPECT_GT(slabs_of(schedule, 0, 2), 10);
    EXPECT_EQ(slabs_of(schedule, 0, 2) + slabs_of(schedule, 1, 2), 20);
    // A list rebuild keeps what the schedule learnt of the threads' speeds.
    const int learnt = slabs_of(schedule, 0, 2);
    schedule.set(t.starts, 5, t.list, 2);
    EXPECT_EQ(slabs_of(schedule, 0, 2), learnt);
}

// The order that makes threads bit-identical: two slabs within 2m of each other (they may
// write a common force) run one after the other, the lower class first, as on one thread —
// also while the runs move between threads of different speeds.
TEST(ForceSchedule, SlabsThatShareForcesRunInClassOrderOnAnyTeam) {
    const TwentySlabs t;
    for (int threads : {1, 2, 3}) {
        ForceSchedule schedule;
        schedule.set(t.starts, 5, t.list, threads);
        const int first_run = slabs_of(schedule, 0, threads);
        bool moved = false;
        for (int pass = 0; pass < 3 * ForceSchedule::kPassesPerBalance; ++pass) {
            std::atomic<int> clock{0};
            std::vector<int> started(20, -1), finished(20, -1);
            std::vector<std::atomic<int>> runs(20);
            schedule.begin_pass();
#pragma omp parallel num_threads(threads)
            {
                const ForceSchedule::Share share =
                    schedule.share(omp_get_thread_num(), omp_get_num_threads());
                const double factor = 0.2 * (1 + omp_get_thread_num() + pass % 3);
                schedule.run(share, [&](int s) {
                    ++runs[s];
                    started[s] = clock++;
                    slab_work(s, factor);  // uneven slab times shuffle the interleaving
                    finished[s] = clock++;
                });
            }
            moved = moved || slabs_of(schedule, 0, threads) != first_run;
            for (int s = 0; s < 20; ++s) {
                ASSERT_EQ(runs[s].load(), 1) << "slab " << s;
                for (int d = 1; d <= 4; ++d) {
                    const int other = (s + d) % 20;
                    const int before = s % 5 < other % 5 ? s : other;
                    const int after = before == s ? other : s;
                    EXPECT_LT(finished[before], started[after])
                        << threads << " threads, slabs " << before << " and " << after;
                }
            }
        }
        EXPECT_EQ(moved, threads > 1) << threads << " threads";
    }
}

}  // namespace
}  // namespace jamdem
