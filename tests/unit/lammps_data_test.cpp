#include <gtest/gtest.h>

#include <numbers>

#include "jamdem/core/error.hpp"
#include "jamdem/io/lammps_data.hpp"
#include "jamdem/io/text_file.hpp"
#include "support/scenes.hpp"

namespace jamdem {
namespace {

const std::string kData = JAMDEM_TEST_DATA_DIR;

void expect_three_spheres(const Snapshot& s) {
    ASSERT_EQ(s.particles.size(), 3u);
    EXPECT_DOUBLE_EQ(s.box.lengths().x, 0.03);
    // File order kept; tags are ids − 1; types → species; box shifted to start at 0.
    EXPECT_EQ(s.particles.tag[0], 1u);
    EXPECT_EQ(s.particles.species[0], 1);
    EXPECT_DOUBLE_EQ(s.particles.radius[0], 0.00075);
    EXPECT_NEAR(s.particles.position[0].x, 0.01, 1e-15);
    EXPECT_NEAR(s.particles.position[1].x, 0.0005, 1e-15);
    EXPECT_DOUBLE_EQ(s.particles.velocity[1].y, 0.2);
    EXPECT_DOUBLE_EQ(s.particles.velocity[0].z, 0.5);
    const double mass = 2500.0 * 4.0 / 3.0 * std::numbers::pi * 0.0015 * 0.0015 * 0.0015;
    EXPECT_NEAR(1.0 / s.particles.inv_mass[2], mass, 1e-12 * mass);
}

TEST(LammpsData, ReadsAtomStyleSphereWithVelocities) {
    expect_three_spheres(read_lammps_data(kData + "/three_spheres.data"));
}

TEST(LammpsData, ReadsGzippedFiles) {
    expect_three_spheres(read_lammps_data(kData + "/three_spheres.data.gz"));
}

TEST(LammpsData, TruncatedFileNamesFileAndLine) {
    try {
        read_lammps_data(kData + "/truncated.data");
        FAIL() << "a truncated file must not load";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("truncated.data:"), std::string::npos) << message;
        EXPECT_NE(message.find("1 of 3 atoms"), std::string::npos) << message;
    }
}

TEST(LammpsData, MissingFileIsAnInputError) {
    EXPECT_THROW(read_lammps_data(kData + "/no_such_file.data"), InputError);
}

// What jamdem writes, read back: the same state to the last bit of position and velocity.
TEST(LammpsData, WrittenStateReadsBackExactly) {
    const Snapshot s = test::random_system(50, 0.3, 0.5, 0.4, 2);
    Snapshot moving = s;
    test::randomize_velocities(moving.particles, 0.1, 4);
    const std::string path = testing::TempDir() + "jamdem_written.data";
    write_atomically(path, lammps_data_text(moving, 7));
    const Snapshot back = read_lammps_data(path);
    ASSERT_EQ(back.particles.size(), moving.particles.size());
    EXPECT_EQ(back.box.lengths(), moving.box.lengths());
    for (std::size_t i = 0; i < back.particles.size(); ++i) {
        EXPECT_EQ(back.particles.position[i], moving.particles.position[i]);
        EXPECT_EQ(back.particles.velocity[i], moving.particles.velocity[i]);
        EXPECT_EQ(back.particles.radius[i], moving.particles.radius[i]);
        EXPECT_EQ(back.particles.species[i], moving.particles.species[i]);
        EXPECT_EQ(back.particles.tag[i], moving.particles.tag[i]);
        EXPECT_NEAR(back.particles.inv_mass[i], moving.particles.inv_mass[i],
                    1e-14 * moving.particles.inv_mass[i]);
    }
}

}  // namespace
}  // namespace jamdem
