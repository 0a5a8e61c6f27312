#include <gtest/gtest.h>

#include "jamdem/neighbor/pair_list.hpp"
#include "jamdem/protocol/bidisperse.hpp"

namespace jamdem {
namespace {

TEST(BidisperseCounts, MatchesTheTableOfThePhysicsNotes) {
    EXPECT_EQ(bidisperse_counts(6000, 0.15, 0.21).large, 75u);
    EXPECT_EQ(bidisperse_counts(6000, 0.15, 0.10).large, 177u);
    EXPECT_EQ(bidisperse_counts(6000, 0.22, 0.50).large, 63u);
    EXPECT_EQ(bidisperse_counts(6000, 0.40, 0.30).large, 780u);
    EXPECT_EQ(bidisperse_counts(6000, 1.0, 0.5).large, 6000u);
    EXPECT_EQ(bidisperse_counts(6000, 0.5, 1.0).small, 6000u);
    const BidisperseCounts c = bidisperse_counts(6000, 0.5, 0.5);
    EXPECT_EQ(c.large + c.small, 6000u);
    EXPECT_NEAR(c.x_small, 0.5, 1e-3);
}

TEST(Snapshot, IsOverlapFreeAtTheRequestedPackingFraction) {
    const Material material;
    const BidisperseCounts c = bidisperse_counts(2000, 0.2, 0.3);
    const auto kinds = bidisperse_kinds(c.large, c.small, 0.2, material);
    const Snapshot s = random_packing(kinds, 0.3, 1e-3, 42);
    ASSERT_EQ(s.particles.size(), 2000u);
    EXPECT_NEAR(solid_volume(s.particles) / s.box.volume(), 0.3, 1e-12);
    EXPECT_EQ(brute_force_pairs(s.particles, s.box, 0.0).pair_count(), 0u);
    for (const Vec3& v : s.particles.velocity) {
        EXPECT_LE(std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}), 1e-3);
    }
}

TEST(Snapshot, TooDenseStartIsAnInputErrorNamingTheKey) {
    const auto kinds = bidisperse_kinds(300, 0, 1.0, Material{});
    try {
        random_packing(kinds, 0.6, 0.0, 1, 2000);
        FAIL() << "placing 300 spheres at φ = 0.6 should fail";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("initial_phi"), std::string::npos);
    }
}

}  // namespace
}  // namespace jamdem
