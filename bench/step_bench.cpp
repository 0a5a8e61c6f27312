// Throughput of one full step (integration, list check, forces) on the three peer benchmark
// cases of bench/peers/lammps/README.md: the very same relaxed φ = 0.70 packings that LAMMPS
// runs, with the paper's parameters, the same dt and the same skin (0.5 d_S). Reported as
// particle-steps per second (items_per_second). `hash` fingerprints the positions after 200
// untimed steps, so a "faster" change that alters results shows up beside its timing (and the
// same hash at every thread count shows that threads do not change a bit).
// Scaling families: threads and N (the peer packings tiled k × k × k, up to 1 296 000 particles),
// and δ at fixed N = 6000, X_S = 0.3 (jammed packings at φ = 0.80, 0.86 at δ = 0.1, made here by
// quasistatic jumps with a short FIRE minimisation after each); and what the exchange between
// two threads costs by itself.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <barrier>
#include <sys/resource.h>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "jamdem/contact/regime.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/io/lammps_data.hpp"
#include "jamdem/protocol/bidisperse.hpp"
#include "jamdem/state/initial_packing.hpp"

namespace jamdem {
namespace {

std::string peer_data_dir() {
    const char* env = std::getenv("JAMDEM_PEER_DATA");
    return env != nullptr ? env : JAMDEM_PEER_DATA_DIR;
}

double position_hash(const Particles& p, const PeriodicBox& box) {
    std::uint64_t h = 1469598103934665603ULL;
    for (const Vec3& unwrapped : p.position) {
        const Vec3 r = box.wrap(unwrapped);
        std::uint64_t bits[3];
        std::memcpy(bits, &r, sizeof bits);
        for (std::uint64_t b : bits) h = (h ^ b) * 1099511628211ULL;
    }
    return static_cast<double>(h >> 12);
}

// The paper's model, dt (times dt_factor) and skin (0.5 d_S) for a packing of one or two species.
Simulation paper_simulation(Snapshot s, double size_ratio, int threads, double dt_factor = 1.0) {
    const Material material;
    const auto masses = species_min_mass(s.particles, size_ratio < 1.0 ? 2 : 1);
    const ContactModel model = make_contact_model(material, masses);
    const double dt = dt_factor * default_time_step(pair_regimes(model, masses, material.drag));
    const double skin = 0.5 * 2.0 * material.large_radius * size_ratio;
    return Simulation(std::move(s.particles), s.box, model, {dt, material.drag, skin, threads});
}

// k × k × k periodic copies of a packing: a packing of k³ N particles with the same structure.
Snapshot tiled(const Snapshot& s, int k) {
    if (k == 1) return s;
    const Vec3 len = s.box.lengths();
    Snapshot out{{}, PeriodicBox(len * static_cast<double>(k))};
    for (int x = 0; x < k; ++x) {
        for (int y = 0; y < k; ++y) {
            for (int z = 0; z < k; ++z) {
                const Vec3 offset{x * len.x, y * len.y, z * len.z};
                for (std::size_t i = 0; i < s.particles.size(); ++i) {
                    const double density = 1.0 / (s.particles.inv_mass[i] *
                                                  Particles::sphere_volume(s.particles.radius[i]));
                    out.particles.add(s.box.wrap(s.particles.position[i]) + offset,
                                      s.particles.radius[i], density, s.particles.species[i]);
                }
            }
        }
    }
    return out;
}

Simulation peer_case(char name, double size_ratio, int threads = 1, int tiles = 1,
                     Exchange exchange = Exchange::automatic) {
    const Snapshot s = read_lammps_data(peer_data_dir() + "/lammps_" + name + ".data.gz");
    Simulation sim = paper_simulation(tiled(s, tiles), size_ratio, threads);
    if (exchange == Exchange::automatic) return sim;
    SimulationParams params = sim.params();
    params.exchange = exchange;
    return Simulation(sim.state(), sim.model(), params);
}

// N = 6000 spheres at δ, X_S = 0.3 (δ = 1: one species), jammed: φ = 0.80, or 0.86 at δ = 0.1,
// whose φ_J lies above 0.80. Ten affine jumps from a random start, each followed by at most
// 2000 FIRE steps, the last by up to 50 000 (a static packing: the timed steps rebuild the list
// about as rarely as on the peer packings). At δ = 0.1 the jammed small spheres, each pressed by
// several of the paper's overdamped dashpots, are unstable at t_c/50 (docs/physics.md), so that
// case steps at dt/8, the bound for 12 such contacts; the cost of a static step does not
// depend on dt.
Simulation delta_case(double size_ratio, int threads) {
    const Material material;
    const double x_small = size_ratio < 1.0 ? 0.3 : 0.0;
    const double phi = size_ratio < 0.15 ? 0.86 : 0.80;
    const BidisperseCounts c = bidisperse_counts(6000, size_ratio, x_small);
    Snapshot start = random_packing(bidisperse_kinds(c.large, c.small, size_ratio, material), 0.3,
                                    0.0, 7);
    Simulation sim = paper_simulation(std::move(start), size_ratio, threads,
                                      size_ratio < 0.15 ? 0.125 : 1.0);
    MinimizeSettings settings;
    settings.max_steps = 2000;
    for (int jump = 1; jump <= 10; ++jump) {
        sim.deform(std::cbrt(sim.packing_fraction() / (0.3 + (phi - 0.3) * jump / 10.0)));
        if (jump == 10) settings.max_steps = 50000;
        sim.minimize(settings);
    }
    return sim;
}

void measure_steps(benchmark::State& state, Simulation& sim, double strain_rate) {
    sim.run(200);
    state.counters["hash"] = position_hash(sim.particles(), sim.box());
    const std::size_t rebuilds = sim.neighbors().rebuild_count();
    const std::size_t refilters = sim.neighbors().refilter_count();
    for (auto _ : state) sim.step(strain_rate);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim.particles().size()));
    state.counters["rebuilds"] = static_cast<double>(sim.neighbors().rebuild_count() - rebuilds);
    state.counters["refilters"] =
        static_cast<double>(sim.neighbors().refilter_count() - refilters);
    state.counters["dt"] = sim.params().time_step;
    const auto n = static_cast<double>(sim.particles().size());
    state.counters["pairs/N"] = static_cast<double>(sim.neighbors().pairs().pair_count()) / n;
    state.counters["contacts/N"] = static_cast<double>(sim.observe().contacts) / n;
}

