// Two-sphere head-on collisions against the closed form of the linear spring-dashpot
// (unclipped) and against an in-test RK4 reference for the clipped law.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "jamdem/contact/regime.hpp"
#include "jamdem/dynamics/simulation.hpp"

namespace jamdem {
namespace {

constexpr double kStiffness = 1e5;
constexpr double kDensity = 2000.0;
constexpr double kLarge = 1.5e-3;
constexpr double kSmall = 0.75e-3;

struct CollisionResult {
    double contact_time = 0.0;
    double restitution = 0.0;
};

double reduced_mass() {
    const double m1 = kDensity * Particles::sphere_volume(kLarge);
    const double m2 = kDensity * Particles::sphere_volume(kSmall);
    return m1 * m2 / (m1 + m2);
}

// Head-on along x at approach speed v0; contact time counted from the first to the last step
// with overlap, interpolated linearly at both ends.
CollisionResult collide(const ContactLaw& law, double damping, double dt) {
    Particles p;
    const double v0 = 0.1;
    const double gap = 1e-6;
    p.add({0.01, 0.01, 0.01}, kLarge, kDensity, 0);
    p.add({0.01 + kLarge + kSmall + gap, 0.01, 0.01}, kSmall, kDensity, 1);
    const double m1 = 1.0 / p.inv_mass[0], m2 = 1.0 / p.inv_mass[1];
    p.velocity[0] = {v0 * m2 / (m1 + m2), 0, 0};
    p.velocity[1] = {-v0 * m1 / (m1 + m2), 0, 0};
    ContactModel model{law, ContactTable(2, {kStiffness, damping})};
    Simulation sim(std::move(p), PeriodicBox({0.03, 0.03, 0.03}), model, {dt, 0.0, 1e-4});

    // Indices follow the spatial sort; tags name the particles.
    auto large = [&] { return sim.particles().tag[0] == 0 ? 0 : 1; };
    auto overlap = [&] {
        const auto& q = sim.particles();
        const int a = large();
        return kLarge + kSmall - norm(sim.box().minimum_image(q.position[1 - a] - q.position[a]));
    };
    double previous = overlap();
    double start = -1.0, end = -1.0;
    for (int s = 0; s < 10000000 && end < 0.0; ++s) {
        sim.step();
        const double now = overlap();
        const double t = static_cast<double>(sim.step_count()) * dt;
        if (previous <= 0.0 && now > 0.0) start = t - dt * now / (now - previous);
        if (start >= 0.0 && previous > 0.0 && now <= 0.0) end = t - dt * now / (now - previous);
        previous = now;
    }
    const auto& q = sim.particles();
    return {end - start, (q.velocity[1 - large()].x - q.velocity[large()].x) / v0};
}

class LinearCollision : public ::testing::TestWithParam<double> {};

TEST_P(LinearCollision, MatchesClosedForm) {
    const double e = GetParam();
    const double m = reduced_mass();
    const double gamma = damping_for_restitution(e, m, kStiffness);
    const double eta = gamma / (2.0 * m);
    const double tc = std::numbers::pi / std::sqrt(kStiffness / m - eta * eta);
    ASSERT_NEAR(std::exp(-eta * tc), e, 1e-12);

    const CollisionResult r = collide(LinearSpringDashpot{}, gamma, tc / 2000.0);
    EXPECT_NEAR(r.contact_time / tc, 1.0, 2e-3);
    EXPECT_NEAR(r.restitution, e, 2e-3);
}

INSTANTIATE_TEST_SUITE_P(Restitutions, LinearCollision, ::testing::Values(0.95, 0.7, 0.4, 0.1));

// Reference: the relative coordinate α obeys m α'' = −f(α, α') while α > 0, integrated by RK4
// with a step 100× finer than the simulation's.
CollisionResult clipped_reference(double damping, double h) {
    const double m = reduced_mass();
    auto accel = [&](double a, double rate) {
        return -std::max(0.0, kStiffness * a + damping * rate) / m;
    };
    double a = 0.0, rate = 0.1, t = 0.0;
    while (true) {
        const double k1a = rate, k1v = accel(a, rate);
        const double k2a = rate + 0.5 * h * k1v, k2v = accel(a + 0.5 * h * k1a, k2a);
        const double k3a = rate + 0.5 * h * k2v, k3v = accel(a + 0.5 * h * k2a, k3a);
        const double k4a = rate + h * k3v, k4v = accel(a + h * k3a, k4a);
        const double next = a + h / 6.0 * (k1a + 2 * k2a + 2 * k3a + k4a);
        const double next_rate = rate + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
        if (t > 0.0 && next <= 0.0) {
            return {t + h * a / (a - next), -next_rate / 0.1};
        }
        a = next;
        rate = next_rate;
        t += h;
    }
}

TEST(ClippedCollision, MatchesReferenceAndIsMoreElastic) {
    const double m = reduced_mass();
    const double gamma = damping_for_restitution(0.3, m, kStiffness);
    const double tc = std::numbers::pi * std::sqrt(m / kStiffness);
    const CollisionResult ref = clipped_reference(gamma, tc / 200000.0);
    const CollisionResult sim = collide(LinearSpringDashpot{.clip_tensile = true}, gamma,
                                        tc / 2000.0);
    EXPECT_NEAR(sim.contact_time / ref.contact_time, 1.0, 2e-3);
    EXPECT_NEAR(sim.restitution, ref.restitution, 2e-3);
    EXPECT_GT(ref.restitution, 0.3 + 0.02) << "clipping should make the rebound more elastic";
}

TEST(HertzCollision, ElasticRestitutionIsOneAndContactTimeFollowsHertz) {
    // Undamped f = k α^{3/2}: energy conservation gives α_max = (5 m v0² / (4k))^{2/5} and
    // t_c = 2 (α_max / v0) ∫₀¹ dx / √(1 − x^{5/2}), the integral being (2/5) B(2/5, 1/2).
    const double m = reduced_mass();
    const double k = 1e8;
    const double v0 = 0.1;
    const double integral = 0.4 * std::tgamma(0.4) * std::sqrt(std::numbers::pi) / std::tgamma(0.9);
    const double alpha_max = std::pow(5.0 * m * v0 * v0 / (4.0 * k), 0.4);
    const double tc = 2.0 * alpha_max / v0 * integral;

    Particles p;
    p.add({0.01, 0.01, 0.01}, kLarge, kDensity, 0);
    p.add({0.01 + kLarge + kSmall + 1e-7, 0.01, 0.01}, kSmall, kDensity, 1);
    const double m1 = 1.0 / p.inv_mass[0], m2 = 1.0 / p.inv_mass[1];
    p.velocity[0] = {v0 * m2 / (m1 + m2), 0, 0};
    p.velocity[1] = {-v0 * m1 / (m1 + m2), 0, 0};
    const double dt = tc / 4000.0;
    Simulation sim(std::move(p), PeriodicBox({0.03, 0.03, 0.03}),
                   {Hertz{}, ContactTable(2, {k, 0.0})}, {dt, 0.0, 1e-4});
    std::uint64_t in_contact = 0;
    while (in_contact == 0 || sim.observe().contacts > 0) {
        sim.step();
        if (sim.observe().contacts > 0) ++in_contact;
        ASSERT_LT(sim.step_count(), 100000u);
    }
    const auto& q = sim.particles();
    const int a = q.tag[0] == 0 ? 0 : 1;
    EXPECT_NEAR((q.velocity[1 - a].x - q.velocity[a].x) / v0, 1.0, 1e-4);
    EXPECT_NEAR(static_cast<double>(in_contact) * dt / tc, 1.0, 2e-3);
}

}  // namespace
}  // namespace jamdem
