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

// The order that makes threads bit-identical: two slabs within 2m of each other (they may
// write a common force) run one after the other, the lower class first, as on one thread.
TEST(ForceSchedule, SlabsThatShareForcesRunInClassOrderOnAnyTeam) {
    const TwentySlabs t;
    for (int threads : {1, 2, 3}) {
        ForceSchedule schedule;
        schedule.set(t.starts, 5, t.list, threads);
        for (int pass = 0; pass < 20; ++pass) {
            std::atomic<int> clock{0};
            std::vector<int> started(20, -1), finished(20, -1);
            std::vector<std::atomic<int>> runs(20);
            schedule.begin_pass();
#pragma omp parallel num_threads(threads)
            {
                const ForceSchedule::Share share =
                    schedule.share(omp_get_thread_num(), omp_get_num_threads());
                schedule.run(share, [&](int s) {
                    ++runs[s];
                    started[s] = clock++;
                    volatile double work = 0.0;  // uneven slab times shuffle the interleaving
                    for (int k = 0; k < 1000 * (s % 3 + (pass + s) % 4); ++k) work = work + k;
                    finished[s] = clock++;
                });
            }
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
    }
}

}  // namespace
}  // namespace jamdem
