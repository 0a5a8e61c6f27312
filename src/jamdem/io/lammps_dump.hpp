#pragma once
/// Reading LAMMPS text dump files ("dump custom"), the format in which LAMMPS and jamdem
/// exchange packings frame by frame (jamdem writes them with io/snapshot_writer.hpp). A frame is
///   ITEM: TIMESTEP / ITEM: NUMBER OF ATOMS / ITEM: BOX BOUNDS pp pp pp / ITEM: ATOMS col ...
/// with the columns in any order: id, type, positions as x y z (or xu yu zu, unwrapped) or
/// xs ys zs (or xsu ysu zsu, scaled by the box), radius or diameter; optional mass and vx vy vz.
/// Other columns (c_cont, ...) are kept by name as `extra`. Unknown ITEM sections (UNITS, TIME)
/// are skipped. Several frames per file; gzip read transparently. Only orthogonal fully
/// periodic boxes are accepted. Types 1, 2, ... map to species 0, 1, ...; particles keep the
/// file's order with tag = id − 1; positions are shifted to a box starting at 0 and wrapped.
/// Without a mass column, masses follow from `density`.
#include <cstdint>
#include <string>
#include <vector>

#include "jamdem/state/snapshot.hpp"

namespace jamdem {

struct DumpFrame {
    std::int64_t timestep = 0;
    Snapshot snapshot;
    std::vector<std::string> extra_names;        // columns not read into the snapshot
    std::vector<std::vector<double>> extra;      // extra[c][i]: column c of particle i
};

struct DumpReadOptions {
    double density = 2000.0;  // [kg/m^3], for masses when the file has no mass column
};

/// Every frame of the file. Throws InputError "file:line: what" for anything malformed or
/// truncated, and for a file without frames.
std::vector<DumpFrame> read_lammps_dump(const std::string& path,
                                        const DumpReadOptions& options = {});

/// The same for the file's text (decompressed); `origin` names it in errors.
std::vector<DumpFrame> parse_lammps_dump(std::string text, const std::string& origin,
                                         const DumpReadOptions& options = {});

}  // namespace jamdem
