// The protocol end to end on small systems: jamming of a monodisperse packing (damped DEM and
// energy minimisation; the cli tests run the default DEM with FIRE), config round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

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
        method = "damped"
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
    const BranchAnalysis& b = outcome.branch;
    ASSERT_EQ(b.status, JammingStatus::found);
    std::printf("monodisperse N = 500: φ_J = %.4f ± %.4f (pressure fit %.4f), Z* = %.3f\n",
                b.phi_j, b.phi_j_resolution, b.phi_j_pressure, b.z_network);
    EXPECT_GT(b.phi_j, 0.62);
    EXPECT_LT(b.phi_j, 0.67);
    EXPECT_NEAR(b.phi_j_pressure, b.phi_j, 0.01);
    // The non-rattler fraction jumps from 0 to nearly 1; Z* is at least isostatic (6).
    for (const StaticState& s : outcome.states) {
        if (s.phi < b.phi_j) {
            EXPECT_EQ(s.n_large, 0.0) << "φ = " << s.phi;
        }
        if (s.phi > b.phi_j + 0.01) {
            EXPECT_GT(s.n_large, 0.9) << "φ = " << s.phi;
        }
        if (s.n_large > 0.0) {
            EXPECT_GE(s.z_network, 6.0) << "φ = " << s.phi;
        }
    }
    EXPECT_TRUE(fs::exists(dir / "summary.json"));
    fs::remove_all(dir);
}

// The second protocol: quasistatic jumps with FIRE minimisation. Minimised states are exactly
// force-balanced, so the network just above φ_J is isostatic: Z* → 2d = 6 (minus the d
// global translations of a periodic system, 6/N_nr). The way up goes in coarser jumps.
TEST(Run, EnergyMinimisationJamsIsostatically) {
    const fs::path dir = fs::temp_directory_path() / "jamdem_run_test_fire";
    fs::remove_all(dir);
    const RunConfig config = parse_config(R"(
        [system]
        particles = 500
        seed = 3
        [protocol]
        kind = "quasistatic"
        phi_max = 0.70
        phi_end = 0.62
        delta_phi = 0.002
        compression_delta_phi = 0.01
        [relaxation]
        method = "fire"
        [output]
        snapshot_every = 0
    )", "test", {"output.directory=" + dir.string()});
    const RunOutcome outcome = execute_run(config);
    // One time-series row per jump: (0.70 − 0.30) / 0.01 up, (0.70 − 0.62) / 0.002 down.
    std::ifstream series(dir / "timeseries.csv");
    std::string line;
    std::getline(series, line);
    int up = 0, down = 0;
    while (std::getline(series, line)) {
        const std::string phase = line.substr(line.find(',', line.find(',') + 1) + 1, 1);
        up += phase == "0";
        down += phase == "2";
    }
    EXPECT_EQ(up, 40);
    EXPECT_EQ(down, 40);
    const BranchAnalysis& b = outcome.branch;
    ASSERT_EQ(b.status, JammingStatus::found);
    std::printf("FIRE, N = 500: φ_J = %.4f ± %.4f (pressure fit %.4f), Z* = %.3f\n", b.phi_j,
                b.phi_j_resolution, b.phi_j_pressure, b.z_network);
    EXPECT_GT(b.phi_j, 0.62);
    EXPECT_LT(b.phi_j, 0.67);
    EXPECT_NEAR(b.phi_j_pressure, b.phi_j, 0.003);
    for (const StaticState& s : outcome.states) {
        EXPECT_TRUE(s.converged) << "φ = " << s.phi;
        EXPECT_EQ(s.kinetic_energy, 0.0);
        if (s.n_large > 0.0) {
            const double network = s.n_large * 500.0;
            EXPECT_GE(s.z_network, 6.0 - 6.0 / network - 1e-12) << "φ = " << s.phi;
        }
    }
    // The loosest jammed state lies within Δφ = 0.002 of φ_J, where Z* − 6 ≈ 8.4 √(φ − φ_J)
    // (O'Hern et al. 2003, 3D): nearly isostatic.
    EXPECT_LT(b.z_network, 6.0 + 8.4 * std::sqrt(0.002));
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
    EXPECT_NE(message("[protocol]\ncompression_delta_phi = 0.2\n")
                  .find("protocol.compression_delta_phi = 0.2 is outside the allowed range [0, 0.1]"),
              std::string::npos);
    EXPECT_NE(message("[material]\nstiffness = -1\n").find("material.stiffness"),
              std::string::npos);
    EXPECT_NE(message("[materials]\n").find("[materials] is not a known section"),
              std::string::npos);
    EXPECT_NE(message("[system\n").find("bad.toml:1"), std::string::npos);
    // Adaptive decompression: a coarse spacing that is a multiple of delta_phi, quasistatic only.
    EXPECT_NE(message("[protocol]\nkind = \"quasistatic\"\ndelta_phi = 0.002\ncoarse_delta_phi = 0.005\n")
                  .find("protocol.coarse_delta_phi = 0.005 must be 0 or a multiple ≥ 2 of "
                        "protocol.delta_phi = 0.002"),
              std::string::npos);
    EXPECT_NE(message("[protocol]\ndelta_phi = 0.002\ncoarse_delta_phi = 0.01\n")
                  .find("protocol.coarse_delta_phi needs protocol.kind = \"quasistatic\""),
              std::string::npos);
    EXPECT_EQ(message("[protocol]\nkind = \"quasistatic\"\ndelta_phi = 0.002\ncoarse_delta_phi = 0.01\n"),
              "no error");
    EXPECT_NE(message("[protocol]\ncompression_force_ratio = 1\n")
                  .find("protocol.compression_force_ratio = 1 is outside the allowed range [0, 1)"),
              std::string::npos);
}

TEST(Config, UnstableTimeStepIsRefusedAtResolution) {
    const RunConfig c = parse_config("[dynamics]\ntime_step = 2e-5\n", "test");
    EXPECT_THROW(resolve_run(c), InputError);
}

}  // namespace
}  // namespace jamdem
