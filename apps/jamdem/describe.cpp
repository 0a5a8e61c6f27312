#include "describe.hpp"

#include <fmt/format.h>

namespace jamdem::cli {

std::string describe_system(const RunConfig& config, const ResolvedRun& resolved) {
    std::string out = fmt::format(
        "system: N = {} (N_L = {}, N_S = {}), δ = {}, X_S = {:.4f} (asked {})\n",
        resolved.large + resolved.small, resolved.large, resolved.small, config.system.size_ratio,
        resolved.x_small, config.system.x_small);
    out += format_regimes(resolved.regimes, {"L", "S"}, resolved.time_step);
    for (const auto& r : resolved.regimes) {
        if (r.overdamped) {
            out += fmt::format(
                "note: pair {}{} is overdamped (γ_n = {:.3g} γ_c); its t_c is the undamped "
                "π√(m/k), used for the time step\n",
                r.a == 0 ? "L" : "S", r.b == 0 ? "L" : "S", r.damping / r.critical_damping);
        }
    }
    out += fmt::format("time step: {:.6e} s ({}; stable up to {:.6e} s)\n", resolved.time_step,
                       config.dynamics.time_step > 0.0 ? "dynamics.time_step"
                                                        : "t_c/50 of the fastest pair",
                       max_stable_time_step(resolved.regimes));
    return out;
}

}  // namespace jamdem::cli