void peer_benchmark(benchmark::State& state, char name, double size_ratio, double strain_rate) {
    Simulation sim = peer_case(name, size_ratio);
    measure_steps(state, sim, strain_rate);
}

// Peak resident memory of the process [bytes] (getrusage): per particle only for the largest
// case run so far, so run a case alone (--benchmark_filter) to read its own.
double peak_rss_bytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return 1024.0 * static_cast<double>(usage.ru_maxrss);
}

// Arguments: threads, tiles per axis.
void peer_scaling(benchmark::State& state, char name, double size_ratio) {
    Simulation sim = peer_case(name, size_ratio, static_cast<int>(state.range(0)),
                               static_cast<int>(state.range(1)));
    measure_steps(state, sim, 0.0);
    state.counters["peak_rss_bytes/N"] =
        peak_rss_bytes() / static_cast<double>(sim.particles().size());
}

// Argument: N. The random start of configs/large_packing.toml (δ = 0.5, X_S = 0.3, φ_0 = 0.3,
// at rest): the packing, then the simulation with its neighbor list and first forces. A run's
// summary.json (wall_seconds_by_phase.random_start) adds writing start.data. One thread.
void random_start(benchmark::State& state) {
    const Material material;
    const BidisperseCounts c = bidisperse_counts(static_cast<std::uint64_t>(state.range(0)), 0.5,
                                                 0.3);
    for (auto _ : state) {
        Snapshot start = random_packing(bidisperse_kinds(c.large, c.small, 0.5, material), 0.3,
                                        0.0, 1);
        Simulation sim = paper_simulation(std::move(start), 0.5, 1);
        benchmark::DoNotOptimize(sim.packing_fraction());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
    state.counters["peak_rss_bytes/N"] = peak_rss_bytes() / static_cast<double>(state.range(0));
}

// Arguments: N, threads. One rebuild of the pair list (spatial sort, grid, outer and inner
// lists, slabs), the cost FIRE pays whenever its particles have moved a skin: on the large
// case's packing (δ = 0.5, X_S = 0.3, skin 0.5 d_S) from the random start pressed affinely to
// φ = 0.75, where the named case rebuilds every ~30 FIRE steps. Items: particles.
void list_rebuild(benchmark::State& state) {
    const Material material;
    const BidisperseCounts c =
        bidisperse_counts(static_cast<std::uint64_t>(state.range(0)), 0.5, 0.3);
    Snapshot start = random_packing(bidisperse_kinds(c.large, c.small, 0.5, material), 0.3, 0.0, 1);
    deform_affinely(start.box, start.particles.position, std::cbrt(0.3 / 0.75));
    Simulation sim = paper_simulation(std::move(start), 0.5, static_cast<int>(state.range(1)));
    for (auto _ : state) sim.rebuild_neighbors();
    state.SetItemsProcessed(state.iterations() * state.range(0));
    state.counters["pairs/N"] = static_cast<double>(sim.neighbors().outer_pairs().pair_count()) /
                                static_cast<double>(state.range(0));
}

// Argument: tiles per axis. A fixed, short run of one-thread steps for a profiler that counts
// rather than times (valgrind --tool=callgrind --cache-sim=yes
// --toggle-collect='jamdem::Simulation::step*', docs/performance.md): kProfileSteps steps after
// kProfileWarmUp, both collected.
constexpr int kProfileWarmUp = 5;
constexpr int kProfileSteps = 50;
void peer_profile(benchmark::State& state, char name, double size_ratio) {
    Simulation sim = peer_case(name, size_ratio, 1, static_cast<int>(state.range(0)));
    sim.run(kProfileWarmUp);
    for (auto _ : state) sim.step();
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim.particles().size()));
}

