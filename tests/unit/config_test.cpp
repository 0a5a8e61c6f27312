// The config schema: every key reaches its member and the printer, every enum name parses to a
// value of its own and back, the sweep section has the run sections' type checks.
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "jamdem/core/error.hpp"
#include "jamdem/io/config.hpp"

namespace jamdem {
namespace {

std::string error_of(const std::function<void()>& parse) {
    try {
        parse();
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

// One assignment per key, each to a value other than its default.
const std::vector<std::string> kEveryKey = {
    "system.particles=300", "system.large_particles=100", "system.size_ratio=0.5",
    "system.x_small=0.25", "system.seed=7",
    "material.large_radius=2e-3", "material.density=2500.0", "material.law=\"hertz\"",
    "material.clip_tensile=true", "material.stiffness=2e5", "material.damping=0.5",
    "material.restitution=0.5", "material.drag=0.25", "material.hertz_reference_overlap=2e-5",
    "dynamics.time_step=1e-6", "dynamics.skin=1e-4", "dynamics.threads=2",
    "protocol.kind=\"quasistatic\"", "protocol.initial_phi=0.25", "protocol.initial_speed=0.02",
    "protocol.phi_max=0.8", "protocol.compression_rate=0.01", "protocol.ramp=\"cosine\"",
    "protocol.decompression_rate=0.001", "protocol.phi_end=0.6", "protocol.delta_phi=0.004",
    "protocol.compression_delta_phi=0.01",
    "relaxation.method=\"damped\"", "relaxation.kinetic_ratio=1e-5", "relaxation.force_ratio=1e-3",
    "relaxation.kinetic_floor=1e-15", "relaxation.potential_floor=1e-15",
    "relaxation.max_steps=1000", "relaxation.check_every=50",
    "health.max_relative_overlap=0.5", "health.check_every=500",
    "output.directory=\"elsewhere\"", "output.timeseries_every=100",
    "output.checkpoint_every=1000", "output.snapshot_every=0", "output.threads=1",
};

TEST(Config, EachKeyReachesItsMemberAndThePrinter) {
    const std::string defaults = to_toml(parse_config("", "test"));
    std::set<std::string> printed;
    for (const std::string& assignment : kEveryKey) {
        const std::string changed = to_toml(parse_config("", "test", {assignment}));
        EXPECT_NE(changed, defaults) << assignment << " does not reach the printed config";
        printed.insert(changed);
    }
    EXPECT_EQ(printed.size(), kEveryKey.size()) << "two keys write the same member";
    // All at once, through the printer and back.
    const RunConfig all = parse_config("", "test", kEveryKey);
    EXPECT_EQ(to_toml(parse_config(to_toml(all), "round trip")), to_toml(all));
    EXPECT_EQ(all.material.law, LawKind::hertz);
    EXPECT_EQ(all.protocol.ramp, Ramp::cosine);
    EXPECT_EQ(all.relaxation.method, RelaxationMethod::damped);
    EXPECT_EQ(all.system.large_particles, 100u);
    EXPECT_EQ(*all.material.restitution, 0.5);
    EXPECT_EQ(all.output.directory, "elsewhere");
}

TEST(Config, TheKeyTableListsEveryKeyWithItsDefault) {
    const std::string table = key_table_markdown();
    for (const std::string& assignment : kEveryKey) {
        const std::string key = assignment.substr(0, assignment.find('='));
        EXPECT_NE(table.find("| `" + key + "` |"), std::string::npos) << key;
    }
    EXPECT_NE(table.find("| `system.particles` | 6000 | [2, 1e8] |"), std::string::npos) << table;
    EXPECT_NE(table.find("| `system.size_ratio` | 1 | (0, 1] |"), std::string::npos);
    EXPECT_NE(table.find("| `material.restitution` | unset | (0, 1] |"), std::string::npos);
    EXPECT_NE(table.find("| `material.law` | \"linear\" | \"linear\", \"hertz\" |"),
              std::string::npos);
    EXPECT_NE(table.find("| `protocol.phi_max` | 0.85 | (φ_0, 1) |"), std::string::npos);
}

TEST(Config, EveryEnumNameParsesToAValueOfItsOwn) {
    EXPECT_EQ(parse_config("[material]\nlaw = \"linear\"\n", "t").material.law, LawKind::linear);
    EXPECT_EQ(parse_config("[material]\nlaw = \"hertz\"\n", "t").material.law, LawKind::hertz);
    EXPECT_EQ(parse_config("[protocol]\nramp = \"constant\"\n", "t").protocol.ramp, Ramp::constant);
    EXPECT_EQ(parse_config("[protocol]\nramp = \"cosine\"\n", "t").protocol.ramp, Ramp::cosine);
    EXPECT_EQ(parse_config("[protocol]\nkind = \"dynamic\"\n", "t").protocol.kind,
              ProtocolKind::dynamic);
    EXPECT_EQ(parse_config("[protocol]\nkind = \"quasistatic\"\n", "t").protocol.kind,
              ProtocolKind::quasistatic);
    EXPECT_EQ(parse_config("[relaxation]\nmethod = \"damped\"\n", "t").relaxation.method,
              RelaxationMethod::damped);
    EXPECT_EQ(parse_config("[relaxation]\nmethod = \"fire\"\n", "t").relaxation.method,
              RelaxationMethod::fire);
    EXPECT_NE(error_of([] { parse_config("[material]\nlaw = \"hooke\"\n", "t"); })
                  .find("material.law must be one of \"linear\", \"hertz\""),
              std::string::npos);
    // A value that the schema does not name is never written as another one's name.
    RunConfig c;
    c.protocol.ramp = static_cast<Ramp>(2);
    EXPECT_THROW(to_toml(c), std::logic_error);
}

TEST(Config, TheSweepSectionChecksTypesAsTheRunSectionsDo) {
    const std::vector<std::string> base = {"sweep.size_ratios=[0.5]", "sweep.x_small=[0.0]"};
    auto sweep_error = [&](const std::string& assignment) {
        std::vector<std::string> overrides = base;
        overrides.push_back(assignment);
        return error_of([&] { read_sweep_config("", overrides); });
    };
    EXPECT_EQ(read_sweep_config("", base).directory, "sweep");
    EXPECT_NE(sweep_error("sweep.directory=3").find("sweep.directory must be a non-empty string"),
              std::string::npos);
    EXPECT_NE(sweep_error("sweep.furnas_phi_rcp=\"a\"").find("sweep.furnas_phi_rcp must be a number"),
              std::string::npos);
    EXPECT_NE(sweep_error("sweep.furnas_phi_rcp=1.5")
                  .find("sweep.furnas_phi_rcp = 1.5 is outside the allowed range (0, 1)"),
              std::string::npos);
    EXPECT_NE(sweep_error("sweep.seeds=0").find("sweep.seeds = 0 is outside the allowed range [1, 100000]"),
              std::string::npos);
    EXPECT_NE(sweep_error("sweep.seeds=1.5").find("sweep.seeds must be a count or a list"),
              std::string::npos);
    EXPECT_NE(sweep_error("sweep.size_ratio=[0.5]").find("sweep.size_ratio is not a known key"),
              std::string::npos);
    EXPECT_NE(sweep_error("sweep.x_small=[1.5]").find("sweep.x_small: 1.5 is outside the allowed range [0, 1]"),
              std::string::npos);
    EXPECT_NE(sweep_error("system.size_ratio=2").find("system.size_ratio"), std::string::npos);
}

}  // namespace
}  // namespace jamdem
