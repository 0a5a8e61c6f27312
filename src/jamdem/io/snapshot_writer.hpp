#pragma once
/// Snapshot files for viewers, each particle with its state and its analysis (ids are tag + 1,
/// types species + 1, positions wrapped into the box, rows in tag order, full precision):
/// - LAMMPS text dump, "ITEM: ATOMS id type x y z radius vx vy vz contacts rattler" (OVITO maps
///   radius and vx vy vz to its Radius and Velocity properties and keeps the other columns by
///   name; jamdem analyze reads it back);
/// - legacy VTK polydata: POINTS with one VERTICES cell per point (so that viewers draw them),
///   and every per-particle array in one FIELD block of the point data (radius, species,
///   velocity, contacts, rattler), which VTK's legacy reader and ParaView load at their default
///   settings (Glyph filter, scale by radius).
/// contacts is the particle's contact count, rattler 1 for a particle outside the force network.
#include <cstdint>
#include <string>

#include "jamdem/analysis/state_analysis.hpp"
#include "jamdem/state/snapshot.hpp"

namespace jamdem {

/// `analysis` is analyze_state() of `snapshot`.
std::string lammps_dump_text(const Snapshot& snapshot, const StateAnalysis& analysis,
                             std::uint64_t timestep);
std::string vtk_text(const Snapshot& snapshot, const StateAnalysis& analysis);
/// The same file with its arrays in binary (legacy VTK "BINARY": big-endian doubles and 32-bit
/// ints): read without parsing, every value exact.
std::string vtk_binary(const Snapshot& snapshot, const StateAnalysis& analysis);

}  // namespace jamdem
