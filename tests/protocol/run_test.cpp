// The protocol end to end on small systems: jamming of a monodisperse packing, config round trip.
#include <gtest/gtest.h>

#include <filesystem>

#include "jamdem/io/config.hpp"
#include "jamdem/protocol/run.hpp"

namespace jamdem {
namespace {

namespace fs = std::filesystem;

RunConfig small_monodisperse(const std::string& directory) {
    return parse_config(R"(
        [system]
        particles = 500
        seed = 3
        [protocol]
        compression_rate = 1e-2
        decompression_rate = 1e-3
        phi_max = 0.75
        phi_end = 0.60
        delta_phi = 0.004
        [relaxation]
        max_steps = 100000
        [output]
        snapshot_every = 0
    )", "test", {"output.directory=" + directory});
}

TEST(Run, MonodisperseBranchJamsNearPointSixFour) {
    const fs::path dir = fs::temp_directory_path() / "jamdem_run_test_jam";
    fs::remove_all(dir);
    const RunOutcome outcome = execute_run(small_monodisperse(dir.string()));
    ASSERT_GE(outcome.states.size(), 30u);
    // Highest φ without contacts and lowest φ with a network bracket φ_J.
    double lowest_jammed = 1.0, highest_free = 0.0;
    for (const StaticState& s : outcome.states) {
        if (s.contact_number > 4.0) lowest_jammed = std::min(lowest_jammed, s.phi);
        if (s.contact_number < 0.1) highest_free = std::max(highest_free, s.phi);
    }
    std::printf("monodisperse N = 500: jammed down to φ = %.4f, free from φ = %.4f\n",
                lowest_jammed, highest_free);
    EXPECT_GT(lowest_jammed, 0.62);
    EXPECT_LT(lowest_jammed, 0.67);
    EXPECT_LT(highest_free, lowest_jammed);
    EXPECT_GT(highest_free, lowest_jammed - 0.01) << "the drop should be a jump";
    // Above jamming: the mean contact number of a frictionless packing exceeds 6 (isostatic).
    EXPECT_GT(outcome.states.front().contact_number, 6.0);
    EXPECT_TRUE(fs::exists(dir / "summary.json"));
    fs::remove_all(dir);
}

TEST(Config, ResolvedTomlRoundTrips) {
    RunConfig c = parse_config("[system]\nsize_ratio = 0.15\nx_small = 0.1\n[material]\n"
                               "restitution = 0.5\nlaw = \"hertz\"\n[protocol]\nramp = \"cosine\"\n",
                               "test");
    EXPECT_EQ(to_toml(parse_config(to_toml(c), "round trip")), to_toml(c));
    EXPECT_EQ(parse_config(to_toml(c), "round trip").system.size_ratio, 0.15);
}

TEST(Config, ErrorsNameTheKeyAndRange) {
    auto message = [](const std::string& text) {
        try {
            parse_config(text, "bad.toml");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("[system]\nsize_ratio = 0\n").find("system.size_ratio"), std::string::npos);
    EXPECT_NE(message("[system]\nsize_ratio = 1.5\n").find("(0, 1]"), std::string::npos);
    EXPECT_NE(message("[system]\nx_small = -0.1\n").find("[0, 1]"), std::string::npos);
    EXPECT_NE(message("[system]\nparticles = 1\n").find("system.particles"), std::string::npos);
    EXPECT_NE(message("[system]\nsizeratio = 0.5\n").find("system.sizeratio is not a known key"),
              std::string::npos);
    EXPECT_NE(message("[protocol]\nphi_max = 0.2\n").find("protocol.phi_max"), std::string::npos);
    EXPECT_NE(message("[material]\nstiffness = -1\n").find("material.stiffness"),
              std::string::npos);
    EXPECT_NE(message("[materials]\n").find("[materials] is not a known section"),
              std::string::npos);
    EXPECT_NE(message("[system\n").find("bad.toml:1"), std::string::npos);
}

TEST(Config, UnstableTimeStepIsRefusedAtResolution) {
    const RunConfig c = parse_config("[dynamics]\ntime_step = 2e-5\n", "test");
    EXPECT_THROW(resolve_run(c), InputError);
}

}  // namespace
}  // namespace jamdem
