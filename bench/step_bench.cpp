// Throughput of one full step (integration, list check, forces) on the three peer benchmark
// cases of ../shared/peers/lammps/README.md: the very same relaxed φ = 0.70 packings that LAMMPS
// runs, with the paper's parameters, the same dt and the same skin (0.5 d_S). Reported as
// particle-steps per second (items_per_second). `hash` fingerprints the positions after 200
// untimed steps, so a "faster" change that alters results shows up beside its timing.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>

#include "jamdem/contact/regime.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/io/lammps_data.hpp"
#include "jamdem/protocol/bidisperse.hpp"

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

Simulation peer_case(char name, double size_ratio) {
    Snapshot s = read_lammps_data(peer_data_dir() + "/lammps_" + name + ".data.gz");
    const Material material;
    const auto masses = species_min_mass(s.particles, size_ratio < 1.0 ? 2 : 1);
    const ContactModel model = make_contact_model(material, masses);
    const double dt = default_time_step(pair_regimes(model, masses, material.drag));
    const double skin = 0.5 * 2.0 * material.large_radius * size_ratio;
    return Simulation(std::move(s.particles), s.box, model, {dt, material.drag, skin});
}

void peer_benchmark(benchmark::State& state, char name, double size_ratio, double strain_rate) {
    Simulation sim = peer_case(name, size_ratio);
    sim.run(200);
    state.counters["hash"] = position_hash(sim.particles(), sim.box());
    const std::size_t rebuilds = sim.neighbors().rebuild_count();
    for (auto _ : state) sim.step(strain_rate);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim.particles().size()));
    state.counters["rebuilds"] = static_cast<double>(sim.neighbors().rebuild_count() - rebuilds);
    state.counters["dt"] = sim.params().time_step;
    const auto n = static_cast<double>(sim.particles().size());
    state.counters["pairs/N"] = static_cast<double>(sim.neighbors().pairs().pair_count()) / n;
    state.counters["contacts/N"] = static_cast<double>(sim.observe().contacts) / n;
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

BENCHMARK_MAIN();
