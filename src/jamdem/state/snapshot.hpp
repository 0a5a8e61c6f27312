#pragma once
/// Snapshot: particles and the box they live in — what a random start produces, what files hold,
/// and what the analysis reads.
#include "jamdem/state/box.hpp"
#include "jamdem/state/particles.hpp"

namespace jamdem {

struct Snapshot {
    Particles particles;
    PeriodicBox box;
};

}  // namespace jamdem
