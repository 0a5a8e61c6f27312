"""jamdem for Python: jammed packings of frictionless spheres in numpy arrays (docs/python.md).

Units are SI throughout: metres, seconds, kilograms, newtons, pascals, joules. Boxes are
periodic and orthorhombic. A Packing keeps its positions wrapped into a box that starts at the
origin, [0, L) per axis: positions given with bounds (lo, hi) are shifted by -lo, and any
position (wrapped or unwrapped) is mapped into the box. Species 0 is the large one.

    Packing(positions, radii, box, species=None, velocities=None, masses=None, density=2000.0)
    read_lammps_dump(path, frame=0), read_lammps_data(path), write_lammps_data(packing, path)
    read_gsd(path, frame=0), write_gsd(packing, path)
    analyze(packing, ...) -> Analysis          the numbers of `jamdem analyze`, bit for bit
    minimize(packing, ...) -> (Packing, dict)   FIRE energy minimisation at fixed box
    jamming_point(branch) -> dict               phi_J, phi_J^c of a decompression branch
    run(config, directory), sweep(config, directory) -> RunResult, SweepResult
    furnas(x_small, phi_rcp=0.64)               the Furnas limit delta -> 0 (paper Eq. 1)

Bad input raises ValueError with the message the CLI gives, unreadable or unwritable files
OSError, a run going wrong jamdem.SimulationError (a RuntimeError).
"""
import os
import warnings

import numpy as np

try:
    from . import _jamdem
except ImportError as e:  # the sources of python/jamdem without a build
    raise ImportError("jamdem: the compiled module _jamdem is missing: build it with "
                      "`bash scripts/build.sh` and use PYTHONPATH=build/release/python, or "
                      "install it with `cmake --install build/release`") from e
from . import _config
from ._commit import commit as _commit
from .gsd import read_gsd, write_gsd

__version__ = _jamdem.version + (f"+g{_commit}" if _commit else "")
__all__ = ["Packing", "Analysis", "RunResult", "SweepResult", "SimulationError", "analyze",
           "read_lammps_dump", "read_lammps_data", "write_lammps_data", "read_gsd", "write_gsd",
           "run", "sweep", "minimize", "jamming_point", "furnas"]

Packing = _jamdem.Packing
Packing.__doc__ = """A periodic packing of spheres, held by the library (arrays come out as copies).

    Packing(positions, radii, box, species=None, velocities=None, masses=None, density=2000.0,
            timestep=0)

positions (N, 3) [m], wrapped or unwrapped; radii (N,) [m] > 0; box: lengths (3,) [m], or
bounds (lo, hi) of shape (2, 3) (LAMMPS boxes need not start at 0); a (3, 3) box matrix is
refused (triclinic). species (N,) integers in [0, 254], by default the distinct radii (relative
tolerance 1e-6), largest first: two sizes give 0 = large, 1 = small. velocities (N, 3) [m/s],
default 0; masses (N,) [kg], default density [kg/m^3] x sphere volume. Real dtypes (ints,
floats) are converted to float64; NaN or Inf, wrong shapes, other dtypes and non-positive radii
or masses raise ValueError.

Attributes (numpy copies): positions (wrapped into [0, L)), velocities, radii, masses,
species, ids (tag + 1, as in the files), box (lengths), phi, timestep; len(packing) is N.
"""
SimulationError = _jamdem.SimulationError


def read_lammps_dump(path, frame=0, density=2000.0):
    """Frame `frame` (0-based) of a LAMMPS text dump (plain or gzip) as a Packing.

    Columns in any order: id, type, x y z (or xu yu zu, or scaled xs ys zs), radius or
    diameter, optional mass and vx vy vz. Types 1, 2, ... become species 0, 1, ...; positions
    are shifted to a box starting at 0 and wrapped; without a mass column masses are density
    [kg/m^3] x sphere volume. Only orthogonal, fully periodic boxes are accepted."""
    return _jamdem.read_lammps_dump(_config.existing_path(path), int(frame), float(density))


def read_lammps_data(path):
    """A LAMMPS data file with atom_style sphere (plain or gzip) as a Packing (velocities from
    its Velocities section; masses from diameter and density)."""
    return _jamdem.read_lammps_data(_config.existing_path(path))


def write_lammps_data(packing, path):
    """Writes `packing` as a LAMMPS data file (atom_style sphere, 17 digits), atomically; LAMMPS'
    read_data and read_lammps_data() read it back."""
    _jamdem.write_lammps_data(packing, os.fspath(path))


