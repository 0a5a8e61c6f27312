#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "jamdem/contact/regime.hpp"
#include "jamdem/protocol/bidisperse.hpp"

namespace jamdem {
namespace {

std::vector<double> paper_masses(double size_ratio) {
    const double m_large = 2000.0 * Particles::sphere_volume(1.5e-3);
    return {m_large, m_large * std::pow(size_ratio, 3)};
}

std::vector<PairRegime> paper_regimes(double size_ratio, const Material& material = {}) {
    const auto masses = paper_masses(size_ratio);
    return pair_regimes(make_contact_model(material, masses), masses, material.drag);
}

TEST(Regime, PaperLargeLargePairIsUnderdampedWithRestitutionNearQuarter) {
    const auto rows = paper_regimes(0.15);
    ASSERT_EQ(rows.size(), 3u);  // LL, LS, SS
    const PairRegime& ll = rows[0];
    EXPECT_FALSE(ll.overdamped);
    // Closed form with m = m_L / 2, k = 1e5, γ = 1 (physics-notes.md: e ≈ 0.23).
    const double m = 0.5 * paper_masses(1.0)[0];
    const double eta = 1.0 / (2.0 * m);
    const double tc = std::numbers::pi / std::sqrt(1e5 / m - eta * eta);
    EXPECT_DOUBLE_EQ(ll.contact_time, tc);
    EXPECT_NEAR(ll.restitution, std::exp(-eta * tc), 1e-14);
    EXPECT_NEAR(ll.restitution, 0.233, 0.001);
}

// With the paper's SI values the small-small pair is overdamped below δ ≈ 0.56 and the
// large-small pair below δ ≈ 0.46 (at δ = 0.5 it is at 0.89 of critical).
TEST(Regime, EveryPairWithASmallParticleIsOverdampedForSizeRatioBelowPoint46) {
    EXPECT_TRUE(paper_regimes(0.5)[2].overdamped);
    EXPECT_FALSE(paper_regimes(0.5)[1].overdamped);
    EXPECT_NEAR(paper_regimes(0.5)[1].damping / paper_regimes(0.5)[1].critical_damping, 0.89, 0.01);
    for (double size_ratio : {0.45, 0.3, 0.15}) {
        const auto rows = paper_regimes(size_ratio);
        EXPECT_TRUE(rows[1].overdamped) << "LS at δ = " << size_ratio;
        EXPECT_TRUE(rows[2].overdamped) << "SS at δ = " << size_ratio;
        EXPECT_EQ(rows[2].contact_time, rows[2].undamped_half_period);
    }
    // Small-small at δ = 0.15 is about 7× critical.
    EXPECT_NEAR(paper_regimes(0.15)[2].damping / paper_regimes(0.15)[2].critical_damping, 7.0,
                0.3);
    EXPECT_FALSE(paper_regimes(0.7)[2].overdamped);
}

TEST(Regime, DefaultTimeStepMatchesThePeerScriptsForTheBenchmarkCases) {
    // bench/peers/lammps/bench.sh: dt = t_c/50 of the smallest pair, undamped if overdamped.
    EXPECT_NEAR(default_time_step(paper_regimes(0.15)) / 4.340082e-08, 1.0, 1e-6);
    EXPECT_NEAR(default_time_step(paper_regimes(0.5)) / 2.641290e-07, 1.0, 1e-6);
    const auto masses = paper_masses(1.0);
    const auto mono = pair_regimes(make_contact_model({}, {masses[0]}), {masses[0]}, 1.0);
    EXPECT_NEAR(default_time_step(mono) / 8.234147e-07, 1.0, 1e-6);
}

TEST(Regime, TimeStepCheckRefusesUnstableSteps) {
    const auto rows = paper_regimes(0.15);
    const double limit = max_stable_time_step(rows);
    EXPECT_GT(limit, default_time_step(rows));
    EXPECT_NO_THROW(check_time_step(default_time_step(rows), rows, "time_step"));
    EXPECT_THROW(check_time_step(1.01 * limit, rows, "time_step"), InputError);
    EXPECT_THROW(check_time_step(-1e-9, rows, "time_step"), InputError);
    // 1e-6 s is above the δ = 0.15 limit (the small-small contact time is ~1e-6 s): refused,
    // with a message naming the key.
    ASSERT_GT(1e-6, limit);
    try {
        check_time_step(1e-6, rows, "dynamics.time_step");
        FAIL() << "a time step above the stability limit was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("dynamics.time_step"), std::string::npos);
    }
}

TEST(Regime, StabilityLimitIsWhereTheDampedOscillatorMapLosesStability) {
    // Integrate one damped pair with velocity Verlet just below and above the limit.
    const auto rows = paper_regimes(0.15);
    const PairRegime& ss = rows[2];
    const double omega2 = ss.stiffness / ss.reduced_mass;
    const double b = ss.damping / ss.reduced_mass + 1.0 / (2.0 * ss.reduced_mass);
    auto grows = [&](double dt) {
        double x = 1.0, v = 0.0, a = -omega2 * x;
        for (int n = 0; n < 20000; ++n) {
            v += 0.5 * dt * a;
            x += dt * v;
            a = -omega2 * x - b * v;
            v += 0.5 * dt * a;
        }
        return std::abs(x) > 1.0;
    };
    EXPECT_FALSE(grows(0.99 * ss.stability_limit));
    EXPECT_TRUE(grows(1.01 * ss.stability_limit));
}

TEST(Regime, DampingFromRestitutionRoundTrips) {
    Material material;
    material.restitution = 0.6;
    const auto rows = paper_regimes(0.3, material);
    for (const auto& r : rows) {
        EXPECT_FALSE(r.overdamped);
        EXPECT_NEAR(r.restitution, 0.6, 1e-12);
    }
    EXPECT_THROW(damping_for_restitution(0.0, 1.0, 1.0), InputError);
    EXPECT_THROW(damping_for_restitution(1.2, 1.0, 1.0), InputError);
    EXPECT_EQ(damping_for_restitution(1.0, 1.0, 1.0), 0.0);
}

}  // namespace
}  // namespace jamdem
