#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "jamdem/contact/regime.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/protocol/bidisperse.hpp"

namespace jamdem {
namespace {

std::vector<Vec3> compressed_positions(std::uint64_t seed) {
    const Material material;
    const BidisperseCounts c = bidisperse_counts(800, 0.3, 0.3);
    Snapshot s = random_packing(bidisperse_kinds(c.large, c.small, 0.3, material), 0.35, 0.01, seed);
    const auto masses = species_min_mass(s.particles, 2);
    const ContactModel model = make_contact_model(material, masses);
    const double dt = default_time_step(pair_regimes(model, masses, material.drag));
    Simulation sim(std::move(s.particles), s.box, model, {dt, material.drag, 0.3 * 0.3e-3});
    sim.run(3000, -2000.0);
    return sim.particles().position;
}

bool bit_identical(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(Determinism, SameSeedGivesBitIdenticalTrajectory) {
    const auto first = compressed_positions(5);
    EXPECT_TRUE(bit_identical(first, compressed_positions(5)));
    EXPECT_FALSE(bit_identical(first, compressed_positions(6)));
}

}  // namespace
}  // namespace jamdem