class Analysis:
    """What analyze() measures on one packing.

    Contacts (each once, i < j, indices into the packing's arrays): i, j, overlap [m] = R_i + R_j
    - |r_ij|, force [N] (the contact law's normal force, positive = repulsive). Per particle:
    contact_count, rattler (bool; fewer than min_contacts contacts within the remaining
    network, removed iteratively). z_nm (S x S): Z_nm = C_nm / N_n, where C_nm counts the
    contact ends of species-n particles touching species m. Scalars: z (all particles), z_mix,
    z_star (Z* of the non-rattlers), n_large, n_small (fractions of each species in the force
    network, species 0 and 1; n_small is 0 with one species), phi, contacts, rattlers, pressure,
    virial_pressure [Pa], pressure_dimensionless = p d_L / k_n, potential_energy, kinetic_energy
    [J], max_relative_overlap. `summary` is the dict `jamdem analyze --json` writes per frame,
    and the scalars are read from it.
    """

    def __init__(self, raw):
        self.summary = raw["summary"]
        self.i, self.j = raw["i"], raw["j"]
        self.overlap, self.force = raw["overlap"], raw["force"]
        self.contact_count = raw["contact_count"]
        self.rattler = raw["rattler"]
        self.z_nm = raw["z_nm"]
        self._text = raw["text"]
        s = self.summary
        species = s["species"]
        names = list(species)
        self.phi = s["phi"]
        self.contacts = s["contacts"]
        self.rattlers = s["rattlers"]
        self.z = s["z"]
        self.z_mix = s["z_mix"]
        self.z_star = s["z_network"]
        self.n_large = species[names[0]]["fraction_in_network"]
        self.n_small = species[names[1]]["fraction_in_network"] if len(names) > 1 else 0.0
        self.pressure = s["pressure"]
        self.virial_pressure = s["virial_pressure"]
        self.pressure_dimensionless = s["pressure_dimensionless"]
        self.potential_energy = s["potential_energy"]
        self.kinetic_energy = s["kinetic_energy"]
        self.max_relative_overlap = s["max_relative_overlap"]

    def __repr__(self):
        return self._text


def analyze(packing, stiffness=1e5, damping=1.0, law="linear", threshold=0.0,
            large_diameter=0.0, min_contacts=4, strain_rate=0.0):
    """Contacts, partial contact numbers, rattlers, pressure and energies of `packing`, with the
    numbers of `jamdem analyze` (same defaults: the paper's material).

    stiffness: k_n [N/m] (law "hertz": [N/m^1.5]); damping: gamma_n [kg/s] (enters through
    the velocities); law: "linear" (f = k_n a + gamma_n da/dt) or "hertz"
    (f = k_n a^1.5 + gamma_n da/dt); threshold: a contact needs overlap > this [m];
    large_diameter: d_L [m] for p d_L / k_n (0: twice the largest radius); min_contacts: the
    rattler rule (d + 1 = 4); strain_rate [1/s]: the affine part of the overlap rate of a
    deforming box. Returns an Analysis."""
    return Analysis(_jamdem.analyze(packing, float(stiffness), float(damping), str(law),
                                    float(threshold), float(large_diameter), int(min_contacts),
                                    float(strain_rate)))


def minimize(packing, stiffness=1e5, law="linear", force_ratio=1e-4, max_steps=200000,
             time_step=0.0, threads=1):
    """FIRE 2.0 energy minimisation of `packing` at fixed box (dashpots and drag ignored), until
    the RMS net force is force_ratio x the mean contact force or no contact is left, at most
    max_steps steps. time_step [s]: 0 = t_c/50 of the fastest pair (as a run's default); the
    result does not depend on threads. Returns (minimised Packing, dict with steps, converged,
    time_step, potential_energy [J], pressure [Pa], contacts)."""
    return _jamdem.minimize(packing, float(stiffness), str(law), float(force_ratio),
                            int(max_steps), float(time_step), int(threads))


def _column(branch, *names):
    for name in names:
        try:
            return np.asarray(branch[name], dtype=np.float64)
        except (KeyError, ValueError, IndexError):
            continue
    raise ValueError(f"branch: no column {' or '.join(names)}")


def jamming_point(branch):
    """phi_J, its pressure cross-check and the second transition phi_J^c of a decompression branch
    (docs/analysis.md), as the dict of `jamdem analyze --branch --json` ("branch").

    branch: a structured array or dict of arrays with phi, n_large (n_L), n_small (n_S),
    z_network (Z*) and pressure_scaled (or pressure), one entry per static state, e.g.
    run(...).states or states.csv read with numpy."""
    phi = _column(branch, "phi")
    return _jamdem.jamming_point(phi, _column(branch, "n_large", "n_L"),
                                 _column(branch, "n_small", "n_S"),
                                 _column(branch, "z_network", "Z*"),
                                 _column(branch, "pressure_scaled", "pressure"))


