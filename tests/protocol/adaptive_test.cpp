// The cost-saving choices of a quasistatic branch (docs/protocol.md, "Cost of a quasistatic
// branch"): adaptive decompression retraces the uniform branch wherever it refines and keeps
// the jump inside the bracket that triggered the refinement; every force evaluation is counted;
// a finished run is recognised from its summary.json, config.toml and states.csv alone.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "jamdem/core/error.hpp"
#include "jamdem/io/config.hpp"
#include "jamdem/io/text_file.hpp"
#include "jamdem/protocol/branch_cursor.hpp"
#include "jamdem/protocol/checkpoint.hpp"
#include "jamdem/protocol/run.hpp"
#include "jamdem/version.hpp"

namespace jamdem {
namespace {

namespace fs = std::filesystem;

// N = 400 at δ = 0.5, X_S = 0.3, minimised every Δφ = 0.002 from 0.72 to 0.62: a branch with
// a jump of n_L and n_S at φ_J ≈ 0.66 in a few seconds. No checkpoint inside the branch (each
// one rebuilds the neighbour list, so that uniform and adaptive runs would differ in bits).
// The run of TOML `text` in `dir`, with the `extra` overrides.
RunConfig test_run(const char* text, const fs::path& dir, const std::vector<std::string>& extra) {
    std::vector<std::string> overrides = {"output.directory=" + dir.string()};
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    return parse_config(text, "test", overrides);
}

RunConfig small_branch(const fs::path& dir, const std::vector<std::string>& extra = {}) {
    return test_run(R"(
        [system]
        particles = 400
        size_ratio = 0.5
        x_small = 0.3
        seed = 2
        [protocol]
        kind = "quasistatic"
        phi_max = 0.72
        phi_end = 0.62
        delta_phi = 0.002
        compression_delta_phi = 0.01
        [output]
        snapshot_every = 0
        checkpoint_every = 1000000000
    )", dir, extra);
}

std::string read(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

nlohmann::json summary(const fs::path& dir) { return nlohmann::json::parse(read(dir / "summary.json")); }

std::uint64_t total_evaluations(const nlohmann::json& j) {
    const auto& e = j["force_evaluations"];
    return e["compression"].get<std::uint64_t>() + e["relaxation_at_phi_max"].get<std::uint64_t>() +
           e["decompression"].get<std::uint64_t>() + e["discarded"].get<std::uint64_t>();
}

class Adaptive : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        // One directory per process: CTest runs each test of the suite in its own process.
        root_ = fs::temp_directory_path() / ("jamdem_adaptive_test_" + std::to_string(getpid()));
        fs::remove_all(root_);
        uniform_ = execute_run(small_branch(root_ / "uniform"));
    }
    static void TearDownTestSuite() { fs::remove_all(root_); }
    static fs::path root_;
    static RunOutcome uniform_;
};
fs::path Adaptive::root_;
RunOutcome Adaptive::uniform_;

// On a uniform branch every evaluation is one of the branch's steps (the relaxations are the
// branch's own): the total is steps × N, split over the phases.
TEST_F(Adaptive, UniformBranchCountsEveryStepOnce) {
    const nlohmann::json j = summary(root_ / "uniform");
    EXPECT_EQ(j["force_evaluations"]["total"].get<std::uint64_t>(), total_evaluations(j));
    EXPECT_EQ(total_evaluations(j), j["steps"].get<std::uint64_t>() * 400);
    EXPECT_GT(j["force_evaluations"]["compression"].get<std::uint64_t>(), 0u);
    EXPECT_GT(j["force_evaluations"]["decompression"].get<std::uint64_t>(), 0u);
    EXPECT_EQ(j["force_evaluations"]["discarded"].get<std::uint64_t>(), 0u);
    EXPECT_EQ(j["git_commit"].get<std::string>(), std::string(git_commit()));
}

// Thresholds of 0 redo every coarse interval: each is walked from the same saved state as the
// uniform branch walks it, so every state and time-series row is the uniform one, bit for bit,
// and the discarded coarse jumps are counted on top.
TEST_F(Adaptive, RefiningEveryIntervalRetracesTheUniformBranch) {
    const fs::path dir = root_ / "always";
    execute_run(small_branch(dir, {"protocol.coarse_delta_phi=0.01",
                                   "protocol.refine_fraction_change=0",
                                   "protocol.refine_slope_change=0"}));
    EXPECT_EQ(read(dir / "states.csv"), read(root_ / "uniform" / "states.csv"));
    EXPECT_EQ(read(dir / "timeseries.csv"), read(root_ / "uniform" / "timeseries.csv"));
    const nlohmann::json a = summary(dir), u = summary(root_ / "uniform");
    EXPECT_EQ(a["steps"], u["steps"]);
    EXPECT_EQ(a["force_evaluations"]["decompression"], u["force_evaluations"]["decompression"]);
    EXPECT_GT(a["force_evaluations"]["discarded"].get<std::uint64_t>(), 0u);
}

// With the default thresholds the flat parts are walked in coarse jumps and the jump of n_L at
// φ_J is refined: φ_J is bracketed at the fine Δφ, within one coarse interval of the uniform
// branch's, from fewer states and fewer decompression evaluations.
TEST_F(Adaptive, KeepsTheJumpInsideARefinedBracket) {
    const fs::path dir = root_ / "adaptive";
    const RunOutcome adaptive =
        execute_run(small_branch(dir, {"protocol.coarse_delta_phi=0.01"}));
    const BranchAnalysis& a = adaptive.branch;
    const BranchAnalysis& u = uniform_.branch;
    ASSERT_EQ(u.status, JammingStatus::found);
    ASSERT_EQ(a.status, JammingStatus::found);
    std::printf("uniform φ_J = %.4f (%zu states), adaptive φ_J = %.4f (%zu states)\n", u.phi_j,
                uniform_.states.size(), a.phi_j, adaptive.states.size());
    EXPECT_NEAR(a.phi_j_resolution, 0.001, 1e-9);
    EXPECT_LE(std::abs(a.phi_j - u.phi_j), 0.01);
    EXPECT_LT(adaptive.states.size(), uniform_.states.size());
    // The states lie on the uniform grid, densest first, and end at φ_end.
    for (std::size_t k = 0; k < adaptive.states.size(); ++k) {
        const StaticState& s = adaptive.states[k];
        EXPECT_NEAR(s.phi, 0.72 - 0.002 * static_cast<double>(s.index), 1e-9);
        if (k > 0) {
            EXPECT_GT(s.index, adaptive.states[k - 1].index);
        }
    }
    EXPECT_NEAR(adaptive.states.back().phi, 0.62, 1e-9);
    const nlohmann::json j = summary(dir), uj = summary(root_ / "uniform");
    EXPECT_LT(j["force_evaluations"]["decompression"].get<std::uint64_t>(),
              uj["force_evaluations"]["decompression"].get<std::uint64_t>());
    EXPECT_EQ(j["force_evaluations"]["total"].get<std::uint64_t>(), total_evaluations(j));
}

// A cheaper way up (its states are not analysed) costs fewer evaluations there than the
// uniform branch's, whose state at φ_max needs no further relaxation; this one's is then relaxed
// to the full tolerance within the full limit, and every analysed state converges.
void expect_cheaper_way_up(const fs::path& uniform, const fs::path& dir,
                           const std::string& option) {
    const RunOutcome run = execute_run(small_branch(dir, {option}));
    const nlohmann::json j = summary(dir), uj = summary(uniform);
    EXPECT_LT(j["force_evaluations"]["compression"].get<std::uint64_t>(),
              uj["force_evaluations"]["compression"].get<std::uint64_t>());
    EXPECT_EQ(uj["force_evaluations"]["relaxation_at_phi_max"].get<std::uint64_t>(), 0u);
    EXPECT_GT(j["force_evaluations"]["relaxation_at_phi_max"].get<std::uint64_t>(), 0u);
    ASSERT_FALSE(run.states.empty());
    EXPECT_EQ(run.states.front().index, 0u);
    for (const StaticState& s : run.states) EXPECT_TRUE(s.converged) << "φ = " << s.phi;
}

// A looser tolerance on the way up.
TEST_F(Adaptive, LooserCompressionCostsLessUpAndRelaxesAtTheTop) {
    expect_cheaper_way_up(root_ / "uniform", root_ / "loose",
                          "protocol.compression_force_ratio=0.01");
}

// A step limit on the way up: it stops the minimisations just above jamming, the dearest of the
// compression.
TEST_F(Adaptive, CappedCompressionCostsLessUpAndRelaxesAtTheTop) {
    expect_cheaper_way_up(root_ / "uniform", root_ / "capped",
                          "protocol.compression_max_steps=100");
}

// What a results tree keeps (summary.json, config.toml, states.csv; no checkpoint, no start)
// is a finished run: read back, not recomputed, whatever the config file's layout; another
// configuration is refused.
TEST_F(Adaptive, FinishedRunIsRecognisedFromItsKeptFiles) {
    const fs::path dir = root_ / "kept";
    fs::create_directories(dir);
    for (const char* name : {"summary.json", "config.toml", "states.csv"}) {
        fs::copy_file(root_ / "uniform" / name, dir / name);
    }
    // The same values written differently: only the keys that differ from the defaults.
    std::ofstream(dir / "config.toml")
        << "[system]\nparticles = 400\nsize_ratio = 0.5\nx_small = 0.3\nseed = 2\n"
           "[protocol]\nkind = \"quasistatic\"\nphi_max = 0.72\nphi_end = 0.62\n"
           "delta_phi = 0.002\ncompression_delta_phi = 0.01\n"
           "[output]\nsnapshot_every = 0\ncheckpoint_every = 1000000000\n"
           "directory = \"elsewhere\"\nthreads = 7\n";
    const RunOutcome again = execute_run(small_branch(dir));
    EXPECT_TRUE(again.already_complete);
    EXPECT_FALSE(fs::exists(dir / "checkpoint.bin"));
    ASSERT_EQ(again.states.size(), uniform_.states.size());
    for (std::size_t k = 0; k < again.states.size(); ++k) {
        EXPECT_EQ(again.states[k].phi, uniform_.states[k].phi);
        EXPECT_EQ(again.states[k].pressure, uniform_.states[k].pressure);
        EXPECT_EQ(again.states[k].n_small, uniform_.states[k].n_small);
        EXPECT_EQ(again.states[k].converged, uniform_.states[k].converged);
    }
    EXPECT_EQ(again.branch.phi_j, uniform_.branch.phi_j);
    EXPECT_THROW(execute_run(small_branch(dir, {"system.seed=3"})), InputError);
}

// Where the checkpoints of a run stopped at each of them fell, session by session.
struct Stops {
    int sessions = 0;
    int compressing = 0;  // inside a relaxation of the compression
    int at_phi_max = 0;   // inside the relaxation at φ_max
    int decompressing = 0;
    int in_trials = 0;  // inside an adaptive interval's trial
    int undone = 0;     // trials stopped inside and undone after the resume
    int in_walks = 0;   // inside an adaptive interval's fine walk
};

// A dynamic cycle of 300 spheres (tests/data/compat/tiny.toml, decompressed to 0.70 only) whose
// state at φ_max is relaxed by damped dynamics (41 300 steps).
RunConfig small_dynamic_branch(const fs::path& dir, const std::vector<std::string>& extra = {}) {
    return test_run(R"(
        [system]
        particles = 300
        size_ratio = 0.5
        x_small = 0.3
        seed = 5
        [protocol]
        compression_rate = 1e-2
        decompression_rate = 2e-4
        phi_max = 0.72
        phi_end = 0.70
        delta_phi = 0.004
        [relaxation]
        method = "damped"
        [output]
        snapshot_every = 0
    )", dir, extra);
}

using MakeConfig = RunConfig (*)(const fs::path&, const std::vector<std::string>&);

// Runs `dir` to its end, stopping it at the first poll after each checkpoint (`inside_only`:
// each checkpoint inside a relaxation) and resuming it.
Stops stop_at_every_checkpoint(MakeConfig make, const fs::path& dir,
                               const std::vector<std::string>& options, bool inside_only) {
    const fs::path checkpoint = dir / "checkpoint.bin";
    // Every checkpoint is a new file (written apart and renamed over the last one).
    auto inode = [&]() -> ino_t {
        struct stat st {};
        return ::stat(checkpoint.c_str(), &st) == 0 ? st.st_ino : 0;
    };
    Stops stops;
    bool stopped_in_trial = false;
    std::uint64_t discarded = 0;  // at the last stop
    for (;; ++stops.sessions) {
        if (stops.sessions >= 10000) {
            ADD_FAILURE() << "the run did not end";
            break;
        }
        const std::string origin = checkpoint.string();
        auto cursor = [&] {
            return read_cursor_block(
                decode_checkpoint(read_maybe_gzipped(origin), origin).protocol, origin);
        };
        ino_t last = inode();
        auto stop = [&] {
            const ino_t now = inode();
            if (now == last || now == 0) return false;
            last = now;
            return !inside_only || cursor().relaxing != 0;
        };
        try {
            execute_run(make(dir, options), {}, stop);
            break;
        } catch (const RunCancelled&) {
        }
        const Checkpoint c = decode_checkpoint(read_maybe_gzipped(origin), origin);
        const BranchCursor at = read_cursor_block(c.protocol, origin);
        EXPECT_EQ(at.in_trial != 0, c.kept.has_value());
        stops.undone += stopped_in_trial && at.discarded_evaluations > discarded;
        stopped_in_trial = at.in_trial != 0;
        discarded = at.discarded_evaluations;
        if (at.relaxing == 0) continue;
        EXPECT_GT(at.relaxation.steps, 0u);
        stops.compressing += at.phase == BranchPhase::compress;
        stops.at_phi_max += at.phase == BranchPhase::relax_max;
        stops.decompressing += at.phase == BranchPhase::decompress;
        stops.in_trials += at.in_trial != 0;
        stops.in_walks += at.fine_until != 0;
    }
    std::printf("%d sessions; inside relaxations: %d compressing, %d at phi_max, %d "
                "decompressing, of which %d in trials (%d undone after the resume) and %d in "
                "fine walks\n",
                stops.sessions, stops.compressing, stops.at_phi_max, stops.decompressing,
                stops.in_trials, stops.undone, stops.in_walks);
    return stops;
}

// The run of `options` stopped at every checkpoint ends with the states, time series and
// evaluations of the same run uninterrupted, bit for bit.
Stops expect_stopped_run_as_uninterrupted(const fs::path& root,
                                          const std::vector<std::string>& options,
                                          MakeConfig make = small_branch,
                                          bool inside_only = false) {
    execute_run(make(root / "straight", options));
    const Stops stops = stop_at_every_checkpoint(make, root / "stopped", options, inside_only);
    EXPECT_EQ(read(root / "stopped" / "states.csv"), read(root / "straight" / "states.csv"));
    EXPECT_EQ(read(root / "stopped" / "timeseries.csv"),
              read(root / "straight" / "timeseries.csv"));
    const nlohmann::json a = summary(root / "stopped"), u = summary(root / "straight");
    EXPECT_EQ(a["steps"], u["steps"]);
    EXPECT_EQ(a["force_evaluations"], u["force_evaluations"]);
    return stops;
}

// Relaxations longer than output.checkpoint_every steps are checkpointed inside. Stopped at
// every checkpoint, in the compression's relaxations, inside coarse trials (some then undone,
// back to the state the checkpoint kept) and inside fine walks, an adaptive run resumes each
// time and ends as it does uninterrupted.
TEST_F(Adaptive, StoppedInsideEveryLongRelaxationResumesBitForBit) {
    const Stops stops = expect_stopped_run_as_uninterrupted(
        root_ / "adaptive_stops",
        {"protocol.coarse_delta_phi=0.01", "output.checkpoint_every=200"});
    EXPECT_GT(stops.compressing, 0);
    EXPECT_GT(stops.in_trials, 0);
    EXPECT_GT(stops.undone, 0);
    EXPECT_GT(stops.in_walks, 0);
}

// So does a uniform branch with the relaxation at φ_max (a looser way up), and a dynamic cycle
// stopped inside its damped relaxation at φ_max.
TEST_F(Adaptive, StoppedInsideUniformAndDampedRelaxationsResumesBitForBit) {
    const Stops fire = expect_stopped_run_as_uninterrupted(
        root_ / "uniform_stops",
        {"protocol.compression_force_ratio=0.01", "output.checkpoint_every=200"});
    EXPECT_GT(fire.compressing, 0);
    EXPECT_GT(fire.at_phi_max, 0);
    EXPECT_GT(fire.decompressing, 0);
    const Stops damped = expect_stopped_run_as_uninterrupted(
        root_ / "damped_stops", {"output.checkpoint_every=10000"}, small_dynamic_branch, true);
    EXPECT_EQ(damped.at_phi_max, 4);  // at 10 000, …, 40 000 of its 41 300 steps
}

// A checkpoint whose branch cursor names no place the branch can be in (a corrupt block) is
// refused with a one-line InputError before anything runs.
TEST_F(Adaptive, CheckpointWithAnImpossibleCursorIsRefused) {
    const fs::path dir = root_ / "impossible";
    const std::vector<std::string> options = {"protocol.coarse_delta_phi=0.01",
                                              "output.checkpoint_every=200"};
    const fs::path checkpoint = dir / "checkpoint.bin";
    const std::string origin = checkpoint.string();
    auto cursor_of = [&] {
        return read_cursor_block(
            decode_checkpoint(read_maybe_gzipped(origin), origin).protocol, origin);
    };
    // Stops inside the first relaxation of a fine walk that is checkpointed.
    auto in_walk = [&] { return fs::exists(checkpoint) && cursor_of().fine_until != 0; };
    EXPECT_THROW(execute_run(small_branch(dir, options), {}, in_walk), RunCancelled);
    const Checkpoint saved = decode_checkpoint(read_maybe_gzipped(origin), origin);
    const BranchCursor good = read_cursor_block(saved.protocol, origin);
    ASSERT_NE(good.fine_until, 0u);
    auto corrupt = [&](auto&& change) {
        BranchCursor bad = good;
        change(bad);
        write_checkpoint(origin, saved.config, cursor_block(bad), saved.simulation,
                         saved.timeseries, saved.states, nullptr);
        try {
            execute_run(small_branch(dir, options));
            ADD_FAILURE() << "an impossible cursor was resumed";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("checkpoint.bin: truncated or corrupt"),
                      std::string::npos)
                << e.what();
        }
    };
    corrupt([](BranchCursor& c) { c.fine_until = 1000000; });  // beyond the grid
    corrupt([](BranchCursor& c) { c.phase = static_cast<BranchPhase>(7); });
    corrupt([](BranchCursor& c) { c.relaxation.steps = 1u << 30; });  // beyond max_steps
    corrupt([](BranchCursor& c) { c.in_trial = 1; });  // a trial without its kept state
}

// A checkpoint of an older format is refused with a message naming the formats.
TEST_F(Adaptive, CheckpointOfAnotherFormatIsRefused) {
    const fs::path dir = root_ / "old_format";
    fs::copy(root_ / "uniform", dir, fs::copy_options::recursive);
    fs::remove(dir / "summary.json");
    std::fstream f(dir / "checkpoint.bin", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(6);
    f.put('1');
    f.close();
    try {
        execute_run(small_branch(dir));
        FAIL() << "an old checkpoint was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("written by an older jamdem (checkpoint format 1; "
                                             "this jamdem reads formats 2 to 4)"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace jamdem
