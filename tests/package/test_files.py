"""Readers and writers: LAMMPS data and dump files, GSD round trips, I/O errors."""
import gzip
import os
import shutil

import numpy as np
import pytest

import jamdem
from conftest import DATA

DUMP = os.path.join(DATA, "lammps_frames.dump.gz")


def assert_same_packing(a, b, exact_masses=True):
    np.testing.assert_array_equal(a.positions, b.positions)
    np.testing.assert_array_equal(a.velocities, b.velocities)
    np.testing.assert_array_equal(a.radii, b.radii)
    np.testing.assert_array_equal(a.species, b.species)
    np.testing.assert_array_equal(a.box, b.box)
    if exact_masses:
        np.testing.assert_array_equal(a.masses, b.masses)
    else:
        np.testing.assert_allclose(a.masses, b.masses, rtol=1e-14)


def test_data_file_plain_and_gzip_agree():
    a = jamdem.read_lammps_data(os.path.join(DATA, "three_spheres.data"))
    b = jamdem.read_lammps_data(os.path.join(DATA, "three_spheres.data.gz"))
    assert len(a) == 3
    assert_same_packing(a, b)
    np.testing.assert_array_equal(np.sort(a.ids), [1, 2, 3])


def test_data_file_round_trip(tmp_path):
    p = jamdem.read_lammps_dump(DUMP, 1)
    jamdem.write_lammps_data(p, tmp_path / "p.data")
    assert not (tmp_path / "p.data.tmp").exists()
    q = jamdem.read_lammps_data(tmp_path / "p.data")
    # Masses travel as density and diameter: equal to round-off.
    assert_same_packing(p, q, exact_masses=False)
    np.testing.assert_array_equal(p.ids, q.ids)


def test_dump_frames_and_their_errors(tmp_path):
    first, second = jamdem.read_lammps_dump(DUMP, 0), jamdem.read_lammps_dump(DUMP, 1)
    assert len(first) == len(second) == 300 and first.timestep < second.timestep
    with pytest.raises(ValueError, match=r"frame = 2 must be an index in \[0, 1\]"):
        jamdem.read_lammps_dump(DUMP, frame=2)
    bad = tmp_path / "bad.dump"
    bad.write_text("hello\n")
    with pytest.raises(ValueError, match=r"bad.dump:1: expected an 'ITEM:' line"):
        jamdem.read_lammps_dump(bad)
    tri = tmp_path / "tri.dump"
    tri.write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\n"
                   "ITEM: BOX BOUNDS xy xz yz pp pp pp\n0 1 0\n0 1 0\n0 1 0\n"
                   "ITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 0.1\n")
    with pytest.raises(ValueError, match="triclinic boxes are not supported"):
        jamdem.read_lammps_dump(tri)


def test_io_failures_are_os_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        jamdem.read_lammps_dump(tmp_path / "none.dump")
    with pytest.raises(FileNotFoundError):
        jamdem.read_lammps_data(tmp_path / "none.data")
    with pytest.raises(FileNotFoundError):
        jamdem.read_gsd(tmp_path / "none.gsd")
    p = jamdem.read_lammps_dump(DUMP)
    with pytest.raises(OSError, match="cannot write"):
        jamdem.write_lammps_data(p, tmp_path / "no_such_dir" / "p.data")
    # A gzip file cut short is a read error, not a crash.
    cut = tmp_path / "cut.dump.gz"
    cut.write_bytes(open(DUMP, "rb").read()[:2000])
    with pytest.raises((OSError, ValueError)):
        jamdem.read_lammps_dump(cut)


def test_gsd_round_trip_is_exact(tmp_path):
    p = jamdem.read_lammps_dump(DUMP, 1)
    jamdem.write_gsd(p, tmp_path / "p.gsd")
    q = jamdem.read_gsd(tmp_path / "p.gsd")
    assert_same_packing(p, q)
    assert q.timestep == p.timestep
    assert jamdem.analyze(q).summary == jamdem.analyze(p).summary
    # Appended frames.
    jamdem.write_gsd(jamdem.read_lammps_dump(DUMP, 0), tmp_path / "p.gsd", append=True)
    assert_same_packing(jamdem.read_gsd(tmp_path / "p.gsd", frame=1), jamdem.read_lammps_dump(DUMP, 0))
    with pytest.raises(ValueError, match="frame = 2"):
        jamdem.read_gsd(tmp_path / "p.gsd", frame=2)


def test_gsd_standard_fields_are_what_hoomd_reads(tmp_path):
    import gsd.hoomd
    p = jamdem.read_lammps_dump(DUMP, 1)
    jamdem.write_gsd(p, tmp_path / "p.gsd")
    with gsd.hoomd.open(name=str(tmp_path / "p.gsd"), mode="rb") as f:
        s = f[0]
    assert s.particles.N == len(p) and s.particles.types == ["L", "S"]
    np.testing.assert_array_equal(s.particles.typeid, p.species)
    np.testing.assert_allclose(s.particles.diameter, 2 * p.radii, rtol=1e-7)
    half = 0.5 * p.box
    assert np.all(np.abs(s.particles.position) <= half * (1 + 1e-6))
    np.testing.assert_allclose(s.particles.position + half, p.positions, atol=1e-6 * p.box[0])


def test_gsd_from_hoomd(tmp_path):
    import gsd.hoomd
    s = gsd.hoomd.Snapshot()
    s.configuration.box = [2.0, 2.0, 2.0, 0, 0, 0]
    s.particles.N = 3
    s.particles.types = ["B", "A"]
    s.particles.typeid = [0, 1, 0]
    s.particles.position = [[-0.9, 0.0, 0.0], [0.1, 0.0, 0.0], [0.9, 0.5, -0.5]]
    s.particles.diameter = [0.2, 0.4, 0.2]
    with gsd.hoomd.open(name=str(tmp_path / "h.gsd"), mode="wb") as f:
        f.append(s)
    p = jamdem.read_gsd(tmp_path / "h.gsd")
    np.testing.assert_allclose(p.positions, [[0.1, 1.0, 1.0], [1.1, 1.0, 1.0], [1.9, 1.5, 0.5]],
                               atol=1e-6)
    np.testing.assert_array_equal(p.species, [1, 0, 1])  # by radius, largest first
    np.testing.assert_allclose(p.radii, [0.1, 0.2, 0.1], rtol=1e-6)
    s.configuration.box = [2.0, 2.0, 2.0, 0.1, 0, 0]
    with gsd.hoomd.open(name=str(tmp_path / "t.gsd"), mode="wb") as f:
        f.append(s)
    with pytest.raises(ValueError, match="triclinic"):
        jamdem.read_gsd(tmp_path / "t.gsd")
