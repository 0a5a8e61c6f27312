#pragma once
/// Snapshot files for viewers: LAMMPS text dump ("ITEM: ATOMS id type x y z radius", full
/// precision, OVITO reads it) and legacy VTK polydata with radius and species point data
/// (ParaView: Glyph filter, scale by radius). ids are tag + 1, types species + 1, positions
/// wrapped into the box.
#include <cstdint>
#include <string>

#include "jamdem/state/snapshot.hpp"

namespace jamdem {

std::string lammps_dump_text(const Snapshot& snapshot, std::uint64_t timestep);
std::string vtk_text(const Snapshot& snapshot);

}  // namespace jamdem
