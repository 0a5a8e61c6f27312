#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <tuple>

#include "jamdem/analysis/contacts.hpp"
#include "jamdem/analysis/furnas.hpp"
#include "jamdem/analysis/jamming.hpp"
#include "jamdem/analysis/state_analysis.hpp"
#include "jamdem/core/error.hpp"
#include "jamdem/protocol/bidisperse.hpp"
#include "support/scenes.hpp"

namespace jamdem {
namespace {

ContactModel paper_model() { return make_contact_model(Material{}, {1.0, 1.0, 1.0}); }

// FCC crystal of cells³ × 4 spheres, lattice constant a [m], radius a/(2√2) (1 + compression):
// every sphere overlaps its 12 nearest neighbours and no other.
Snapshot fcc(int cells, double a, double compression) {
    return test::fcc_crystal(cells, a, a / (2.0 * std::numbers::sqrt2) * (1.0 + compression),
                             {0.1, 0.2, 0.3});
}

// Six large spheres on the vertices of an octahedron (each touches its 4 non-opposite
// neighbours: the network core), plus two small ones: Q outside the (+,+,+) face touches its 3
// vertices and P; P touches Q and the two vertices (+x, +y). P has 3 contacts, Q has 4.
// Indices: 0..5 vertices (+x, −x, +y, −y, +z, −z), 6 = Q, 7 = P. Lengths in units of a = 2 mm.
constexpr Index kQ = 6, kP = 7;
Snapshot caged_pair() {
    const double a = 2e-3;
    const Vec3 centre{10 * a, 10 * a, 10 * a};
    Snapshot s{{}, PeriodicBox({20 * a, 20 * a, 20 * a})};
    const double large = a / std::numbers::sqrt2 * 1.01;
    for (const Vec3& v : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, -1, 0},
                          Vec3{0, 0, 1}, Vec3{0, 0, -1}}) {
        s.particles.add(centre + v * a, large, 2000.0, 0);
    }
    const double q = 0.95 / std::sqrt(3.0), p = 0.97 / std::numbers::sqrt2;
    s.particles.add(centre + Vec3{q, q, q} * a, 0.3 * a, 2000.0, 1);
    s.particles.add(centre + Vec3{p, p, 0.23} * a, 0.3 * a, 2000.0, 1);
    return s;
}

// The literal rattler rule, the slow twin of remove_rattlers(): sweep over all particles,
// drop every one with fewer than min_contacts contacts among the survivors, repeat until a
// sweep drops none.
std::vector<std::uint8_t> rattler_sweeps(const ContactNetwork& network, int min_contacts) {
    std::vector<std::uint8_t> alive(network.degree.size(), 1);
    for (bool changed = true; changed;) {
        changed = false;
        std::vector<int> degree(alive.size(), 0);
        for (const auto& [i, j] : network.pairs) {
            if (alive[i] && alive[j]) {
                ++degree[i];
                ++degree[j];
            }
        }
        for (std::size_t i = 0; i < alive.size(); ++i) {
            if (alive[i] && degree[i] < min_contacts) {
                alive[i] = 0;
                changed = true;
            }
        }
    }
    return alive;
}

TEST(Contacts, FccAtSlightCompressionHasTwelveContactsAndNoRattler) {
    const double a = 4e-3, compression = 1e-3;
    const Snapshot s = fcc(4, a, compression);
    const ContactNetwork network = find_contacts(s);
    EXPECT_EQ(network.pairs.size(), 6 * s.particles.size());
    for (Index d : network.degree) EXPECT_EQ(d, 12u);
    const ForceNetwork force = remove_rattlers(network);
    EXPECT_EQ(force.size, s.particles.size());

    const StateAnalysis state = analyze_state(s, paper_model());
    EXPECT_DOUBLE_EQ(state.by_species.z_total(), 12.0);
    EXPECT_DOUBLE_EQ(state.z_network, 12.0);
    EXPECT_EQ(state.rattlers, 0u);
    EXPECT_DOUBLE_EQ(state.network[0].fraction, 1.0);
    EXPECT_NEAR(state.phi, std::numbers::pi / (3.0 * std::numbers::sqrt2) * std::pow(1.0 + compression, 3),
                1e-12);

    // Closed form: 6N contacts, each f = k α at distance a/√2; P = Σ f r / (3V).
    const double n = static_cast<double>(s.particles.size()), k = Material{}.stiffness;
    const double distance = a / std::numbers::sqrt2, overlap = distance * compression;
    const double pressure = 6.0 * n * k * overlap * distance / (3.0 * s.box.volume());
    EXPECT_NEAR(state.pressure, pressure, 1e-9 * pressure);
    EXPECT_NEAR(state.potential_energy, 6.0 * n * 0.5 * k * overlap * overlap,
                1e-9 * 3.0 * n * k * overlap * overlap);
    EXPECT_NEAR(state.pressure_dimensionless, pressure * 2.0 * s.particles.radius[0] / k,
                1e-9 * pressure * a / k);
}

