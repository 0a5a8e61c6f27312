// FIRE energy minimisation (Simulation::minimize) against closed forms: a perturbed compressed
// crystal returns to its lattice with the lattice's energy, two overlapping spheres part, and a
// random dense bidisperse packing ends force-balanced, checked by an independent force sum.
#include <gtest/gtest.h>

#include <cmath>

#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/neighbor/pair_list.hpp"
#include "support/scenes.hpp"

namespace jamdem {
namespace {

constexpr double kStiffness = 1e5;
constexpr double kRadius = 1.5e-3;
constexpr double kDensity = 2000.0;

ContactModel damped_linear() { return {LinearSpringDashpot{}, ContactTable(2, {kStiffness, 1.0})}; }

double md_time_step(double radius) {
    const double mass = kDensity * Particles::sphere_volume(radius);
    return std::numbers::pi * std::sqrt(0.5 * mass / kStiffness) / 50.0;
}

MinimizeSettings tight(std::uint64_t max_steps) {
    MinimizeSettings s;
    s.force_ratio = 1e-9;
    s.energy_floor = 0.0;
    s.max_steps = max_steps;
    s.check_every = 50;
    return s;
}

TEST(Fire, PerturbedCompressedCrystalReturnsToItsLatticeEnergy) {
    const int cells = 3;
    const double nearest = 2.0 * kRadius * 0.99;  // every nearest-neighbour pair overlaps 1 %
    const double a = nearest * std::sqrt(2.0);
    Snapshot crystal = test::fcc_crystal(cells, a, kRadius, {0.25, 0.25, 0.25});
    Particles& p = crystal.particles;
    Rng rng(5);
    for (Vec3& r : p.position) {
        const Vec3 jitter{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        r = crystal.box.wrap(r + jitter * (0.002 * kRadius));
    }
    const std::size_t n = p.size();
    Simulation sim(std::move(p), crystal.box, damped_linear(),
                   {md_time_step(kRadius), 1.0, 0.2 * kRadius});
    const MinimizeResult r = sim.minimize(tight(20000));
    ASSERT_TRUE(r.converged) << r.steps << " steps";
    const Observables o = sim.observe();
    // U = N · 6 bonds · ½ k α², α = 2R − nearest.
    const double overlap = 2.0 * kRadius - nearest;
    const double lattice_energy = static_cast<double>(n) * 6.0 * 0.5 * kStiffness * overlap * overlap;
    std::printf("FIRE: %llu steps, E = %.10g J (lattice %.10g J)\n",
                static_cast<unsigned long long>(r.steps), o.potential_energy, lattice_energy);
    EXPECT_NEAR(o.potential_energy, lattice_energy, 1e-8 * lattice_energy);
    EXPECT_EQ(o.contacts, 6 * n);
    EXPECT_EQ(o.kinetic_energy, 0.0);
}

TEST(Fire, TwoOverlappingSpheresPart) {
    Particles p;
    p.add({1e-2, 1e-2, 1e-2}, kRadius, kDensity, 0);
    p.add({1e-2 + 1.8 * kRadius, 1e-2, 1e-2}, 0.3 * kRadius, kDensity, 1);
    Simulation sim(std::move(p), PeriodicBox({2e-2, 2e-2, 2e-2}), damped_linear(),
                   {md_time_step(0.3 * kRadius), 1.0, 0.6 * kRadius});
    const MinimizeResult r = sim.minimize(tight(5000));
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(sim.observe().contacts, 0u);
    EXPECT_EQ(sim.observe().potential_energy, 0.0);
}

TEST(Fire, DenseBidispersePackingEndsBalancedAndDeterministic) {
    const Snapshot start = test::random_system(400, 0.4, 0.5, 0.72, 11);
    const SimulationParams params{md_time_step(0.4 * kRadius), 1.0, 0.4 * kRadius};
    Simulation sim(start.particles, start.box, damped_linear(), params);
    const double e0 = sim.observe().potential_energy;
    MinimizeSettings settings = tight(400000);
    settings.force_ratio = 1e-6;
    const MinimizeResult r = sim.minimize(settings);
    ASSERT_TRUE(r.converged) << r.steps << " steps";
    const Observables o = sim.observe();
    EXPECT_LT(o.potential_energy, 0.2 * e0);
    EXPECT_GT(o.contacts, 400u);  // φ = 0.72 is jammed: a force network remains

    // Independent check on the brute-force pair set: Σ_j f_ij per particle.
    const Snapshot s = sim.snapshot();
    std::vector<Vec3> net(s.particles.size());
    double force_sum = 0.0;
    std::size_t contacts = 0;
    const PairList pairs = brute_force_pairs(s.particles, s.box, 0.0);
    for (Index i = 0; i + 1 < pairs.offsets.size(); ++i) {
        for (Index k = pairs.offsets[i]; k < pairs.offsets[i + 1]; ++k) {
            const Index j = pairs.neighbors[k];
            const Vec3 d = s.box.minimum_image(s.particles.position[i] - s.particles.position[j]);
            const double overlap = s.particles.radius[i] + s.particles.radius[j] - norm(d);
            if (overlap <= 0.0) continue;
            const Vec3 f = d * (kStiffness * overlap / norm(d));
            net[i] += f;
            net[j] -= f;
            force_sum += kStiffness * overlap;
            ++contacts;
        }
    }
    EXPECT_EQ(contacts, o.contacts);
    double net2 = 0.0;
    for (const Vec3& f : net) net2 += norm2(f);
    const double rms = std::sqrt(net2 / static_cast<double>(net.size()));
    std::printf("FIRE: %llu steps, RMS net force / mean contact force = %.3g\n",
                static_cast<unsigned long long>(r.steps),
                rms / (force_sum / static_cast<double>(contacts)));
    EXPECT_LE(rms, 1.01e-6 * force_sum / static_cast<double>(contacts));

    Simulation twin(start.particles, start.box, damped_linear(), params);
    twin.minimize(settings);
    EXPECT_EQ(twin.particles().position, sim.particles().position);
}

}  // namespace
}  // namespace jamdem
