#pragma once
/// What `jamdem run` and `jamdem regimes` print about a system before running it: counts, the
/// regime of every species pair and the time step.
#include <string>

#include "jamdem/protocol/run.hpp"

namespace jamdem::cli {

std::string describe_system(const RunConfig& config, const ResolvedRun& resolved);

}  // namespace jamdem::cli