// FIRE steps as the quasistatic protocol takes them, one thread: the peer packing (tiled k³)
// pressed to φ = 0.80 by one jump and kFireSetup FIRE steps (jammed, not converged); then each
// iteration is a jump of ∓0.002 in φ (alternately, so the state stays near) and kFireSteps FIRE
// steps from rest (force_ratio 0: none converges). Items: FIRE particle-steps. `hash`
// fingerprints the positions after the first iteration. Under callgrind
// (--toggle-collect='jamdem::FireMinimizer::minimize*'), `fire_steps` counts every FIRE step
// collected, set-up included.
constexpr std::uint64_t kFireSetup = 2000;
constexpr std::uint64_t kFireSteps = 200;
void fire_steps(benchmark::State& state, char name, double size_ratio) {
    Simulation sim = peer_case(name, size_ratio, 1, static_cast<int>(state.range(0)));
    sim.deform(std::cbrt(sim.packing_fraction() / 0.80));
    MinimizeSettings settings;
    settings.force_ratio = 0.0;
    settings.max_steps = kFireSetup;
    std::uint64_t steps = sim.minimize(settings).steps;
    settings.max_steps = kFireSteps;
    int jumps = 0;
    auto jump = [&] {
        const double phi = sim.packing_fraction();
        sim.deform(std::cbrt(phi / (phi + (jumps++ % 2 == 0 ? -0.002 : 0.002))));
        return sim.minimize(settings).steps;
    };
    steps += jump();
    state.counters["hash"] = position_hash(sim.particles(), sim.box());
    std::uint64_t timed = 0;
    for (auto _ : state) timed += jump();
    state.SetItemsProcessed(static_cast<std::int64_t>(timed * sim.particles().size()));
    state.counters["fire_steps"] = static_cast<double>(steps + timed);
}

