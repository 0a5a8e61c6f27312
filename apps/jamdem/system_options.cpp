#include "system_options.hpp"

#include <fmt/format.h>

#include <cmath>

namespace jamdem::cli {

void add_system_options(CLI::App& command, SystemOptions& options) {
    command.add_option("--particles,-n", options.spec.particles, "total particle count N")
        ->capture_default_str();
    command.add_option("--size-ratio", options.spec.size_ratio, "δ = r_S/r_L, in (0, 1]")
        ->capture_default_str();
    command.add_option("--x-small", options.spec.x_small,
                       "X_S, volume fraction of small spheres, in [0, 1]")
        ->capture_default_str();
    command.add_option("--restitution", options.restitution,
                       "set γ_n of every pair from this restitution coefficient, in (0, 1]");
}

Material checked_material(const SystemOptions& options) {
    const BidisperseSpec& s = options.spec;
    if (!(s.size_ratio > 0.0 && s.size_ratio <= 1.0)) {
        throw InputError(fmt::format("--size-ratio = {} is outside the allowed range (0, 1]",
                                     s.size_ratio));
    }
    if (!(s.x_small >= 0.0 && s.x_small <= 1.0)) {
        throw InputError(
            fmt::format("--x-small = {} is outside the allowed range [0, 1]", s.x_small));
    }
    if (s.particles < 2) {
        throw InputError(fmt::format("--particles = {} must be at least 2", s.particles));
    }
    Material material;
    if (options.restitution != 0.0) {
        if (!(options.restitution > 0.0 && options.restitution <= 1.0)) {
            throw InputError(fmt::format("--restitution = {} is outside the allowed range (0, 1]",
                                         options.restitution));
        }
        material.restitution = options.restitution;
    }
    return material;
}

SystemSummary summarize_system(const BidisperseSpec& spec, const Material& material) {
    SystemSummary out;
    out.counts = bidisperse_counts(spec.particles, spec.size_ratio, spec.x_small);
    const double large_mass = material.density * Particles::sphere_volume(material.large_radius);
    out.species_mass = {out.counts.large > 0 ? large_mass : 0.0,
                        out.counts.small > 0 ? large_mass * std::pow(spec.size_ratio, 3) : 0.0};
    out.model = make_contact_model(material, out.species_mass);
    out.regimes = pair_regimes(out.model, out.species_mass, material.drag);
    return out;
}

std::string describe(const SystemSummary& summary, const BidisperseSpec& spec, double dt) {
    std::string out = fmt::format(
        "system: N = {} (N_L = {}, N_S = {}), δ = {}, X_S = {:.4f} (asked {})\n",
        summary.counts.large + summary.counts.small, summary.counts.large, summary.counts.small,
        spec.size_ratio, summary.counts.x_small, spec.x_small);
    out += format_regimes(summary.regimes, {"L", "S"}, dt);
    for (const auto& r : summary.regimes) {
        if (r.overdamped) {
            out += fmt::format(
                "note: pair {}{} is overdamped (γ_n = {:.3g} γ_c); its t_c is the undamped "
                "π√(m/k), used for the time step\n",
                r.a == 0 ? "L" : "S", r.b == 0 ? "L" : "S", r.damping / r.critical_damping);
        }
    }
    out += fmt::format("time step: {:.6e} s (t_c/50 of the fastest pair; stable up to {:.6e} s)\n",
                       dt, max_stable_time_step(summary.regimes));
    return out;
}

}  // namespace jamdem::cli