TEST(Contacts, ThresholdAboveTheOverlapLeavesNoContact) {
    const Snapshot s = fcc(4, 4e-3, 1e-3);
    const double overlap = 4e-3 / std::numbers::sqrt2 * 1e-3;
    EXPECT_EQ(find_contacts(s, 0.99 * overlap).pairs.size(), 6 * s.particles.size());
    EXPECT_TRUE(find_contacts(s, 1.01 * overlap).pairs.empty());
    // The threshold changes the network, not the forces behind the pressure.
    StateAnalysisOptions options;
    options.threshold = 1.01 * overlap;
    const StateAnalysis strict = analyze_state(s, paper_model(), options);
    EXPECT_EQ(strict.rattlers, s.particles.size());
    EXPECT_DOUBLE_EQ(strict.pressure, analyze_state(s, paper_model()).pressure);
}

TEST(Rattlers, CagedParticleAndTheNeighbourItLeavesBelowFourAreRemoved) {
    const Snapshot s = caged_pair();
    const ContactNetwork network = find_contacts(s);
    ASSERT_EQ(network.degree[kP], 3u);
    ASSERT_EQ(network.degree[kQ], 4u);  // would survive one pass: removal must iterate
    const ForceNetwork force = remove_rattlers(network);
    EXPECT_FALSE(force.in_network[kP]);
    EXPECT_FALSE(force.in_network[kQ]);
    for (Index v = 0; v < 6; ++v) {
        EXPECT_TRUE(force.in_network[v]) << v;
        EXPECT_EQ(force.degree[v], 4u) << v;
    }
    EXPECT_EQ(force.size, 6u);
    EXPECT_EQ(force.contacts, 12u);
}

TEST(Contacts, BidisperseArrangementHasTheKnownSpeciesCounts) {
    const Snapshot s = caged_pair();
    const SpeciesContacts c = count_by_species(s.particles, find_contacts(s));
    // 12 octahedron edges (LL), Q–3 vertices and P–2 vertices (LS), P–Q (SS).
    ASSERT_EQ(c.count, 2);
    EXPECT_EQ(c.c(0, 0), 24u);
    EXPECT_EQ(c.c(0, 1), 5u);
    EXPECT_EQ(c.c(1, 0), 5u);
    EXPECT_EQ(c.c(1, 1), 2u);
    EXPECT_DOUBLE_EQ(c.z(0, 0), 4.0);
    EXPECT_DOUBLE_EQ(c.z(0, 1), 5.0 / 6.0);
    EXPECT_DOUBLE_EQ(c.z(1, 0), 2.5);
    EXPECT_DOUBLE_EQ(c.z(1, 1), 1.0);
    EXPECT_DOUBLE_EQ(c.z_total(), 2.0 * 18.0 / 8.0);
    EXPECT_DOUBLE_EQ(c.z_mix(), 10.0 / 8.0);

    const StateAnalysis state = analyze_state(s, paper_model());
    EXPECT_DOUBLE_EQ(state.network[0].fraction, 1.0);
    EXPECT_DOUBLE_EQ(state.network[1].fraction, 0.0);
    EXPECT_DOUBLE_EQ(state.z_network, 4.0);
    EXPECT_EQ(state.rattlers, 2u);
    const BranchState record = branch_state(state);
    EXPECT_DOUBLE_EQ(record.n_large, 1.0);
    EXPECT_DOUBLE_EQ(record.n_small, 0.0);
    EXPECT_DOUBLE_EQ(record.z_network, 4.0);
}

