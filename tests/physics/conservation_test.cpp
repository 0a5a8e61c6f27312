// Conservation laws of the integrator and the pair loop.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "jamdem/contact/regime.hpp"
#include "jamdem/core/flush_denormals.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "support/scenes.hpp"

namespace jamdem {
namespace {

TEST(Conservation, MomentumToRoundOffWithDashpotsOn) {
    Snapshot s = test::random_system(1000, 0.5, 0.5, 0.6, 21);
    test::randomize_velocities(s.particles, 0.05, 4);
    const Vec3 p0 = test::total_momentum(s.particles);
    double scale = 0.0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        scale += norm(s.particles.velocity[i]) / s.particles.inv_mass[i];
    }
    ContactModel model{LinearSpringDashpot{}, ContactTable(2, {1e5, 1.0})};
    Simulation sim(std::move(s.particles), s.box, model, {2e-7, 0.0, 1e-4});
    sim.run(300);
    ASSERT_GT(sim.observe().contacts, 100u);
    const Vec3 drift = test::total_momentum(sim.particles()) - p0;
    EXPECT_LT(norm(drift), 1e-13 * scale) << "relative drift " << norm(drift) / scale;
}

// FCC crystal compressed so that every nearest-neighbour contact persists while the particles
// vibrate: the linear springs never open, so the energy is smooth and velocity Verlet's
// fluctuation must scale as dt².
Simulation vibrating_crystal(double dt) {
    const int cells = 4;
    const double radius = 1.5e-3;
    const double nearest = 2.0 * radius * 0.99;
    const double a = nearest * std::sqrt(2.0);
    Snapshot crystal = test::fcc_crystal(cells, a, radius);
    Particles& p = crystal.particles;
    test::randomize_velocities(p, 0.3, 8);
    return Simulation(std::move(p), crystal.box,
                      {LinearSpringDashpot{}, ContactTable(1, {1e5, 0.0})}, {dt, 0.0, 2e-4});
}

double energy_fluctuation(double dt, double duration) {
    Simulation sim = vibrating_crystal(dt);
    auto energy = [&] {
        const Observables o = sim.observe();
        EXPECT_EQ(o.contacts, 6u * sim.particles().size()) << "a contact opened";
        return o.kinetic_energy + o.potential_energy;
    };
    const double e0 = energy();
    double worst = 0.0;
    const auto steps = static_cast<std::uint64_t>(std::llround(duration / dt));
    for (std::uint64_t s = 0; s < steps; ++s) {
        sim.step();
        worst = std::max(worst, std::abs(energy() - e0));
    }
    return worst / e0;
}

TEST(Conservation, EnergyFluctuationShrinksFourfoldPerHalvingOfDt) {
    const double m = 2000.0 * Particles::sphere_volume(1.5e-3);
    const double tc = std::numbers::pi * std::sqrt(0.5 * m / 1e5);
    const double duration = 20.0 * tc;
    const double coarse = energy_fluctuation(tc / 20.0, duration);
    const double medium = energy_fluctuation(tc / 40.0, duration);
    const double fine = energy_fluctuation(tc / 80.0, duration);
    std::printf("relative energy fluctuation: %.3e %.3e %.3e\n", coarse, medium, fine);
    EXPECT_LT(coarse, 1e-2);
    EXPECT_NEAR(coarse / medium, 4.0, 0.6);
    EXPECT_NEAR(medium / fine, 4.0, 0.6);
}

// One free sphere of mass m at x = 0.01 m moving at v0 = 0.1 m/s under a drag γ_b = 1 kg/s, with
// dt = dt_factor m / γ_b.
struct FreeSphere {
    static constexpr double kDrag = 1.0;
    static constexpr double kDensity = 2000.0;
    static constexpr double kRadius = 1.5e-3;
    double mass = kDensity * Particles::sphere_volume(kRadius);
    double dt;
    Simulation sim;
    explicit FreeSphere(double dt_factor)
        : dt(dt_factor * mass / kDrag),
          sim(one_sphere(), PeriodicBox({0.03, 0.03, 0.03}),
              {LinearSpringDashpot{}, ContactTable(1, {1e5, 0.0})}, {dt, kDrag, 1e-4}) {}
    static Particles one_sphere() {
        Particles p;
        p.add({0.01, 0.01, 0.01}, kRadius, kDensity, 0);
        p.velocity[0] = {0.1, 0, 0};
        return p;
    }
};

TEST(Conservation, DragAloneDecaysVelocityAtItsRate) {
    // The velocity must decay as exp(−γ_b t / m), to O(dt).
    FreeSphere s(1e-3);
    s.sim.run(1000);
    const double t = 1000 * s.dt;
    EXPECT_NEAR(s.sim.particles().velocity[0].x / 0.1, std::exp(-FreeSphere::kDrag * t / s.mass),
                1e-3);
}

TEST(Conservation, DragNeverLeavesASubnormalVelocity) {
    // After ~700 e-folds the velocity would fall below the normal doubles, where each operation
    // costs ~100 cycles. Flushed, the drag's last kicks round to zero and the velocity stops at
    // a normal ~1e-306 m/s; the sphere has travelled v0 m / γ_b, as the closed form says.
    FreeSphere s(0.05);
    s.sim.run(25000);  // ~870 e-folds
    const double v = s.sim.particles().velocity[0].x;
    EXPECT_LT(v, 1e-300);
    EXPECT_EQ(std::fpclassify(v) == FP_SUBNORMAL, !ScopedFlushDenormals::kFlushes) << v;
    EXPECT_NEAR((s.sim.particles().position[0].x - 0.01) / (0.1 * s.mass / FreeSphere::kDrag),
                1.0, 0.03);
}

}  // namespace
}  // namespace jamdem
