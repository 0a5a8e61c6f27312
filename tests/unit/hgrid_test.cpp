#include <gtest/gtest.h>

#include <span>
#include <string>

#include "jamdem/core/rng.hpp"
#include "jamdem/neighbor/hgrid.hpp"
#include "jamdem/neighbor/verlet_list.hpp"
#include "support/scenes.hpp"

namespace jamdem {
namespace {

struct GridCase {
    double size_ratio;
    double x_small;
    std::size_t particles;  // enough for a few large spheres and a box > 2 (2 r_L + skin)
};

// Every listed pair's image code must give the minimum-image separation.
void expect_images_are_minimum(const PairList& list, const Particles& p, const PeriodicBox& box) {
    ASSERT_EQ(list.image.size(), list.neighbors.size());
    const auto shift = image_shifts(box);
    for (Index i = 0; i + 1 < list.offsets.size(); ++i) {
        for (Index k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const Index j = list.neighbors[k];
            const Vec3 raw = p.position[i] - p.position[j];
            const Vec3 expected = box.minimum_image(raw);
            const Vec3 got = raw + shift[list.image[k]];
            ASSERT_LT(norm(got - expected), 1e-15) << "pair " << i << "-" << j;
        }
    }
}

class HgridVersusBruteForce : public ::testing::TestWithParam<GridCase> {};

TEST_P(HgridVersusBruteForce, SamePairs) {
    const auto [size_ratio, x_small, particles] = GetParam();
    Snapshot s = test::random_system(particles, size_ratio, x_small, 0.45, 7);
    const double skin = 0.4 * size_ratio * 1.5e-3;
    HierarchicalGrid grid;
    PairList list;
    grid.build(s.particles, s.box, skin, list);
    const auto expected = sorted_pairs(brute_force_pairs(s.particles, s.box, skin));
    ASSERT_GT(2 * expected.size(), s.particles.size()) << "too few pairs to test anything";
    EXPECT_EQ(sorted_pairs(list), expected);
    EXPECT_EQ(list.pair_count(), expected.size()) << "a pair was listed twice";
    expect_images_are_minimum(list, s.particles, s.box);
    if (size_ratio < 0.5 && x_small > 0.0) {
        EXPECT_EQ(grid.levels().size(), 2u);
    }
}

INSTANTIATE_TEST_SUITE_P(
    SizeRatiosAndConcentrations, HgridVersusBruteForce,
    ::testing::Values(GridCase{1.0, 0.0, 1500}, GridCase{0.5, 0.1, 1500},
                      GridCase{0.5, 0.5, 1500}, GridCase{0.5, 0.9, 3000},
                      GridCase{0.2, 0.1, 1500}, GridCase{0.2, 0.5, 3000},
                      GridCase{0.2, 0.9, 6000}, GridCase{0.1, 0.1, 3000},
                      GridCase{0.1, 0.5, 6000}, GridCase{0.1, 0.9, 9000}),
    [](const auto& param_info) {
        const GridCase& c = param_info.param;
        return "delta" + std::to_string(static_cast<int>(c.size_ratio * 100)) + "_xs" +
               std::to_string(static_cast<int>(c.x_small * 100));
    });

TEST(Hgrid, PolydisperseMatchesBruteForce) {
    Snapshot s = test::random_system(2000, 0.1, 0.0, 0.5, 11, /*polydisperse=*/true);
    const double skin = 0.05 * 1.5e-3;
    HierarchicalGrid grid;
    PairList list;
    grid.build(s.particles, s.box, skin, list);
    EXPECT_GE(grid.levels().size(), 3u);
    EXPECT_EQ(sorted_pairs(list), sorted_pairs(brute_force_pairs(s.particles, s.box, skin)));
}

TEST(Hgrid, PairsAcrossEveryBoundary) {
    // Particles hugging the faces, edges and corners pair only through periodic images.
    const PeriodicBox box({0.02, 0.02, 0.02});
    Particles p;
    const double r = 1e-3, eps = 1e-4;
    for (double x : {eps, 0.02 - eps}) {
        for (double y : {eps, 0.02 - eps}) {
            for (double z : {eps, 0.02 - eps}) p.add({x, y, z}, r, 2000, 0);
        }
    }
    HierarchicalGrid grid;
    PairList list;
    grid.build(p, box, 1e-4, list);
    // All 8 corner particles are mutually within 2 eps per axis through the images: 28 pairs.
    EXPECT_EQ(list.pair_count(), 28u);
    EXPECT_EQ(sorted_pairs(list), sorted_pairs(brute_force_pairs(p, box, 1e-4)));
    expect_images_are_minimum(list, p, box);
}

TEST(Hgrid, TinyBoxWithFewCellsPerSide) {
    // 1-2 cells per side on the coarse level: every distinct cell must be visited once.
    Snapshot s = test::random_system(60, 0.3, 0.3, 0.3, 3);
    const double skin = 0.1e-3;
    HierarchicalGrid grid;
    PairList list;
    grid.build(s.particles, s.box, skin, list);
    EXPECT_LE(grid.levels().back().cells[0], 2);
    const auto expected = sorted_pairs(brute_force_pairs(s.particles, s.box, skin));
    EXPECT_EQ(sorted_pairs(list), expected);
    EXPECT_EQ(list.pair_count(), expected.size());
}

// Spheres of 1 µm and 10 µm in a 1 m box would need 10^17 cells of their size: the grid
// coarsens to a bounded number of cells and still finds exactly the brute-force pairs.
TEST(Hgrid, DiluteBoxGetsBoundedCellsAndTheSamePairs) {
    const PeriodicBox box({1.0, 1.0, 1.0});
    Particles p;
    Rng rng(3);
    for (int i = 0; i < 400; ++i) {
        const Vec3 r{rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)};
        p.add(r, i % 2 == 0 ? 1e-6 : 1e-5, 2000, static_cast<Species>(i % 2));
        if (i % 4 == 0) p.add(box.wrap(r + Vec3{1e-5, 0, 0}), 1e-5, 2000, 1);  // an overlapping pair
    }
    HierarchicalGrid grid;
    PairList list;
    grid.build(p, box, 0.0, list);
    double cells = 0;
    for (const auto& level : grid.levels()) {
        cells += double(level.cells[0]) * level.cells[1] * level.cells[2];
    }
    EXPECT_LE(cells, double(1 << 24));
    const auto expected = sorted_pairs(brute_force_pairs(p, box, 0.0));
    EXPECT_GT(expected.size(), 0u);
    EXPECT_EQ(sorted_pairs(list), expected);
}

TEST(Hgrid, RefusesBoxTooSmallForMinimumImage) {
    const PeriodicBox box({0.005, 0.005, 0.005});
    Particles p;
    p.add({0.001, 0.001, 0.001}, 1.5e-3, 2000, 0);
    p.add({0.004, 0.004, 0.004}, 1.5e-3, 2000, 0);
    HierarchicalGrid grid;
    PairList list;
    EXPECT_THROW(grid.build(p, box, 1e-4, list), InputError);
}

// Under affine compression alone no particle moves in fractional coordinates, so only the
// shrinking of gaps can invalidate the list: the easy bug is a trigger that never fires.
TEST(VerletList, AffineCompressionTriggersRebuildBeforeAContactIsMissed) {
    Snapshot s = test::random_system(1200, 0.2, 0.5, 0.5, 5);
    const double skin = 0.2 * 0.2 * 1.5e-3;
    VerletList verlet(skin);
    verlet.rebuild(s.particles, s.box);
    int steps_without_rebuild = 0;
    for (int step = 0; step < 2000; ++step) {
        deform_affinely(s.box, s.particles.position, 0.9999);
        if (!verlet.refresh(s.particles, s.box)) break;
        const auto contacts = sorted_pairs(brute_force_pairs(s.particles, s.box, 0.0));
        const auto listed = sorted_pairs(verlet.pairs());
        ASSERT_TRUE(std::includes(listed.begin(), listed.end(), contacts.begin(), contacts.end()))
            << "contact missing after " << step + 1 << " compression steps without a rebuild";
        ++steps_without_rebuild;
    }
    EXPECT_GT(steps_without_rebuild, 0);
    EXPECT_LT(steps_without_rebuild, 2000) << "pure compression never asked for a rebuild";
    EXPECT_GT(verlet.refilter_count(), verlet.rebuild_count())
        << "the inner list was never refiltered from the outer one";
}

// Both levels at work: the force loop's list must hold every contact (brute-force twin) and
// no pair beyond the skin, while particles diffuse and the box shrinks.
TEST(VerletList, ListStaysCompleteWhileParticlesMoveAndBoxShrinks) {
    Snapshot s = test::random_system(800, 0.5, 0.5, 0.5, 9);
    const double skin = 0.25 * 1.5e-3;
    VerletList verlet(skin);
    verlet.rebuild(s.particles, s.box);
    Rng rng(2);
    for (int step = 0; step < 200; ++step) {
        for (auto& r : s.particles.position) {
            r += Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)} * 2e-5;
        }
        deform_affinely(s.box, s.particles.position, 0.99995);
        if (!verlet.refresh(s.particles, s.box)) {
            for (auto& r : s.particles.position) r = s.box.wrap(r);
            verlet.rebuild(s.particles, s.box);
        }
        Particles wrapped = s.particles;
        for (auto& r : wrapped.position) r = s.box.wrap(r);
        const auto contacts = sorted_pairs(brute_force_pairs(wrapped, s.box, 0.0));
        const auto within_skin = sorted_pairs(brute_force_pairs(wrapped, s.box, skin));
        const auto listed = sorted_pairs(verlet.pairs());
        ASSERT_TRUE(std::includes(listed.begin(), listed.end(), contacts.begin(), contacts.end()))
            << "step " << step;
        ASSERT_TRUE(std::includes(within_skin.begin(), within_skin.end(), listed.begin(),
                                  listed.end()))
            << "step " << step << ": a listed pair is farther apart than the skin";
    }
    EXPECT_GT(verlet.rebuild_count(), 1u);
    EXPECT_GT(verlet.refilter_count(), verlet.rebuild_count());
}

