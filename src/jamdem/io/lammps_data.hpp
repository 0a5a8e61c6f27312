#pragma once
/// Reading and writing LAMMPS data files with atom_style sphere
/// ("id type diameter density x y z [ix iy iz]", optional Velocities section), so that jamdem
/// and LAMMPS can start from the very same particles. Types 1, 2, ... map to species 0, 1, ...;
/// particles keep the file's order and tag = id − 1. Positions are shifted so the box starts at 0.
#include <cstdint>
#include <string>

#include "jamdem/state/snapshot.hpp"

namespace jamdem {

/// Throws InputError naming the file and line for anything malformed or truncated.
Snapshot read_lammps_data(const std::string& path);

/// The same for the file's text (decompressed); `origin` names it in errors.
Snapshot parse_lammps_data(std::string text, const std::string& origin);

/// The text of a data file LAMMPS' read_data takes (atom_style sphere, with Velocities, 17
/// digits, positions wrapped, ids = tag + 1, sorted by id). It declares at least 2 atom types,
/// so that scripts written for the bidisperse system (bench/peers/lammps/common.lmp groups
/// type 2) also read a monodisperse state.
std::string lammps_data_text(const Snapshot& snapshot, std::uint64_t timestep);

}  // namespace jamdem
