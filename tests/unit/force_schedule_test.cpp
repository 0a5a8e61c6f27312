#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "jamdem/core/thread_team.hpp"
#include "jamdem/dynamics/force_schedule.hpp"
#include "jamdem/dynamics/thread_views.hpp"

namespace jamdem {
namespace {

// 20 slabs of 10 particles, 5 classes (m = 2); particle i lists i % 7 pairs (uneven work),
// with particles 1, 4, … 19 further on (cyclically), so at most m slabs away.
struct TwentySlabs {
    std::vector<Index> starts;
    PairList list;
    TwentySlabs() {
        for (Index s = 0; s <= 20; ++s) starts.push_back(10 * s);
        for (Index i = 0; i < 200; ++i) {
            for (Index k = 0; k < i % 7; ++k) list.neighbors.push_back((i + 1 + 3 * k) % 200);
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
            const ForceSchedule::Share share = schedule.share(thread);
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

// Work that takes `factor` times longer on a slow thread, as on a host whose cores run at
// different speeds.
void slab_work(int slab, double factor) {
    volatile double work = 0.0;
    for (int k = 0; k < static_cast<int>(2000 * factor) * (slab % 3 + 1); ++k) work = work + k;
}

int slabs_of(const ForceSchedule& schedule, int thread) {
    const ForceSchedule::Share share = schedule.share(thread);
    return share.last - share.first;
}

TEST(ForceSchedule, RunsMoveToTheFasterThread) {
    const TwentySlabs t;
    ForceSchedule schedule;
    schedule.set(t.starts, 5, t.list, 2);
    ASSERT_EQ(slabs_of(schedule, 0), 10);
    ThreadTeam team(2);
    for (int pass = 0; pass < 8 * ForceSchedule::kPassesPerBalance; ++pass) {
        schedule.begin_pass(t.list);
        team.run([&](int thread) {
            schedule.run(schedule.share(thread), [&](const ForceSchedule::Visit& v) {
                if (v.role != SlabRole::ghost) slab_work(v.slab, thread == 1 ? 3.0 : 1.0);
            });
        });
    }
    // Thread 1 takes three times longer per slab: balanced, thread 0 would run 15 slabs. Other
    // tests running at once stretch the measured times at random, so only the direction is
    // asserted (a loaded CI run gave 12).
    EXPECT_GT(slabs_of(schedule, 0), 10);
    EXPECT_EQ(slabs_of(schedule, 0) + slabs_of(schedule, 1), 20);
    // A list rebuild keeps what the schedule learnt of the threads' speeds.
    const int learnt = slabs_of(schedule, 0);
    schedule.set(t.starts, 5, t.list, 2);
    EXPECT_EQ(slabs_of(schedule, 0), learnt);
}

// Cyclic distance between two of 20 slabs.
int slab_distance(int a, int b) {
    const int d = a > b ? a - b : b - a;
    return d < 20 - d ? d : 20 - d;
}

// What makes threads bit-identical without sharing a force: each thread takes its own slabs,
// and as ghosts exactly the other slabs within m, class by class as on one thread; its own
// slabs next to another thread's are borders (their pairs write its own forces only). Checked
// on teams of 1–3 while the runs move between threads of different speeds.
TEST(ForceSchedule, EachThreadTakesItsSlabsAndTheGhostsWithinReachInClassOrder) {
    const TwentySlabs t;
    const int m = 2;
    for (int threads : {1, 2, 3}) {
        ForceSchedule schedule;
        schedule.set(t.starts, 2 * m + 1, t.list, threads);
        const int first_run = slabs_of(schedule, 0);
        bool moved = false;
        ThreadTeam team(threads);
        for (int pass = 0; pass < 3 * ForceSchedule::kPassesPerBalance; ++pass) {
            std::vector<std::vector<ForceSchedule::Visit>> visits(threads);
            std::vector<ForceSchedule::Share> shares(threads);
            schedule.begin_pass(t.list);
            team.run([&](int thread) {
                const ForceSchedule::Share share = schedule.share(thread);
                shares[thread] = share;
                const double factor = 0.2 * (1 + thread + pass % 3);
                schedule.run(share, [&](const ForceSchedule::Visit& v) {
                    visits[thread].push_back(v);
                    if (v.role != SlabRole::ghost) slab_work(v.slab, factor);
                });
            });
            moved = moved || slabs_of(schedule, 0) != first_run;
            std::vector<int> owners(20, 0);
            for (int thread = 0; thread < threads; ++thread) {
                const ForceSchedule::Share& share = shares[thread];
                auto owned = [&](int s) { return s >= share.first && s < share.last; };
                std::vector<int> seen(20, 0);
                int last_class = 0;
                for (const ForceSchedule::Visit& v : visits[thread]) {
                    ++seen[v.slab];
                    EXPECT_GE(v.slab % 5, last_class) << threads << " threads";
                    last_class = v.slab % 5;
                }
                for (int s = 0; s < 20; ++s) {
                    bool foreign_near = false, own_near = false;
                    for (int other = 0; other < 20; ++other) {
                        if (other == s || slab_distance(s, other) > m) continue;
                        (owned(other) ? own_near : foreign_near) = true;
                    }
                    const bool taken = owned(s) || own_near;
                    ASSERT_EQ(seen[s], taken ? 1 : 0) << threads << " threads, slab " << s;
                    if (!taken) continue;
                    const auto v = std::find_if(visits[thread].begin(), visits[thread].end(),
                                                [&](const auto& x) { return x.slab == s; });
                    const SlabRole expected = !owned(s)     ? SlabRole::ghost
                                              : foreign_near ? SlabRole::border
                                                             : SlabRole::own;
                    EXPECT_EQ(v->role, expected) << threads << " threads, slab " << s;
                    owners[s] += owned(s) ? 1 : 0;
                }
            }
            for (int s = 0; s < 20; ++s) ASSERT_EQ(owners[s], 1) << "slab " << s;
        }
        EXPECT_EQ(moved, threads > 1) << threads << " threads";
    }
}

// A thread evaluates every listed pair into its particles from another thread's particle, once,
// as a ghost pair of that particle's slab — also after the runs moved.
TEST(ForceSchedule, EveryPairIntoAThreadFromAnotherIsOneOfItsGhostPairs) {
    const TwentySlabs t;
    for (int threads : {2, 3}) {
        ForceSchedule schedule;
        schedule.set(t.starts, 5, t.list, threads);
        const int first_run = slabs_of(schedule, 0);
        bool moved = false;
        ThreadTeam team(threads);
        // Thread 1's slabs take four times longer: more than this VM's cores differ in speed
        // (up to 1.8×), so that the runs move whichever core each thread is on.
        for (int pass = 0; pass < 3 * ForceSchedule::kPassesPerBalance; ++pass) {
            schedule.begin_pass(t.list);
            team.run([&](int thread) {
                schedule.run(schedule.share(thread), [&](const ForceSchedule::Visit& v) {
                    if (v.role != SlabRole::ghost) slab_work(v.slab, thread == 1 ? 4.0 : 1.0);
                });
            });
            moved = moved || slabs_of(schedule, 0) != first_run;
        }
        EXPECT_TRUE(moved) << threads << " threads";
        for (int thread = 0; thread < threads; ++thread) {
            const ForceSchedule::Share share = schedule.share(thread);
            const ParticleRange own = schedule.particles_of(share);
            std::vector<std::pair<Index, Index>> expected;  // (i, k), sorted
            for (Index i = 0; i < 200; ++i) {
                if (own.contains(i)) continue;
                for (Index k = t.list.offsets[i]; k < t.list.offsets[i + 1]; ++k) {
                    if (own.contains(t.list.neighbors[k])) expected.emplace_back(i, k);
                }
            }
            std::vector<std::pair<Index, Index>> found;
            for (const ForceSchedule::Visit& v : schedule.plan_of(share)) {
                if (v.role != SlabRole::ghost) {
                    EXPECT_EQ(v.first_pair, v.end_pair);
                    continue;
                }
                for (const ListedPair& pair : schedule.ghost_pairs(share, v)) {
                    EXPECT_GE(pair.i, schedule.slab_start(v.slab));
                    EXPECT_LT(pair.i, schedule.slab_start(v.slab + 1));
                    found.emplace_back(pair.i, pair.k);
                }
            }
            std::sort(found.begin(), found.end());
            EXPECT_FALSE(expected.empty());
            EXPECT_EQ(found, expected) << threads << " threads, thread " << thread;
            // What the pass reads of other threads' particles: the partners of its own
            // particles and the particles listing one of its own.
            std::vector<Index> reads;
            for (Index i = 0; i < 200; ++i) {
                for (Index k = t.list.offsets[i]; k < t.list.offsets[i + 1]; ++k) {
                    const Index j = t.list.neighbors[k];
                    if (own.contains(i) != own.contains(j)) reads.push_back(own.contains(i) ? j : i);
                }
            }
            std::sort(reads.begin(), reads.end());
            reads.erase(std::unique(reads.begin(), reads.end()), reads.end());
            EXPECT_EQ(schedule.reads_of(share), reads) << threads << " threads, thread " << thread;
        }
    }
}

// After its drift each thread sends the particles that other threads read; after the barrier
// each view holds, at every particle its pass reads, the values their owners wrote.
TEST(ThreadViews, EachThreadReceivesWhatItsPassReads) {
    const TwentySlabs t;
    for (int threads : {2, 3}) {
        ForceSchedule schedule;
        schedule.set(t.starts, 5, t.list, threads);
        Particles p;
        for (Index i = 0; i < 200; ++i) p.add({0.01 * i, 0.0, 0.0}, 0.001, 1000.0, 0);
        ThreadViews views;
        EXPECT_FALSE(views.planned_for(schedule));
        views.plan(schedule);
        EXPECT_TRUE(views.planned_for(schedule));
        ThreadTeam team(threads);
        for (int round = 1; round <= 3; ++round) {
            team.run([&](int thread) {
                if (round == 1) views.copy(thread, p);
                const ParticleRange own =
                    schedule.particles_of(schedule.share(thread));
                for (Index i = own.first; i < own.end; ++i) {  // a drift that the others see
                    views.position(thread)[i] = {1.0 * round, 1.0 * i, 0.0};
                    views.velocity(thread)[i] = {-1.0 * round, 0.0, 1.0 * i};
                }
                views.send(thread);
                team.barrier();
                views.receive(thread);
            });
            for (int thread = 0; thread < threads; ++thread) {
                const ForceSchedule::Share share = schedule.share(thread);
                ASSERT_FALSE(schedule.reads_of(share).empty());
                for (const Index j : schedule.reads_of(share)) {
                    EXPECT_EQ(views.position(thread)[j].x, 1.0 * round) << j;
                    EXPECT_EQ(views.position(thread)[j].y, 1.0 * j);
                    EXPECT_EQ(views.velocity(thread)[j].x, -1.0 * round);
                    EXPECT_EQ(views.velocity(thread)[j].z, 1.0 * j);
                }
            }
        }
        schedule.list_changed(t.list);
        EXPECT_FALSE(views.planned_for(schedule));  // a new list needs a new plan
    }
}

}  // namespace
}  // namespace jamdem

namespace jamdem {
namespace {

// A trial times both ways in alternate blocks, keeps the faster until the next trial, and a
// trial starts every kPeriod steps.
TEST(ExchangeChoice, KeepsTheFasterWayUntilTheNextTrial) {
    using std::chrono::microseconds;
    for (const bool views_faster : {true, false}) {
        ExchangeChoice choice;
        for (int period = 0; period < 2; ++period) {
            std::uint64_t viewed_steps = 0;
            for (std::uint64_t step = 0; step < 4 * ExchangeChoice::kBlockSteps; ++step) {
                const bool viewed = choice.viewed();
                EXPECT_EQ(viewed, (step / ExchangeChoice::kBlockSteps) % 2 == 1) << step;
                viewed_steps += viewed ? 1 : 0;
                choice.record(microseconds(viewed == views_faster ? 50 : 60));
            }
            EXPECT_EQ(viewed_steps, 2 * ExchangeChoice::kBlockSteps);
            for (std::uint64_t step = 4 * ExchangeChoice::kBlockSteps;
                 step < ExchangeChoice::kPeriod; ++step) {
                ASSERT_EQ(choice.viewed(), views_faster) << step;
                // The steps between trials do not count: a slower host does not move it.
                choice.record(microseconds(500));
            }
        }
    }
}

}  // namespace
}  // namespace jamdem