// A list update shared out over threads (rows of consecutive ranges found apart, then joined)
// must give the lists of the update on one thread bit for bit, pair order and image codes
// included: the force loop's sum order, and so every result, follows them. Splits into 1, 2, 3
// and 7 ranges (one of them empty), for a rebuild and for a refilter.
void expect_same_list(const PairList& got, const PairList& expected, const std::string& what) {
    EXPECT_EQ(got.offsets, expected.offsets) << what;
    EXPECT_EQ(got.neighbors, expected.neighbors) << what;
    EXPECT_EQ(got.image, expected.image) << what;
}

TEST(VerletList, UpdateSharedOutOverRangesGivesTheOneThreadListsExactly) {
    Snapshot s = test::random_system(2000, 0.5, 0.3, 0.5, 4);
    const double skin = 0.5 * 0.5 * 1.5e-3;
    VerletList whole(skin);
    whole.rebuild(s.particles, s.box);
    Rng rng(8);
    Particles moved = s.particles;
    for (auto& r : moved.position) {  // by up to a quarter of the skin: a refilter, no rebuild
        r += Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)} * (0.15 * skin);
    }
    ASSERT_EQ(whole.update_needed(moved, s.box), ListUpdate::refilter);
    VerletList refiltered = whole;
    ASSERT_TRUE(refiltered.refresh(moved, s.box));
    const auto n = static_cast<Index>(s.particles.size());
    const std::vector<std::vector<Index>> splits{
        {0, n}, {0, n / 2, n}, {0, 1, n / 3, n}, {0, 100, 100, 700, 701, 1500, 1999, n}};
    for (const std::vector<Index>& cuts : splits) {
        const std::string what = std::to_string(cuts.size() - 1) + " ranges";
        // The first range into the lists themselves, each later one into its own rows.
        std::vector<VerletList::Rows> rows(cuts.size() - 1);
        auto apart = [&](std::size_t r) { return r == 0 ? nullptr : &rows[r]; };
        const std::span<const VerletList::Rows> later(rows.data() + 1, rows.size() - 1);
        VerletList split(skin);
        split.begin_update(ListUpdate::rebuild, s.particles, s.box);
        for (std::size_t r = 0; r + 1 < cuts.size(); ++r) {
            split.update_rows(ListUpdate::rebuild, s.particles, s.box, {cuts[r], cuts[r + 1]},
                              apart(r));
        }
        split.finish_update(ListUpdate::rebuild, later, s.particles, s.box);
        expect_same_list(split.outer_pairs(), whole.outer_pairs(), what + ", rebuild, outer");
        expect_same_list(split.pairs(), whole.pairs(), what + ", rebuild, inner");
        EXPECT_EQ(split.rebuild_count(), 1u);

        ASSERT_EQ(split.update_needed(moved, s.box), ListUpdate::refilter);
        split.begin_update(ListUpdate::refilter, moved, s.box);
        for (std::size_t r = 0; r + 1 < cuts.size(); ++r) {
            split.update_rows(ListUpdate::refilter, moved, s.box, {cuts[r], cuts[r + 1]},
                              apart(r));
        }
        split.finish_update(ListUpdate::refilter, later, moved, s.box);
        expect_same_list(split.pairs(), refiltered.pairs(), what + ", refilter");
        EXPECT_EQ(split.update_needed(moved, s.box), ListUpdate::none) << what;
    }
}

}  // namespace
}  // namespace jamdem