TEST(Contacts, GridContactsEqualBruteForceAndPartialNumbersBalance) {
    for (const auto& [delta, x_small, poly] :
         {std::tuple{0.5, 0.5, false}, std::tuple{0.2, 0.3, false}, std::tuple{0.3, 0.5, true}}) {
        Snapshot s = test::random_system(3000, delta, x_small, 0.75, 17, poly);
        const ContactNetwork network = find_contacts(s);
        const PairList all = brute_force_pairs(s.particles, s.box, 0.0);
        EXPECT_EQ(network.pairs, sorted_pairs(all)) << delta;

        const SpeciesContacts c = count_by_species(s.particles, network);
        ASSERT_EQ(c.count, 2);
        const double n_l = static_cast<double>(c.particles[0]);
        const double n_s = static_cast<double>(c.particles[1]);
        EXPECT_NEAR(n_l * c.z(0, 1), n_s * c.z(1, 0), 1e-9 * n_l * c.z(0, 1)) << delta;
        EXPECT_GT(c.c(0, 1), 0u);
        EXPECT_NEAR(c.z_total(), 2.0 * network.pairs.size() / (n_l + n_s), 1e-12);
        const double sum = n_l * (c.z(0, 0) + c.z(0, 1)) + n_s * (c.z(1, 0) + c.z(1, 1));
        EXPECT_NEAR(sum, 2.0 * network.pairs.size(), 1e-9 * sum);
    }
}

TEST(Contacts, PeriodicImagePairsEqualBruteForceWhereTheMinimumImageHolds) {
    const Snapshot s = test::random_system(800, 0.5, 0.5, 0.7, 9);
    for (const double skin : {0.0, 2e-4}) {
        const PairList images = periodic_image_pairs(s.particles, s.box, skin);
        const PairList nearest = brute_force_pairs(s.particles, s.box, skin);
        const auto triples = [](const PairList& l) {
            std::vector<std::tuple<Index, Index, int>> t;
            for (Index i = 0; i + 1 < l.offsets.size(); ++i) {
                for (Index k = l.offsets[i]; k < l.offsets[i + 1]; ++k) {
                    t.emplace_back(i, l.neighbors[k], l.image[k]);
                }
            }
            std::sort(t.begin(), t.end());
            return t;
        };
        EXPECT_EQ(triples(images), triples(nearest)) << skin;
        EXPECT_GT(nearest.pair_count(), 0u);
    }
}

// The same packing in a box too small for the grid (searched over all periodic images) and
// repeated 2 × 2 × 2 times in a box the grid searches: the same state, so the intensive
// measures agree and the extensive ones scale by 8.
TEST(StateAnalysis, SmallBoxEqualsItsReplicaThatTheGridSearches) {
    Snapshot small = test::random_system(16, 0.6, 0.3, 0.66, 4);
    double r_max = 0.0;
    for (double r : small.particles.radius) r_max = std::max(r_max, r);
    const double side = small.box.lengths().x;
    ASSERT_LT(side, 4.0 * r_max);   // the grid would refuse it
    ASSERT_GE(side, 2.0 * r_max);   // no sphere reaches its own image
    Snapshot big{{}, PeriodicBox({2 * side, 2 * side, 2 * side})};
    for (int copy = 0; copy < 8; ++copy) {
        const Vec3 offset{side * (copy & 1), side * (copy >> 1 & 1), side * (copy >> 2 & 1)};
        for (std::size_t i = 0; i < small.particles.size(); ++i) {
            big.particles.add(small.particles.position[i] + offset, small.particles.radius[i],
                              2000.0, small.particles.species[i]);
        }
    }
    const StateAnalysis a = analyze_state(small, paper_model());
    const StateAnalysis b = analyze_state(big, paper_model());
    ASSERT_GT(a.contacts, small.particles.size());  // a dense, multiply connected state
    EXPECT_EQ(8 * a.contacts, b.contacts);
    EXPECT_EQ(8 * a.rattlers, b.rattlers);
    for (int n = 0; n < 2; ++n) {
        for (int m = 0; m < 2; ++m) EXPECT_EQ(8 * a.by_species.c(n, m), b.by_species.c(n, m));
    }
    EXPECT_NEAR(a.phi, b.phi, 1e-14);
    EXPECT_NEAR(a.z_network, b.z_network, 1e-12);
    EXPECT_NEAR(a.pressure, b.pressure, 1e-10 * a.pressure);
    EXPECT_NEAR(8 * a.potential_energy, b.potential_energy, 1e-10 * b.potential_energy);
    EXPECT_NEAR(a.max_relative_overlap, b.max_relative_overlap, 1e-12);
}

