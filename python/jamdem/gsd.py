"""GSD files (HOOMD-blue's format) through python3-gsd's gsd.hoomd Snapshot API.

HOOMD's box is centred on the origin, [-L/2, L/2) per axis, and stores positions, diameters
and masses as float32. write_gsd() writes those standard fields (so that HOOMD, OVITO and
freud read the file) and, beside them, the exact float64 state in the log chunks
jamdem/position, jamdem/velocity, jamdem/radius, jamdem/mass, jamdem/species and
jamdem/box, which read_gsd() prefers: a jamdem packing round-trips bit for bit, a HOOMD one is
read at float32 precision.
"""
import os

import numpy as np

from . import _config, _jamdem

_LOG = "jamdem/"


def _snapshot_api():
    try:
        import gsd.hoomd
    except ImportError as e:  # pragma: no cover - setup.sh installs python3-gsd
        raise ImportError("jamdem's GSD support needs python3-gsd (apt-get install python3-gsd)") from e
    return gsd.hoomd


def write_gsd(packing, path, append=False):
    """Writes `packing` as one frame of the GSD file `path`, a new file or (append=True) a frame
    after those of an existing one. Types are named L, S (two species or fewer) or s0, s1, ...;
    typeid is the species."""
    hoomd = _snapshot_api()
    species = packing.species
    count = int(species.max()) + 1
    names = ["L", "S"][:count] if count <= 2 else [f"s{k}" for k in range(count)]
    box = packing.box
    snap = hoomd.Snapshot()
    snap.configuration.step = int(packing.timestep)
    snap.configuration.box = [box[0], box[1], box[2], 0.0, 0.0, 0.0]
    snap.particles.N = len(packing)
    snap.particles.types = names
    snap.particles.typeid = species.astype(np.uint32)
    snap.particles.position = (packing.positions - 0.5 * box).astype(np.float32)
    snap.particles.velocity = packing.velocities.astype(np.float32)
    snap.particles.diameter = (2.0 * packing.radii).astype(np.float32)
    snap.particles.mass = packing.masses.astype(np.float32)
    snap.log[_LOG + "position"] = packing.positions
    snap.log[_LOG + "velocity"] = packing.velocities
    snap.log[_LOG + "radius"] = packing.radii
    snap.log[_LOG + "mass"] = packing.masses
    snap.log[_LOG + "species"] = species.astype(np.int64)
    snap.log[_LOG + "box"] = box
    mode = "rb+" if append and os.path.exists(path) else "wb"
    with hoomd.open(name=os.fspath(path), mode=mode) as f:
        f.append(snap)


def read_gsd(path, frame=0):
    """Frame `frame` of the GSD file `path` as a jamdem.Packing. A file jamdem wrote gives back its
    packing exactly; another (HOOMD's) gives positions shifted to a box starting at 0, radii =
    diameter / 2, masses and velocities from the file, species by distinct radius (largest first),
    as jamdem.Packing does. A tilted box raises ValueError."""
    hoomd = _snapshot_api()
    with hoomd.open(name=_config.existing_path(path), mode="rb") as f:
        if not 0 <= frame < len(f):
            raise ValueError(f"frame = {frame} must be an index in [0, {len(f) - 1}]")
        snap = f[frame]
    log = snap.log
    if _LOG + "position" in log:
        p = _jamdem.Packing(log[_LOG + "position"], log[_LOG + "radius"], log[_LOG + "box"],
                            species=log[_LOG + "species"], velocities=log[_LOG + "velocity"],
                            masses=log[_LOG + "mass"], timestep=int(snap.configuration.step))
    else:
        box = np.asarray(snap.configuration.box, dtype=np.float64)
        if np.any(box[3:] != 0.0):
            raise ValueError(f"{path}: triclinic boxes are not supported (tilt factors "
                             f"{box[3:].tolist()})")
        lengths = box[:3]
        p = _jamdem.Packing(np.asarray(snap.particles.position, dtype=np.float64),
                            0.5 * np.asarray(snap.particles.diameter, dtype=np.float64),
                            np.stack([-0.5 * lengths, 0.5 * lengths]),
                            velocities=np.asarray(snap.particles.velocity, dtype=np.float64),
                            masses=np.asarray(snap.particles.mass, dtype=np.float64),
                            timestep=int(snap.configuration.step))
    return p