// Arguments: tiles per axis. The speedup of two threads over one, measured so that it holds on
// a host whose speed drifts by tens of percent within minutes (a shared VM): a one-thread and a
// two-thread copy of the packing take turns, kBlock steps each per iteration, and the counter is
// the ratio of their median block times. They follow the same trajectory bit for bit. A third
// turn runs two more one-thread copies at once, one per core, sharing nothing: `ceiling`, twice
// the one-thread time over theirs, is what two threads could reach on the host in those
// minutes (2 when its cores run at one speed and do not slow each other), the time of a turn
// being its slower copy's. `speedup_over_faster_core` compares the two-thread copy with the
// faster of the two (the one-thread copy may run on the slower core), `core_ratio` is their
// ratio (1 when the host runs both cores at one pace).
void thread_speedup(benchmark::State& state, char name, double size_ratio) {
    constexpr int kBlock = 200;
    const int tiles = static_cast<int>(state.range(0));
    Simulation one = peer_case(name, size_ratio, 1, tiles);
    Simulation two = peer_case(name, size_ratio, 2, tiles);
    Simulation left = peer_case(name, size_ratio, 1, tiles);
    Simulation right = peer_case(name, size_ratio, 1, tiles);
    for (Simulation* sim : {&one, &two, &left, &right}) sim->run(200);
    auto seconds = [](auto&& run) {
        const auto start = std::chrono::steady_clock::now();
        run();
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    // The second copy's thread lives as long as the benchmark: a thread started per block
    // would first share the caller's core until the scheduler moves it.
    std::barrier turn(2);
    bool stop = false;
    std::vector<double> t1, t2, t_left, t_right;
    std::thread other([&] {
        for (;;) {
            turn.arrive_and_wait();
            if (stop) return;
            t_right.push_back(seconds([&] { right.run(kBlock); }));
            turn.arrive_and_wait();
        }
    });
    for (auto _ : state) {
        t1.push_back(seconds([&] { one.run(kBlock); }));
        t2.push_back(seconds([&] { two.run(kBlock); }));
        turn.arrive_and_wait();
        t_left.push_back(seconds([&] { left.run(kBlock); }));
        turn.arrive_and_wait();
    }
    stop = true;
    turn.arrive_and_wait();
    other.join();
    auto median = [](std::vector<double> t) {
        std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
        return t[t.size() / 2];
    };
    state.counters["ms_1_thread"] = 1e3 * median(t1) / kBlock;
    state.counters["ms_2_threads"] = 1e3 * median(t2) / kBlock;
    state.counters["speedup"] = median(t1) / median(t2);
    std::vector<double> slower(t_left.size());
    for (std::size_t b = 0; b < slower.size(); ++b) slower[b] = std::max(t_left[b], t_right[b]);
    state.counters["ceiling"] = 2.0 * median(t1) / median(slower);
    const double faster = std::min(median(t_left), median(t_right));
    state.counters["speedup_over_faster_core"] = faster / median(t2);
    state.counters["core_ratio"] = std::max(median(t_left), median(t_right)) / faster;
    state.counters["same_positions"] =
        position_hash(one.particles(), one.box()) == position_hash(two.particles(), two.box());
}


// What the two-thread split's exchange costs by itself, on the split of a peer case: each
// thread rewrites its particles' positions and velocities (as the drift does), waits at a
// barrier, and reads the other thread's particles that its force pass reads
// (ForceSchedule::reads_of), with no force work at all. `us_in_place`: read from the shared
// arrays; `us_views`: through ThreadViews (the step's way, dynamics/thread_views.hpp);
// `us_local`: as many reads of the thread's own particles, nothing exchanged. The blocks of
// the three take turns.
void exchange_cost(benchmark::State& state, char name, double size_ratio) {
    constexpr int kBlock = 1000;
    Simulation sim = peer_case(name, size_ratio, 2);
    sim.run(200);
    Particles p = sim.particles();
    const ForceSchedule& schedule = sim.schedule();
    std::vector<std::vector<Index>> local(2);
    for (int t = 0; t < 2; ++t) {
        const ParticleRange own = schedule.particles_of(schedule.share(t));
        const std::size_t reads = schedule.reads_of(schedule.share(t)).size();
        for (std::size_t q = 0; q < reads; ++q) {
            local[t].push_back(own.first + static_cast<Index>(q * (own.end - own.first) / reads));
        }
    }
    ThreadViews views;
    views.plan(schedule);
    ThreadTeam team(2);
    team.run([&](int t) { views.copy(t, p); });
    // mode: 0 in place, 1 views, 2 local
    auto step = [&](int t, int mode) {
        const ParticleRange own = schedule.particles_of(schedule.share(t));
        Vec3* const position = mode == 1 ? views.position(t) : p.position.data();
        Vec3* const velocity = mode == 1 ? views.velocity(t) : p.velocity.data();
        for (Index i = own.first; i < own.end; ++i) {
            velocity[i] = velocity[i] * 0.999999;
            position[i] = position[i] + velocity[i] * 1e-12;
        }
        if (mode == 1) views.send(t);
        team.barrier();
        if (mode == 1) views.receive(t);
        Vec3 sum{};
        for (const Index j : mode == 2 ? local[t] : schedule.reads_of(schedule.share(t))) {
            sum += position[j] + velocity[j];
        }
        benchmark::DoNotOptimize(sum);
    };
    std::vector<double> t_mode[3];
    for (auto _ : state) {
        for (int mode = 0; mode < 3; ++mode) {
            const auto start = std::chrono::steady_clock::now();
            for (int s = 0; s < kBlock; ++s) team.run([&](int t) { step(t, mode); });
            t_mode[mode].push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
    }
    auto median_us = [](std::vector<double> t) {
        std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
        return 1e6 * t[t.size() / 2] / kBlock;
    };
    state.counters["us_in_place"] = median_us(t_mode[0]);
    state.counters["us_views"] = median_us(t_mode[1]);
    state.counters["us_local"] = median_us(t_mode[2]);
    state.counters["reads"] = static_cast<double>(schedule.reads_of(schedule.share(0)).size());
}

// Arguments: tiles per axis, load. The two ways a two-thread step shares the particles
// (dynamics.exchange), taking turns on one packing: each turn continues the state in a fresh
// simulation forced to one way (its own team: an idle team's threads would spin beside the
// other's) and times kBlock steps after a short warm-up. `in_place_over_copies` is the ratio of
// the median block times (> 1: the copies are faster). With load = 1 a third thread spins
// throughout, as the relaxation workers of a run or another sweep job do on a machine with as
// many cores as the step has threads.
void exchange_paths(benchmark::State& state, char name, double size_ratio) {
    constexpr int kBlock = 200;
    constexpr int kWarmUp = 20;
    const int tiles = static_cast<int>(state.range(0));
    SimulationState current = peer_case(name, size_ratio, 2, tiles).state();
    const Simulation model_source = peer_case(name, size_ratio, 1, 1);
    const ContactModel model = model_source.model();
    SimulationParams params = model_source.params();
    params.threads = 2;
    std::atomic<bool> stop = false;
    std::thread load;
    if (state.range(1) == 1) {
        load = std::thread([&stop] {
            double x = 1.0;
            while (!stop.load(std::memory_order_relaxed)) {
                for (int k = 0; k < 1000; ++k) x = x * 1.0000001 + 1e-9;
                benchmark::DoNotOptimize(x);
            }
        });
    }
    auto block = [&](Exchange exchange) {
        params.exchange = exchange;
        Simulation sim(current, model, params);
        sim.run(kWarmUp);
        const auto start = std::chrono::steady_clock::now();
        sim.run(kBlock);
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        current = sim.state();
        return t;
    };
    std::vector<double> t_copies, t_in_place;
    for (auto _ : state) {
        t_copies.push_back(block(Exchange::copies));
        t_in_place.push_back(block(Exchange::in_place));
    }
    stop = true;
    if (load.joinable()) load.join();
    auto median = [](std::vector<double> t) {
        std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
        return t[t.size() / 2];
    };
    state.counters["ms_copies"] = 1e3 * median(t_copies) / kBlock;
    state.counters["ms_in_place"] = 1e3 * median(t_in_place) / kBlock;
    state.counters["in_place_over_copies"] = median(t_in_place) / median(t_copies);
}

// Argument: δ in thousandths.
void delta_scaling(benchmark::State& state) {
    const double size_ratio = static_cast<double>(state.range(0)) / 1000.0;
    Simulation sim = delta_case(size_ratio, 1);
    measure_steps(state, sim, 0.0);
}

}  // namespace
}  // namespace jamdem

