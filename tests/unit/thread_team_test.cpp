#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "jamdem/core/thread_team.hpp"

namespace jamdem {
namespace {

TEST(ThreadTeam, EveryThreadRunsTheBodyOnceWithItsIndexTheCallerAsThreadZero) {
    for (int size : {1, 2, 3, 4}) {
        ThreadTeam team(size);
        ASSERT_EQ(team.size(), size);
        for (int run = 0; run < 50; ++run) {
            std::vector<int> runs(static_cast<std::size_t>(size), 0);
            std::vector<std::thread::id> ids(static_cast<std::size_t>(size));
            team.run([&](int thread) {
                ++runs[static_cast<std::size_t>(thread)];
                ids[static_cast<std::size_t>(thread)] = std::this_thread::get_id();
            });
            for (int t = 0; t < size; ++t) ASSERT_EQ(runs[static_cast<std::size_t>(t)], 1);
            ASSERT_EQ(ids[0], std::this_thread::get_id());
            for (int t = 1; t < size; ++t) ASSERT_NE(ids[static_cast<std::size_t>(t)], ids[0]);
        }
    }
}

// Each thread writes its slot, and after the barrier reads every other's: it must see this
// round's values, never the last round's (the second barrier keeps the next round's writes
// from overtaking a slow reader).
int stale_reads(ThreadTeam& team, int rounds) {
    const int size = team.size();
    std::vector<int> slot(static_cast<std::size_t>(size), -1);
    std::atomic<int> stale{0};
    for (int round = 0; round < rounds; ++round) {
        team.run([&](int thread) {
            slot[static_cast<std::size_t>(thread)] = round * size + thread;
            team.barrier();
            for (int t = 0; t < size; ++t) {
                if (slot[static_cast<std::size_t>(t)] != round * size + t) ++stale;
            }
            team.barrier();
        });
    }
    return stale.load();
}

TEST(ThreadTeam, ABarrierShowsEachThreadWhatEveryOtherWroteBeforeIt) {
    for (int size : {2, 3}) {
        ThreadTeam team(size);
        EXPECT_EQ(stale_reads(team, 2000), 0) << size << " threads";
    }
}

// A wait spins, then yields, then sleeps: threads left waiting for milliseconds, at the start
// of a run or at a barrier, must wake up for it.
TEST(ThreadTeam, ThreadsWakeFromSleepForTheNextRunAndAtABarrier) {
    ThreadTeam team(3);
    std::vector<int> seen(3, 0);
    for (int round = 1; round <= 3; ++round) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));  // workers asleep
        int written = 0;
        team.run([&](int thread) {
            if (thread == 0) {
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
                written = round;
            }
            team.barrier();
            seen[static_cast<std::size_t>(thread)] = written;
        });
        for (int t = 0; t < 3; ++t) EXPECT_EQ(seen[static_cast<std::size_t>(t)], round);
    }
}

// Three teams of two at once on this machine's cores (two on the CI host), so that threads are
// descheduled while others wait for them: every team finishes, and each still sees every write.
TEST(ThreadTeam, TeamsOnMoreThreadsThanCoresAllFinish) {
    std::vector<int> stale(3, -1);
    std::vector<std::thread> callers;
    for (int c = 0; c < 3; ++c) {
        callers.emplace_back([&stale, c] {
            ThreadTeam team(2);
            stale[static_cast<std::size_t>(c)] = stale_reads(team, 3000);
        });
    }
    for (std::thread& t : callers) t.join();
    for (int c = 0; c < 3; ++c) EXPECT_EQ(stale[static_cast<std::size_t>(c)], 0) << "team " << c;
}

TEST(ThreadTeam, AMovedTeamRunsAndAReplacedTeamStops) {
    ThreadTeam first(2);
    ThreadTeam second = std::move(first);
    EXPECT_EQ(second.size(), 2);
    EXPECT_EQ(stale_reads(second, 100), 0);
    second = ThreadTeam(3);  // joins the two-thread team's worker
    EXPECT_EQ(second.size(), 3);
    EXPECT_EQ(stale_reads(second, 100), 0);
}

}  // namespace
}  // namespace jamdem