TEST(StateAnalysis, BoxBelowTheLargestDiameterIsAnInputError) {
    Snapshot s{{}, PeriodicBox({1.0, 1.0, 1.0})};
    s.particles.add({0.5, 0.5, 0.5}, 0.51, 2000.0, 0);
    s.particles.add({0.1, 0.1, 0.1}, 0.1, 2000.0, 0);
    try {
        analyze_state(s, paper_model());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("below the largest diameter 1.02 m"), std::string::npos)
            << e.what();
    }
}

TEST(StateAnalysis, CoincidentParticlesAreAnInputErrorNamingThem) {
    Snapshot s = test::random_system(200, 0.5, 0.5, 0.6, 2);
    s.particles.position[17] = s.particles.position[4];
    try {
        analyze_state(s, paper_model());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("atoms 5 and 18 are at the same position"),
                  std::string::npos) << e.what();
    }
}

TEST(Contacts, ThreeSpeciesBalanceEveryPair) {
    Snapshot s = test::random_system(2000, 0.3, 0.5, 0.75, 5, true);
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const double r = s.particles.radius[i] / Material{}.large_radius;
        s.particles.species[i] = r > 0.766 ? 0 : (r > 0.533 ? 1 : 2);
    }
    const SpeciesContacts c = count_by_species(s.particles, find_contacts(s));
    ASSERT_EQ(c.count, 3);
    for (int n = 0; n < 3; ++n) {
        for (int m = 0; m < 3; ++m) {
            EXPECT_NEAR(c.particles[n] * c.z(n, m), c.particles[m] * c.z(m, n), 1e-9);
        }
    }
    std::size_t cross = 0;
    for (int n = 0; n < 3; ++n) {
        for (int m = 0; m < 3; ++m) cross += n == m ? 0 : c.c(n, m);
    }
    EXPECT_DOUBLE_EQ(c.z_mix(), static_cast<double>(cross) / 2000.0);
}

TEST(Rattlers, QueueRemovalEqualsRepeatedSweeps) {
    for (const double phi : {0.55, 0.65, 0.8}) {
        const Snapshot s = test::random_system(3000, 0.4, 0.3, phi, 23);
        const ContactNetwork network = find_contacts(s);
        const ForceNetwork force = remove_rattlers(network);
        const std::vector<std::uint8_t> slow = rattler_sweeps(network, 4);
        EXPECT_EQ(force.in_network, slow) << phi;
        EXPECT_GT(force.size, 0u) << phi;
        EXPECT_LT(force.size, s.particles.size()) << phi;
        for (Index i = 0; i < s.particles.size(); ++i) {
            if (force.in_network[i]) {
                EXPECT_GE(force.degree[i], 4u);
            }
        }
    }
}

TEST(StateAnalysis, MeasurementLeavesTheSnapshotUnchanged) {
    Snapshot s = test::random_system(1000, 0.5, 0.5, 0.7, 3);
    test::randomize_velocities(s.particles, 0.1, 4);
    const Snapshot before = s;
    const StateAnalysis state = analyze_state(s, paper_model());
    EXPECT_EQ(s.particles.position, before.particles.position);
    EXPECT_EQ(s.particles.velocity, before.particles.velocity);
    EXPECT_EQ(s.particles.force, before.particles.force);
    double kinetic = 0.0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        kinetic += 0.5 * norm2(s.particles.velocity[i]) / s.particles.inv_mass[i];
    }
    EXPECT_NEAR(state.kinetic_energy, kinetic, 1e-12 * kinetic);
    EXPECT_NEAR(state.pressure - state.virial_pressure, 2.0 * kinetic / (3.0 * s.box.volume()),
                1e-9 * std::abs(state.pressure));
}