using jamdem::peer_benchmark;

// Cases (a) δ = 0.15, X_S = 0.1; (b) δ = 0.5, X_S = 0.5; (c) δ = 1; (a) compressing at a true
// strain rate of −10/s as in bench.sh's a_*_def.
BENCHMARK_CAPTURE(peer_benchmark, a, 'a', 0.15, 0.0)->MinTime(3.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(peer_benchmark, b, 'b', 0.5, 0.0)->MinTime(3.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(peer_benchmark, c, 'c', 1.0, 0.0)->MinTime(3.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(peer_benchmark, a_deform, 'a', 0.15, -10.0)->MinTime(3.0)->Unit(benchmark::kMillisecond);

using jamdem::peer_scaling;
using jamdem::peer_profile;
using jamdem::fire_steps;
using jamdem::random_start;
using jamdem::list_rebuild;
using jamdem::delta_scaling;
using jamdem::thread_speedup;
using jamdem::exchange_cost;
using jamdem::exchange_paths;

// Threads × N on the peer packings (c) δ = 1 and (a) δ = 0.15, tiled k³ times.
BENCHMARK_CAPTURE(peer_scaling, c, 'c', 1.0)
    ->ArgsProduct({{1, 2}, {1, 2, 3, 4, 6}})->ArgNames({"threads", "tiles"})
    ->MinTime(2.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(peer_scaling, a, 'a', 0.15)
    ->ArgsProduct({{1, 2}, {1, 2, 3, 6}})->ArgNames({"threads", "tiles"})
    ->MinTime(2.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(peer_profile, c, 'c', 1.0)->Arg(1)->Arg(3)->Arg(6)->ArgName("tiles")
    ->Iterations(jamdem::kProfileSteps)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(peer_profile, a, 'a', 0.15)->Arg(1)->Arg(3)->Arg(6)->ArgName("tiles")
    ->Iterations(jamdem::kProfileSteps)->Unit(benchmark::kMillisecond);
// The random start of the large case at N = 10⁵ and 10⁶.
BENCHMARK(random_start)->Arg(100000)->Arg(1000000)->ArgName("N")->Iterations(1)
    ->Unit(benchmark::kSecond);
// One list rebuild of the large case's packing at φ = 0.75, N = 10⁵ and 10⁶, one and two threads.
BENCHMARK(list_rebuild)->ArgsProduct({{100000, 1000000}, {1, 2}})->ArgNames({"N", "threads"})
    ->MinTime(2.0)->Unit(benchmark::kMillisecond);
// FIRE steps (energy minimisation) on the peer packings pressed to φ = 0.80.
BENCHMARK_CAPTURE(fire_steps, a, 'a', 0.15)->Arg(1)->Arg(3)->ArgName("tiles")
    ->MinTime(3.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fire_steps, c, 'c', 1.0)->Arg(1)->Arg(3)->ArgName("tiles")
    ->MinTime(3.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(thread_speedup, c, 'c', 1.0)->Arg(1)->Arg(2)->ArgName("tiles")
    ->MinTime(4.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(thread_speedup, a, 'a', 0.15)->Arg(1)->Arg(2)->ArgName("tiles")
    ->MinTime(4.0)->Unit(benchmark::kMillisecond);
// Per-particle cost against δ at N = 6000, X_S = 0.3, one thread.
BENCHMARK_CAPTURE(exchange_cost, a, 'a', 0.15)->MinTime(3.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(exchange_cost, c, 'c', 1.0)->MinTime(3.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(exchange_paths, a, 'a', 0.15)
    ->ArgsProduct({{1, 2}, {0, 1}})->ArgNames({"tiles", "load"})
    ->MinTime(4.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(exchange_paths, c, 'c', 1.0)
    ->ArgsProduct({{1, 2}, {0, 1}})->ArgNames({"tiles", "load"})
    ->MinTime(4.0)->Unit(benchmark::kMillisecond);
BENCHMARK(delta_scaling)->Arg(1000)->Arg(500)->Arg(300)->Arg(200)->Arg(150)->Arg(100)
    ->ArgName("delta_milli")->MinTime(2.0)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
