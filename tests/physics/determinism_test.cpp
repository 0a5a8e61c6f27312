#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <thread>

#include "jamdem/contact/regime.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/neighbor/spatial_order.hpp"
#include "jamdem/protocol/bidisperse.hpp"

namespace jamdem {
namespace {

Simulation compressed(std::uint64_t seed, int threads, std::size_t particles = 800,
                      std::uint64_t steps = 3000, double strain_rate = -2000.0,
                      Exchange exchange = Exchange::automatic) {
    const Material material;
    const BidisperseCounts c = bidisperse_counts(particles, 0.3, 0.3);
    Snapshot s = random_packing(bidisperse_kinds(c.large, c.small, 0.3, material), 0.35, 0.01, seed);
    const auto masses = species_min_mass(s.particles, 2);
    const ContactModel model = make_contact_model(material, masses);
    const double dt = default_time_step(pair_regimes(model, masses, material.drag));
    Simulation sim(std::move(s.particles), s.box, model,
                   {dt, material.drag, 0.3 * 0.3e-3, threads, exchange});
    sim.run(steps, strain_rate);
    return sim;
}

std::vector<Vec3> compressed_positions(std::uint64_t seed) {
    return compressed(seed, 1).particles().position;
}

bool bit_identical(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(Determinism, SameSeedGivesBitIdenticalTrajectory) {
    const auto first = compressed_positions(5);
    EXPECT_TRUE(bit_identical(first, compressed_positions(5)));
    EXPECT_FALSE(bit_identical(first, compressed_positions(6)));
}

// Threads split the force loop by slabs (ForceSchedule); the sum order, and so every bit of the
// trajectory, must not depend on how many there are. Large enough for many slabs per class.
TEST(Determinism, ThreadCountDoesNotChangeABit) {
    Simulation one = compressed(9, 1, 6000, 600, -200.0);
    ASSERT_GT(one.observe().contacts, 100u);
    for (int threads : {2, 3}) {
        Simulation many = compressed(9, threads, 6000, 600, -200.0);
        EXPECT_TRUE(bit_identical(one.particles().position, many.particles().position))
            << threads << " threads";
        EXPECT_TRUE(bit_identical(one.particles().velocity, many.particles().velocity))
            << threads << " threads";
    }
}

// A step leaves its last half kick to the next step's first pass; reading the state applies it
// there and then. Either way each velocity gets the same two additions: reading between the
// steps (here every 7th) must not change a bit, with one thread or two. (That what is read is
// the full step's state, Conservation.EnergyFluctuationShrinksFourfoldPerHalvingOfDt holds:
// half-step velocities would make the energy's error first order in dt.)
TEST(Determinism, ReadingTheStateBetweenStepsDoesNotChangeABit) {
    for (int threads : {1, 2}) {
        Simulation straight = compressed(4, threads, 2000, 700, -500.0);
        Simulation read = compressed(4, threads, 2000, 0);
        double kinetic = 0.0;
        for (int step = 1; step <= 700; ++step) {
            read.step(-500.0);
            if (step % 7 == 0) kinetic += read.observe().kinetic_energy;
        }
        ASSERT_GT(kinetic, 0.0);
        EXPECT_TRUE(bit_identical(straight.particles().position, read.particles().position))
            << threads << " threads";
        EXPECT_TRUE(bit_identical(straight.particles().velocity, read.particles().velocity))
            << threads << " threads";
    }
}

// dynamics.exchange forces either way of sharing a two-thread step: each must keep every bit
// through the runs' rebalances (every ForceSchedule::kPassesPerBalance passes) and list
// rebuilds, and say which way it stepped.
TEST(Determinism, EachExchangeKeepsEveryBitThroughRebalancesAndRebuilds) {
    constexpr std::uint64_t kSteps = 5 * ForceSchedule::kPassesPerBalance;
    Simulation one = compressed(9, 1, 6000, kSteps, -500.0);
    ASSERT_GT(one.neighbors().rebuild_count(), 2u);
    for (const Exchange exchange : {Exchange::copies, Exchange::in_place}) {
        Simulation two = compressed(9, 2, 6000, kSteps, -500.0, exchange);
        EXPECT_EQ(two.neighbors().rebuild_count(), one.neighbors().rebuild_count());
        const bool on_copies = exchange == Exchange::copies;
        EXPECT_EQ(two.team().passes_on_copies(), on_copies ? kSteps : 0u);
        EXPECT_EQ(two.team().passes_in_place(), on_copies ? 0u : kSteps);
        EXPECT_TRUE(bit_identical(one.particles().position, two.particles().position));
        EXPECT_TRUE(bit_identical(one.particles().velocity, two.particles().velocity));
    }
}

// FIRE takes its sums (power, |v|², |F|²) per slab, then over the slabs in order. A jammed
// packing (an affine jump to φ = 0.72), minimised for 1500 steps with several list refreshes.
TEST(Determinism, MinimisationThreadCountDoesNotChangeABit) {
    auto minimised = [](int threads) {
        Simulation sim = compressed(9, threads, 6000, 0);
        sim.deform(std::cbrt(sim.packing_fraction() / 0.72));
        MinimizeSettings settings;
        settings.max_steps = 1500;
        EXPECT_EQ(sim.minimize(settings).steps, 1500u);
        EXPECT_GT(sim.neighbors().refilter_count() + sim.neighbors().rebuild_count(), 2u);
        return sim.particles().position;
    };
    const std::vector<Vec3> one = minimised(1);
    for (int threads : {2, 3}) {
        EXPECT_TRUE(bit_identical(one, minimised(threads))) << threads << " threads";
    }
}

// With several threads each steps on its own copy of the positions and velocities
// (dynamics/thread_views.hpp), filled anew after whatever changes them outside the steps: a
// quasistatic jump, a read of the state, a minimisation, a rebuild called from outside. Each
// change here follows a step on the views: the first trial of ExchangeChoice steps in place,
// on the views, in place, on the views, a block of kBlockSteps each. Any change that missed
// the views would leave a thread stepping on old values.
TEST(Determinism, ChangesBetweenStepsReachEveryThread) {
    constexpr std::uint64_t kBlock = ExchangeChoice::kBlockSteps;
    auto mixed = [](int threads) {
        Simulation sim = compressed(9, threads, 2000, kBlock + kBlock / 2, -500.0);
        sim.deform(std::cbrt(sim.packing_fraction() / 0.66));  // into contact
        sim.run(kBlock / 4, -500.0);
        EXPECT_GT(sim.observe().contacts, 100u);
        sim.run(kBlock + kBlock / 2, -500.0);  // into the fourth block
        MinimizeSettings settings;
        settings.max_steps = 200;
        sim.minimize(settings);
        sim.run(kBlock / 4, -500.0);
        sim.rebuild_neighbors();
        sim.run(2 * kBlock, -500.0);
        EXPECT_GT(sim.kinetic_energy(), 0.0);
        return sim.particles();
    };
    const Particles one = mixed(1);
    for (int threads : {2, 3}) {
        const Particles many = mixed(threads);
        EXPECT_TRUE(bit_identical(one.position, many.position)) << threads << " threads";
        EXPECT_TRUE(bit_identical(one.velocity, many.velocity)) << threads << " threads";
    }
}

// Two two-thread runs and a three-thread run at once, on more threads than the machine has
// cores (as with sweep --jobs and dynamics.threads together): the threads of a team are then
// descheduled in turn, and the trajectories keep every bit.
TEST(Determinism, RunsOnMoreThreadsThanCoresDoNotChangeABit) {
    Simulation one = compressed(9, 1, 6000, 200, -200.0);
    std::vector<std::vector<Vec3>> positions(3);
    std::vector<std::thread> runs;
    for (int r = 0; r < 3; ++r) {
        runs.emplace_back([&positions, r] {
            positions[static_cast<std::size_t>(r)] =
                compressed(9, r == 2 ? 3 : 2, 6000, 200, -200.0).particles().position;
        });
    }
    for (std::thread& r : runs) r.join();
    for (int r = 0; r < 3; ++r) {
        EXPECT_TRUE(bit_identical(one.particles().position, positions[static_cast<std::size_t>(r)]))
            << "run " << r;
    }
}

// A list rebuild inside a step's team can fail (here the box, compressed far too fast, becomes
// smaller than twice the list's reach): the error reaches the caller as with one thread, with
// the same message, instead of ending the program from inside the team.
TEST(Determinism, AListErrorInsideATeamReachesTheCallerAsWithOneThread) {
    auto error_of = [](int threads) {
        Simulation sim = compressed(3, threads, 300, 0);
        try {
            for (int step = 0; step < 100000; ++step) sim.step(-2e5);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string one = error_of(1);
    EXPECT_NE(one.find("is too small"), std::string::npos) << one;
    EXPECT_EQ(error_of(2), one);
}

// Slabs 2m + 1 apart must never share a listed pair, or threads would race on a force. Checked
// on the outer list: every inner list the force loop reads until the next rebuild is part of it.
TEST(Determinism, ListedPairsStayWithinTheirSlabReach) {
    Simulation sim = compressed(9, 1, 6000, 600, -200.0);
    const Particles& p = sim.particles();
    double smallest = p.radius[0];
    for (double r : p.radius) smallest = std::min(smallest, r);
    const double skin = sim.params().skin;
    // The order the simulation itself is in after a rebuild: sorting again changes nothing.
    sim.rebuild_neighbors();
    const SpatialOrder sorted = spatial_order(sim.particles(), sim.box(), 2.0 * smallest + skin,
                                              2.0 * largest_radius(sim.particles()) + skin);
    for (Index i = 0; i < sorted.order.size(); ++i) ASSERT_EQ(sorted.order[i], i);
    const std::vector<Index>& starts = sorted.slab_starts;
    const auto slabs = static_cast<long>(starts.size()) - 1;
    const int reach = (sorted.slab_classes - 1) / 2;  // m
    ASSERT_GE(slabs, 2 * sorted.slab_classes);
    ASSERT_EQ(slabs % sorted.slab_classes, 0);
    auto slab_of = [&](Index i) {
        return static_cast<long>(std::upper_bound(starts.begin(), starts.end(), i) - starts.begin()) - 1;
    };
    const PairList& list = sim.neighbors().outer_pairs();
    std::size_t farthest = 0;
    for (Index i = 0; i + 1 < list.offsets.size(); ++i) {
        for (Index k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const long d = ((slab_of(list.neighbors[k]) - slab_of(i)) % slabs + slabs) % slabs;
            const long apart = std::min(d, slabs - d);
            EXPECT_LE(apart, reach) << "pair " << i << ", " << list.neighbors[k];
            farthest += apart == reach;
        }
    }
    EXPECT_GT(farthest, 0u);  // the slabs are as thin as the rule allows
}

}  // namespace
}  // namespace jamdem
