#include <fmt/core.h>

#include <cmath>

#include "commands.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "system_options.hpp"

namespace jamdem::cli {

namespace {

struct DemoOptions {
    SystemOptions system{{1000, 0.5, 0.5}, {}, 0.0};
    double phi_max = 0.70;
    std::uint64_t steps = 40000;
    std::uint64_t seed = 1;
};

void run_demo(const DemoOptions& options) {
    const Material material = checked_material(options.system);
    const BidisperseSpec& spec = options.system.spec;
    if (!(options.phi_max > 0.3 && options.phi_max < 1.0)) {
        throw InputError(fmt::format("--phi-max = {} is outside the allowed range (0.3, 1)",
                                     options.phi_max));
    }
    const SystemSummary summary = summarize_system(spec, material);
    const double dt = default_time_step(summary.regimes);
    fmt::print("{}", describe(summary, spec, dt));

    constexpr double initial_phi = 0.3;
    Snapshot start = random_packing(bidisperse_kinds(spec, material), initial_phi, 0.0,
                                         options.seed);
    const double smallest_diameter = 2.0 * material.large_radius * spec.size_ratio;
    Simulation sim(std::move(start.particles), start.box, summary.model,
                   {dt, material.drag, 0.5 * smallest_diameter});

    // φ ∝ L⁻³ = exp(−3 ε̇ t): the rate that reaches phi_max in `steps`.
    const double strain_rate =
        -std::log(options.phi_max / initial_phi) / (3.0 * static_cast<double>(options.steps) * dt);
    fmt::print("compressing φ {:.3f} → {:.3f} in {} steps (true strain rate {:.4g} 1/s)\n",
               initial_phi, options.phi_max, options.steps, strain_rate);
    fmt::print("{:>8} {:>7} {:>12} {:>12} {:>12} {:>7}\n", "step", "φ", "p [Pa]", "E_kin [J]",
               "E_pot [J]", "Z");
    const std::uint64_t report = options.steps / 10;
    for (std::uint64_t s = 1; s <= options.steps; ++s) {
        sim.step(strain_rate);
        if (s % report == 0) {
            const Observables o = sim.observe();
            fmt::print("{:>8} {:>7.4f} {:>12.5g} {:>12.5g} {:>12.5g} {:>7.3f}\n", s,
                       o.packing_fraction, o.pressure, o.kinetic_energy, o.potential_energy,
                       2.0 * static_cast<double>(o.contacts) /
                           static_cast<double>(sim.particles().size()));
        }
    }
    fmt::print("neighbor-list rebuilds: {}\n", sim.neighbors().rebuild_count());
}

}  // namespace

void add_demo(CLI::App& app) {
    auto options = std::make_shared<DemoOptions>();
    CLI::App* command = app.add_subcommand(
        "demo", "a short isotropic compression of a random bidisperse packing");
    add_system_options(*command, options->system);
    command->add_option("--phi-max", options->phi_max, "final packing fraction")
        ->capture_default_str();
    command->add_option("--steps", options->steps, "compression steps")->capture_default_str()
        ->check(CLI::Range(10, 100000000));
    command->add_option("--seed", options->seed, "random seed")->capture_default_str();
    command->callback([options] { run_demo(*options); });
}

}  // namespace jamdem::cli
