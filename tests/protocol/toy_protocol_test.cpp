// A protocol built only from the public pieces of a run (schedule, health checks, the state
// sampler, the RunStore interface and Simulation), to show that a new protocol needs no change
// of the checkpoint format or of the run directory: "compress to a target pressure". It keeps
// its own checkpoint block, is stopped after some steps (as a kill would: nothing is written
// on the way out, the last checkpoint stays), resumes, and ends byte for byte where an
// uninterrupted run ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "jamdem/core/error.hpp"
#include "jamdem/io/config.hpp"
#include "jamdem/protocol/bidisperse.hpp"
#include "jamdem/protocol/health.hpp"
#include "jamdem/protocol/run.hpp"
#include "jamdem/protocol/run_directory.hpp"
#include "jamdem/protocol/schedule.hpp"
#include "jamdem/protocol/state_sampler.hpp"

namespace jamdem {
namespace {

namespace fs = std::filesystem;

constexpr const char* kToy = "toy_pressure";
constexpr std::uint64_t kToyVersion = 1;

// The toy's checkpoint block: where it is on its ramp and how many states it sampled.
struct ToyCursor {
    LogLengthRamp ramp;  // towards protocol.phi_max, cut short at the target pressure
    std::uint64_t ramp_steps = 0;
    std::uint64_t samples = 0;
};

struct Stopped {};  // thrown after `stop_after` steps of a session, as a kill would stop it

struct ToyResult {
    SavedRun::Kind opened = SavedRun::Kind::fresh;
    SimulationState final;  // empty when the directory held a finished run
};

// Compresses at protocol.compression_rate until the pressure p d_L / k_n, observed every 200
// steps, reaches `target`; a relaxed copy is sampled every 1000 steps and at the end.
ToyResult run_toy(const RunConfig& config, double target, std::uint64_t stop_after = 0) {
    const ResolvedRun resolved = resolve_run(config);
    RunDirectory directory(config, resolved);
    RunStore& store = directory;
    const SavedRun saved = store.open();
    ToyResult result{saved.kind, {}};
    if (saved.kind == SavedRun::Kind::finished) return result;

    const double dt = resolved.time_step;
    ToyCursor cursor;
    std::string series;
    std::vector<StaticState> states;
    std::optional<Simulation> sim;
    if (saved.kind == SavedRun::Kind::checkpoint) {
        const Checkpoint& c = saved.checkpoint;
        cursor = read_raw_block<ToyCursor>(c.protocol, kToy, kToyVersion, saved.origin);
        series = c.timeseries;
        states = c.states;
        sim.emplace(c.simulation, resolved.model, simulation_params(config, resolved));
    } else {
        Snapshot start = random_packing(bidisperse_kinds(resolved.large, resolved.small,
                                                         config.system.size_ratio, config.material),
                                        config.protocol.initial_phi, config.protocol.initial_speed,
                                        config.system.seed);
        store.save_start(start);
        sim.emplace(std::move(start.particles), start.box, resolved.model,
                    simulation_params(config, resolved));
        series = timeseries_header();
        cursor.ramp = compression_ramp(config.protocol, sim->packing_fraction(),
                                       std::log(sim->box().lengths().x),
                                       resolved.reference_contact_time, dt);
    }
    StateSampler sampler(config, resolved, store,
                         [&](const StaticState& s, bool) { states.push_back(s); });
    auto checkpoint = [&] {
        sampler.collect(/*wait_all=*/true);
        store.save_checkpoint(*sim, raw_block(kToy, kToyVersion, cursor), series, states, nullptr);
    };
    const double scale = 2.0 * config.material.large_radius / config.material.stiffness;
    std::uint64_t session_steps = 0;
    while (cursor.ramp_steps < cursor.ramp.steps) {
        const double log_length = ramp_log_length(cursor.ramp, cursor.ramp_steps + 1, false);
        sim->step((log_length - std::log(sim->box().lengths().x)) / dt);
        ++cursor.ramp_steps;
        const std::uint64_t step = sim->step_count();
        if (step % 200 == 0) {
            const Observables o = sim->observe();
            check_health(*sim, o, config, resolved);
            series += timeseries_row(step, dt, 0, o);
            if (o.pressure * scale >= target) break;
        }
        if (step % 1000 == 0) sampler.sample(*sim, ++cursor.samples);
        if (step % config.output.checkpoint_every == 0) checkpoint();
        if (++session_steps == stop_after) throw Stopped{};
    }
    sampler.sample(*sim, ++cursor.samples);
    checkpoint();
    const std::uint64_t evaluations = sim->step_count() * resolved.particles();
    store.save_summary({sim->step_count(), {{"compression", evaluations}}, {}, 0.0}, states);
    result.final = sim->state();
    return result;
}

RunConfig toy_config(const fs::path& dir) {
    return parse_config(R"(
        [system]
        particles = 300
        size_ratio = 0.5
        x_small = 0.3
        seed = 9
        [protocol]
        compression_rate = 1e-2
        phi_max = 0.8
        [output]
        snapshot_every = 0
        checkpoint_every = 2000
    )", "toy", {"output.directory=" + dir.string()});
}

std::string contents(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(ToyProtocol, StoppedAndResumedEndsByteForByteAsUninterrupted) {
    const fs::path root = fs::temp_directory_path() / "jamdem_toy_protocol";
    fs::remove_all(root);
    constexpr double target = 1e-2;
    const ToyResult straight = run_toy(toy_config(root / "straight"), target);
    ASSERT_EQ(straight.opened, SavedRun::Kind::fresh);
    ASSERT_GT(straight.final.step_count, 5000u) << "the target is reached before a checkpoint";

    const RunConfig config = toy_config(root / "stopped");
    EXPECT_THROW(run_toy(config, target, /*stop_after=*/5500), Stopped);
    ASSERT_TRUE(fs::exists(root / "stopped" / "checkpoint.bin"));
    const ToyResult resumed = run_toy(config, target);
    EXPECT_EQ(resumed.opened, SavedRun::Kind::checkpoint);
    EXPECT_EQ(resumed.final.step_count, straight.final.step_count);
    EXPECT_TRUE(same_bits(resumed.final.particles.position, straight.final.particles.position));
    EXPECT_TRUE(same_bits(resumed.final.particles.velocity, straight.final.particles.velocity));
    for (const char* name : {"states.csv", "timeseries.csv", "checkpoint.bin"}) {
        EXPECT_EQ(contents(root / "stopped" / name), contents(root / "straight" / name)) << name;
    }
    const std::string states = contents(root / "straight" / "states.csv");
    EXPECT_GE(std::count(states.begin(), states.end(), '\n'), 4);  // the header and 3 states

    // Finished: the store says so from the directory's files.
    EXPECT_EQ(run_toy(config, target).opened, SavedRun::Kind::finished);
}

// The branch protocol refuses a checkpoint whose block another protocol wrote, naming both.
TEST(ToyProtocol, CheckpointOfAnotherProtocolIsRefused) {
    const fs::path root = fs::temp_directory_path() / "jamdem_toy_protocol_other";
    fs::remove_all(root);
    const RunConfig config = toy_config(root / "run");
    EXPECT_THROW(run_toy(config, 1e-3, /*stop_after=*/2500), Stopped);
    try {
        execute_run(config);
        FAIL() << "the toy's checkpoint was read as a branch";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("holds the state of protocol toy_pressure (version "
                                             "1), this run needs branch"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace jamdem