// A decompression branch on a φ grid 0.60, 0.61, ..., 0.80: the large network appears between
// 0.64 and 0.65 with n_L = 0.85, n_S = 0.02; n_S rises with slope 0.2, and jumps to 0.6
// between φ_jump − 0.01 and φ_jump when `jump` is set. p = 3 (φ − 0.6437) above jamming.
std::vector<BranchState> synthetic_branch(bool jump, double phi_jump = 0.73) {
    std::vector<BranchState> states;
    for (int k = 0; k <= 20; ++k) {
        const double phi = 0.60 + 0.01 * k;
        BranchState s{phi, 0.0, 0.0, 0.0, 0.0};
        if (phi > 0.645) {
            s.n_large = 0.85 + 0.5 * (phi - 0.65);
            s.n_small = 0.02 + 0.2 * (phi - 0.65) + (jump && phi > phi_jump - 0.005 ? 0.55 : 0.0);
            s.z_network = 6.0 + 10.0 * (phi - 0.65);
            s.pressure = 3.0 * (phi - 0.6437);
        }
        states.push_back(s);
    }
    return states;
}

TEST(Jamming, BranchWithASecondJump) {
    const BranchAnalysis b = analyze_branch(synthetic_branch(true));
    ASSERT_EQ(b.status, JammingStatus::found);
    EXPECT_NEAR(b.phi_j, 0.645, 1e-12);
    EXPECT_NEAR(b.phi_j_resolution, 0.005, 1e-12);
    EXPECT_NEAR(b.n_large, 0.85, 1e-12);
    EXPECT_NEAR(b.n_small, 0.02, 1e-12);
    EXPECT_NEAR(b.z_network, 6.0, 1e-12);
    ASSERT_TRUE(b.pressure_fit);
    EXPECT_NEAR(b.phi_j_pressure, 0.6437, 1e-9);
    EXPECT_EQ(b.pressure_points, 5u);
    EXPECT_TRUE(b.second_transition);
    EXPECT_NEAR(b.phi_jc, 0.725, 1e-12);
    EXPECT_NEAR(b.phi_jc_resolution, 0.005, 1e-12);
    EXPECT_NEAR(b.n_small_star, 0.02 + 0.2 * 0.08 + 0.55, 1e-12);
    EXPECT_NEAR(b.second_jump, 0.55 + 0.002, 1e-12);
    EXPECT_NEAR(b.window_rise, 0.55 + 5 * 0.002, 1e-12);
}

TEST(Jamming, BranchWithoutASecondJump) {
    const BranchAnalysis b = analyze_branch(synthetic_branch(false));
    ASSERT_EQ(b.status, JammingStatus::found);
    EXPECT_NEAR(b.phi_j, 0.645, 1e-12);
    EXPECT_TRUE(b.second_candidate);
    EXPECT_FALSE(b.second_transition);
}

TEST(Jamming, SecondJumpMustHoldMostOfItsWindowsRise) {
    // n_S rises by 0.02 per state; one interval adds `extra` on top. Over the window of 5
    // intervals around it the rise is 0.1 + extra, so the jump holds half of it from 0.06 on.
    auto branch = [](double extra) {
        std::vector<BranchState> states;
        for (int k = 0; k <= 10; ++k) {
            const double phi = 0.65 + 0.01 * k;
            states.push_back({phi, 0.9, 0.04 + 0.02 * k + (k >= 6 ? extra : 0.0), 6.0, phi - 0.64});
        }
        states.insert(states.begin(), BranchState{0.64, 0.0, 0.0, 0.0, 0.0});
        return states;
    };
    const BranchAnalysis spread = analyze_branch(branch(0.05));
    EXPECT_NEAR(spread.second_jump, 0.07, 1e-12);
    EXPECT_NEAR(spread.window_rise, 0.15, 1e-12);
    EXPECT_FALSE(spread.second_transition);
    const BranchAnalysis b = analyze_branch(branch(0.07));
    EXPECT_TRUE(b.second_transition);
    EXPECT_NEAR(b.phi_jc, 0.705, 1e-12);
    // A concentrated but small jump stays below the absolute floor.
    BranchOptions strict;
    strict.min_jump = 0.1;
    EXPECT_FALSE(analyze_branch(branch(0.07), strict).second_transition);
    // ... and below the binomial noise of a handful of small spheres: √(2 n (1 − n) / 100) at
    // n = 0.185 (the interval's mid-value) is 0.055, five of them 0.27.
    BranchOptions few;
    few.small_particles = 100;
    const BranchAnalysis noisy = analyze_branch(branch(0.07), few);
    EXPECT_NEAR(noisy.noise, std::sqrt(2.0 * 0.185 * 0.815 / 100.0), 1e-12);
    EXPECT_FALSE(noisy.second_transition);
}

