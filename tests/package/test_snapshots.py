"""A run's snapshots as viewers load them: VTK's legacy reader (python3-vtk9) at its default
settings sees points, vertices and every per-particle array; the LAMMPS dump has the same
columns, and both agree with the run's states.csv and with jamdem.analyze."""
import numpy as np
import pytest

import jamdem
from conftest import cli_small_run

from vtkmodules import vtkIOLegacy as vtk_io  # python3-vtk9, installed by scripts/setup.sh
from vtkmodules.util.numpy_support import vtk_to_numpy


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("snapshots") / "run"
    cli_small_run(d)
    return d


def read_vtk(path):
    reader = vtk_io.vtkPolyDataReader()  # default settings
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def test_vtk_snapshot_shows_its_arrays_at_reader_defaults(run_dir):
    states = jamdem.read_table(run_dir / "states.csv")
    state = states[states["index"] == 5][0]
    poly = read_vtk(run_dir / "snapshots" / "state_0005.vtk")
    dump = jamdem.read_lammps_dump(run_dir / "snapshots" / "state_0005.dump")
    n = len(dump)
    assert poly.GetNumberOfPoints() == n and poly.GetNumberOfVerts() == n
    data = poly.GetPointData()
    names = {data.GetArrayName(k) for k in range(data.GetNumberOfArrays())}
    assert names == {"radius", "species", "velocity", "contacts", "rattler"}
    arrays = {name: vtk_to_numpy(data.GetArray(name)) for name in names}
    order = np.argsort(dump.ids)  # the VTK file is in tag order
    np.testing.assert_array_equal(vtk_to_numpy(poly.GetPoints().GetData()), dump.positions[order])
    np.testing.assert_array_equal(arrays["radius"], dump.radii[order])
    np.testing.assert_array_equal(arrays["species"], dump.species[order])
    np.testing.assert_array_equal(arrays["velocity"], dump.velocities[order])
    # Contacts and rattlers are the analysis of the state: states.csv's row, and the state
    # analysed again from the dump.
    assert arrays["contacts"].sum() == 2 * state["contacts"]
    assert arrays["rattler"].sum() == state["rattlers"]
    again = jamdem.analyze(dump)
    np.testing.assert_array_equal(arrays["contacts"], again.contact_count[order])
    np.testing.assert_array_equal(arrays["rattler"], again.rattler[order].astype(int))
    assert again.phi == state["phi"]


def test_compressed_snapshots_hold_the_same_values(run_dir, tmp_path):
    # output.snapshot_format = compressed: the same run's snapshots as dump.gz, data.gz and a
    # binary VTK file, read by the same readers to the same values, and smaller.
    packed = tmp_path / "compressed"
    cli_small_run(packed, "--set", "output.snapshot_format=compressed")
    text, binary = run_dir / "snapshots", packed / "snapshots"
    assert sorted(p.name for p in binary.iterdir()) == sorted(
        p.name + ".gz" if p.suffix in (".dump", ".data") else p.name for p in text.iterdir())
    a, b = read_vtk(text / "state_0005.vtk"), read_vtk(binary / "state_0005.vtk")
    np.testing.assert_array_equal(vtk_to_numpy(a.GetPoints().GetData()),
                                  vtk_to_numpy(b.GetPoints().GetData()))
    assert b.GetNumberOfVerts() == a.GetNumberOfVerts()
    for name in ["radius", "species", "velocity", "contacts", "rattler"]:
        np.testing.assert_array_equal(vtk_to_numpy(a.GetPointData().GetArray(name)),
                                      vtk_to_numpy(b.GetPointData().GetArray(name)))
    plain = jamdem.read_lammps_dump(text / "state_0005.dump")
    gz = jamdem.read_lammps_dump(binary / "state_0005.dump.gz")
    np.testing.assert_array_equal(plain.positions, gz.positions)
    np.testing.assert_array_equal(plain.velocities, gz.velocities)
    assert (binary / "state_0005.dump.gz").stat().st_size < (text / "state_0005.dump").stat().st_size / 2
    assert (binary / "state_0005.vtk").stat().st_size < (text / "state_0005.vtk").stat().st_size


def test_dump_snapshot_has_the_same_columns(run_dir):
    with open(run_dir / "snapshots" / "state_0005.dump") as f:
        header = [line for line in f if line.startswith("ITEM: ATOMS")][0]
    assert header.split()[2:] == ["id", "type", "x", "y", "z", "radius", "vx", "vy", "vz",
                                  "contacts", "rattler"]
