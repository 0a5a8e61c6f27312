#pragma once
/// Health checks of a running simulation: a non-finite state, an overlap beyond
/// health.max_relative_overlap, or kinetic energy beyond N k_n (0.1 r_min)² stop the run with a
/// SimulationError naming the step, the particle or pair, and what to change (exit code 3).
/// They read the simulation and change nothing.
#include "jamdem/config/run_config.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/protocol/resolved_run.hpp"

namespace jamdem {

/// Throws SimulationError when `o` (observed on `sim` now) breaks a limit of config.health.
void check_health(Simulation& sim, const Observables& o, const RunConfig& config,
                  const ResolvedRun& resolved);

}  // namespace jamdem