TEST(Jamming, SteepRiseRightAboveJammingIsTheFirstJumpNotASecond) {
    // n_S jumps with n_L at φ_J to 0.7, climbs to 0.9 over the next interval, then slowly on:
    // the shape of δ = 0.5, where the paper has no second transition.
    std::vector<BranchState> states = {{0.64, 0.0, 0.0, 0.0, 0.0}};
    for (int k = 0; k <= 8; ++k) {
        const double phi = 0.65 + 0.01 * k;
        const double n_small = k == 0 ? 0.7 : 0.9 + 0.01 * (k - 1);
        states.push_back({phi, 0.95, n_small, 6.0, phi - 0.645});
    }
    const BranchAnalysis b = analyze_branch(states);
    EXPECT_TRUE(b.second_candidate);
    EXPECT_FALSE(b.second_transition) << "φ_J^c = " << b.phi_jc;
    BranchOptions no_skip;
    no_skip.skip_first_intervals = 0;
    EXPECT_TRUE(analyze_branch(states, no_skip).second_transition);
}

TEST(Jamming, TailOfTheFirstRiseSpreadOverIntervalsIsNoSecondTransition) {
    // The quick diagram's δ = 0.5, X_S = 0.1 (Δφ = 0.005): n_S = 0.66 at φ_J, and the tail of
    // that first rise spans several intervals, the largest adding 0.068 — 42 % of the rise over
    // the five intervals around it: a smooth rise, resolved by this Δφ.
    const std::vector<double> n_small = {0.659, 0.693, 0.761, 0.783, 0.809, 0.835,
                                         0.854, 0.863, 0.882, 0.895, 0.913, 0.925};
    std::vector<BranchState> states = {{0.665, 0.0, 0.0, 0.0, 0.0}};
    for (std::size_t k = 0; k < n_small.size(); ++k) {
        const double phi = 0.670 + 0.005 * static_cast<double>(k);
        states.push_back({phi, 0.998, n_small[k], 6.1, phi - 0.668});
    }
    const BranchAnalysis b = analyze_branch(states);
    EXPECT_NEAR(b.phi_jc, 0.6775, 1e-12);
    EXPECT_NEAR(b.second_jump, 0.068, 1e-12);
    EXPECT_NEAR(b.window_rise, 0.854 - 0.693, 1e-12);
    EXPECT_FALSE(b.second_transition);
    BranchOptions loose;
    loose.concentration = 0.4;
    EXPECT_TRUE(analyze_branch(states, loose).second_transition);
}

TEST(Jamming, OneStateOffTheBranchIsASpikeNotAStep) {
    // δ = 0.15, X_S = 0.16 at Δφ = 0.0005 (results/refinement/): n_S creeps up from 0.11, and one
    // state has found another minimum with 0.35 while its neighbours stay near 0.12; the same
    // rise kept by the states above it is a step.
    std::vector<double> n_small = {0.04, 0.05, 0.05, 0.06, 0.09, 0.10, 0.11, 0.12, 0.13,
                                   0.35, 0.11, 0.12, 0.12, 0.13, 0.14, 0.15, 0.16};
    auto with = [](const std::vector<double>& n) {
        std::vector<BranchState> states = {{0.8295, 0.0, 0.0, 0.0, 0.0}};
        for (std::size_t k = 0; k < n.size(); ++k) {
            const double phi = 0.830 + 0.0005 * static_cast<double>(k);
            states.push_back({phi, 1.0, n[k], 6.0, phi - 0.8297});
        }
        return states;
    };
    const BranchAnalysis spike = analyze_branch(with(n_small));
    EXPECT_TRUE(spike.second_candidate);
    EXPECT_FALSE(spike.second_transition) << "φ_J^c = " << spike.phi_jc;
    for (std::size_t k = 10; k < n_small.size(); ++k) n_small[k] += 0.25;
    const BranchAnalysis step = analyze_branch(with(n_small));
    EXPECT_TRUE(step.second_transition);
    EXPECT_NEAR(step.phi_jc, 0.83425, 1e-9);
}

