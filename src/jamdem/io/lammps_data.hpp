#pragma once
/// Reading and writing LAMMPS data files with atom_style sphere
/// ("id type diameter density x y z [ix iy iz]", optional Velocities section), so that jamdem
/// and LAMMPS can start from the very same particles. Types 1, 2, ... map to species 0, 1, ...;
/// particles keep the file's order and tag = id − 1. Positions are shifted so the box starts at 0.
#include <string>

#include "jamdem/state/snapshot.hpp"

namespace jamdem {

/// Throws InputError naming the file and line for anything malformed or truncated.
Snapshot read_lammps_data(const std::string& path);

}  // namespace jamdem