def furnas(x_small, phi_rcp=0.64):
    """The Furnas limit delta -> 0 (paper Eq. 1): phi_J at small-particle volume fraction x_small
    in [0, 1], for random close packing phi_rcp in (0, 1). Arrays give arrays."""
    x = np.asarray(x_small, dtype=np.float64)
    out = np.vectorize(lambda v: _jamdem.furnas(float(v), float(phi_rcp)), otypes=[float])(x)
    return float(out) if out.ndim == 0 else out


def read_table(path):
    """A jamdem CSV table (states.csv, points.csv, ...) as a numpy structured array; integer
    columns as int64, numbers as float64 (17 digits: exact), text as str."""
    table = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
    return np.atleast_1d(table)


class _Tables:
    def to_pandas(self):
        """The main table as a pandas DataFrame (needs pandas)."""
        import pandas
        return pandas.DataFrame(self._main())


class RunResult(_Tables):
    """A finished run: states (structured array of states.csv: one row per static state, in
    branch order), jamming (dict: phi_j, phi_jc, ... as in summary.json), directory, resumed,
    already_complete, wall_seconds."""

    def __init__(self, directory, raw):
        self.directory = directory
        self.states = read_table(os.path.join(directory, "states.csv"))
        self.jamming = raw["jamming"]
        self.resumed = raw["resumed"]
        self.already_complete = raw["already_complete"]
        self.wall_seconds = raw["wall_seconds"]

    def _main(self):
        return self.states


class SweepResult(_Tables):
    """A finished sweep: points, summary and furnas (structured arrays of points.csv,
    summary.csv, furnas.csv) and directory."""

    def __init__(self, directory):
        self.directory = directory
        self.points = read_table(os.path.join(directory, "points.csv"))
        self.summary = read_table(os.path.join(directory, "summary.csv"))
        self.furnas = read_table(os.path.join(directory, "furnas.csv"))

    def _main(self):
        return self.points


def run(config=None, directory=None, progress=None):
    """One packing as `jamdem run` makes it: random start, compression, decompression, static
    states, analysis, written to `directory` (default: the config's output.directory).

    config: None (the paper's defaults), a TOML file's path, or a dict {section: {key: value}}
    with the keys of docs/config.md. progress: called with a RunProgress (phase, phi,
    steps_per_second, eta_seconds, states) about twice a second. The run executes without the
    GIL. Ctrl-C (or an exception in `progress`) stops it within a moment and raises
    KeyboardInterrupt (or that exception); the directory keeps the run's last checkpoint, and
    the same call resumes from there, with results identical to an uninterrupted run. A
    finished run is read back. Returns a RunResult."""
    path, sets = _config.overrides(config)
    if directory is not None:
        sets.append(f"output.directory={_config.toml_value(os.fspath(directory), 'directory')}")
    raw = _jamdem.run(path, sets, progress)
    result = RunResult(raw["directory"], raw)
    stopped = result.states["phi"][result.states["converged"] == 0]
    if len(stopped):
        # As `jamdem run` says it: such a state is not static (docs/results.md).
        warnings.warn(f"{len(stopped)} static states stopped at relaxation.max_steps before "
                      f"converging (phi = {', '.join(f'{p:.4f}' for p in stopped)}): their "
                      "contacts and n_L, n_S are not those of a static state; raise "
                      "relaxation.max_steps", RuntimeWarning, stacklevel=2)
    return result


def sweep(config, directory=None, jobs=1, progress=None, tables_only=False):
    """One run per (delta, X_S, seed), as `jamdem sweep` (docs/sweep.md), `jobs` at a time.

    config: a sweep file's path or a dict with a "sweep" table (size_ratios, x_small, seeds,
    ...) and the run's sections. directory overrides sweep.directory. progress: called with a
    SweepProgress (done, total, eta_seconds) after every finished point. Ctrl-C and resuming as
    for run(). tables_only: compute nothing, only tabulate the points already finished in the
    directory (`jamdem sweep --tables-only`; ValueError if it has no points/ directory or a
    point there holds a run of another configuration). Returns a SweepResult."""
    path, sets = _config.overrides(config)
    if directory is not None:
        sets.append(f"sweep.directory={_config.toml_value(os.fspath(directory), 'directory')}")
    if tables_only:
        return SweepResult(_jamdem.sweep_tables(path, sets))
    return SweepResult(_jamdem.sweep(path, sets, int(jobs), progress))