// The criterion on synthetic branches with the noise of real ones: n_S sampled binomially
// from N_S small spheres at the reference points' N_S, on a grid of Δφ = 0.002 above φ_J =
// 0.70, with a slow background rise and, at φ_c = 0.801, either a step of height A or a
// logistic rise of the same A whose 10-90 % width is w. A step is found at every A ≥ 0.1;
// a rise with w ≥ 5 Δφ never is; sampled coarser (Δφ = w) the same rise looks like a step.
class SyntheticBranches : public ::testing::TestWithParam<std::size_t> {
protected:
    // shape(φ) ∈ [0, 1]: the transition's share of the rise at φ.
    template <class Shape>
    static BranchAnalysis analyze(std::size_t small, double amplitude, double spacing,
                                  Shape shape, std::uint64_t seed) {
        std::mt19937_64 rng(seed);
        std::vector<BranchState> states = {{0.70 - 0.5 * spacing, 0.0, 0.0, 0.0, 0.0}};
        for (double phi = 0.70 + 0.5 * spacing; phi < 0.90; phi += spacing) {
            const double p = 0.05 + 0.3 * (phi - 0.70) + amplitude * shape(phi);
            std::binomial_distribution<std::size_t> draw(small, std::clamp(p, 0.0, 1.0));
            const double n_small = static_cast<double>(draw(rng)) / static_cast<double>(small);
            states.push_back({phi, 1.0, n_small, 6.5, phi - 0.70});
        }
        BranchOptions options;
        options.small_particles = small;
        return analyze_branch(states, options);
    }
    static double step(double phi) { return phi > 0.801 ? 1.0 : 0.0; }
    static auto sigmoid(double width) {
        const double scale = width / (2.0 * std::log(9.0));  // 10-90 % width of the logistic
        return [scale](double phi) { return 1.0 / (1.0 + std::exp(-(phi - 0.801) / scale)); };
    }
};

TEST_P(SyntheticBranches, StepIsFoundAndSmoothRiseIsNot) {
    const std::size_t small = GetParam();
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        for (double amplitude : {0.1, 0.3, 0.6}) {
            const BranchAnalysis s = analyze(small, amplitude, 0.002, step, seed);
            EXPECT_TRUE(s.second_transition) << "N_S " << small << ", A " << amplitude;
            EXPECT_NEAR(s.phi_jc, 0.801, 0.002);
            for (double width : {0.01, 0.02, 0.04}) {
                const BranchAnalysis r = analyze(small, amplitude, 0.002, sigmoid(width), seed);
                EXPECT_FALSE(r.second_transition)
                    << "N_S " << small << ", A " << amplitude << ", w " << width
                    << ": jump " << r.second_jump << " of " << r.window_rise;
            }
        }
        const BranchAnalysis coarse = analyze(small, 0.3, 0.01, sigmoid(0.01), seed);
        EXPECT_TRUE(coarse.second_transition) << "a rise of w = Δφ is a step at that Δφ";
    }
}

// N_S at the six reference points of docs/results.md (N = 6000): δ = 0.15 with X_S = 0.10,
// 0.14, 0.20, 0.30; δ = 0.2, X_S = 0.20; δ = 0.28, X_S = 0.14.
INSTANTIATE_TEST_SUITE_P(ReferencePoints, SyntheticBranches,
                         ::testing::Values(5823, 5878, 5920, 5953, 5814, 5287));

TEST(Jamming, RiseAtTheDensestEndIsNotASecondTransition) {
    // n_S grows slowly, then steeply in the last interval below φ_max: no plateau follows, so
    // it may be a rise that goes on above φ_max.
    std::vector<BranchState> states = {{0.64, 0.0, 0.0, 0.0, 0.0}};
    for (int k = 0; k <= 8; ++k) {
        const double phi = 0.65 + 0.01 * k;
        states.push_back({phi, 0.95, 0.01 * k + (k == 8 ? 0.3 : 0.0), 6.0, phi - 0.645});
    }
    EXPECT_FALSE(analyze_branch(states).second_transition);
    states.push_back({0.74, 0.95, 0.39, 6.0, 0.095});  // a plateau after it: now a jump
    const BranchAnalysis b = analyze_branch(states);
    EXPECT_TRUE(b.second_transition);
    EXPECT_NEAR(b.phi_jc, 0.725, 1e-12);
}

TEST(Jamming, BranchesThatDoNotBracketJamming) {
    std::vector<BranchState> loose = {{0.5, 0, 0, 0, 0}, {0.55, 0, 0, 0, 0}};
    EXPECT_EQ(analyze_branch(loose).status, JammingStatus::never_jammed);
    std::vector<BranchState> dense = {{0.7, 0.9, 0.2, 6.1, 1}, {0.72, 0.9, 0.2, 6.3, 2}};
    const BranchAnalysis b = analyze_branch(dense);
    EXPECT_EQ(b.status, JammingStatus::always_jammed);
    EXPECT_DOUBLE_EQ(b.phi_j, 0.7);
    EXPECT_FALSE(b.second_candidate);
    EXPECT_TRUE(b.pressure_fit);
    EXPECT_NEAR(b.phi_j_pressure, 0.68, 1e-12);
}

TEST(Furnas, BranchesMeetAtTheClosedFormCrossing) {
    for (const double phi_rcp : {0.55, 0.64, 0.7}) {
        const double x = furnas_crossing(phi_rcp);
        EXPECT_NEAR(x, (1.0 - phi_rcp) / (2.0 - phi_rcp), 1e-15);
        EXPECT_NEAR(furnas_large_branch(x, phi_rcp), furnas_mixed_branch(x, phi_rcp), 1e-12);
        EXPECT_NEAR(furnas_large_branch(x, phi_rcp), phi_rcp * (2.0 - phi_rcp), 1e-12);
        EXPECT_DOUBLE_EQ(furnas_peak(phi_rcp), phi_rcp * (2.0 - phi_rcp));
        EXPECT_DOUBLE_EQ(furnas_phi_j(0.0, phi_rcp), phi_rcp);
        EXPECT_DOUBLE_EQ(furnas_phi_j(1.0, phi_rcp), phi_rcp);
        // φ_J is the lower branch everywhere, and the crossing is its maximum.
        for (int k = 0; k <= 1000; ++k) {
            const double xs = k / 1000.0;
            const double lower = xs < 1.0 ? std::min(furnas_large_branch(xs, phi_rcp),
                                                     furnas_mixed_branch(xs, phi_rcp))
                                          : furnas_mixed_branch(xs, phi_rcp);
            EXPECT_NEAR(furnas_phi_j(xs, phi_rcp), lower, 1e-15);
            EXPECT_LE(furnas_phi_j(xs, phi_rcp), furnas_peak(phi_rcp) + 1e-15);
        }
    }
    EXPECT_NEAR(furnas_crossing(0.64), 0.265, 5e-4);
    EXPECT_NEAR(furnas_peak(0.64), 0.870, 5e-4);
}

TEST(Furnas, MatchesThePhysicsNotesTable) {
    // Paper Eq. 1 at φ_RCP = 0.64 as tabulated to three decimals in the project's physics notes.
    // Its entries are rounded twice at X_S = 0.5 and 0.7 (0.78049 → 0.7805 → 0.781; 0.71749 →
    // 0.718), so the band is one unit of the third decimal.
    const std::pair<double, double> table[] = {
        {0.0, 0.640},  {0.05, 0.674}, {0.10, 0.711}, {0.15, 0.753}, {0.20, 0.800}, {0.265, 0.870},
        {0.30, 0.856}, {0.40, 0.816}, {0.50, 0.781}, {0.70, 0.718}, {1.0, 0.640}};
    for (const auto& [x, phi] : table) EXPECT_NEAR(furnas_phi_j(x, 0.64), phi, 1e-3) << x;
}

}  // namespace
}  // namespace jamdem
