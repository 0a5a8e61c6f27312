"""jamdem.analyze against `jamdem analyze --json`, closed forms and brute-force twins; minimize,
jamming_point, furnas; every bad input."""
import math
import os

import numpy as np
import pytest

import jamdem
from conftest import DATA, cli_analyze

DUMP = os.path.join(DATA, "lammps_frames.dump.gz")
K_N = 1e5


def cli_frame(json_frame):
    return {k: v for k, v in json_frame.items() if k not in ("frame", "file", "timestep")}


@pytest.mark.parametrize("frame", [0, 1])
def test_analyze_equals_the_cli_bit_for_bit(frame, tmp_path):
    expected = cli_frame(cli_analyze(DUMP, tmp_path)["frames"][frame])
    a = jamdem.analyze(jamdem.read_lammps_dump(DUMP, frame=frame))
    assert a.summary == expected  # every number, exactly
    assert a.contacts == expected["contacts"] and a.rattlers == expected["rattlers"]
    assert a.z_star == expected["z_network"] and a.pressure == expected["pressure"]
    assert a.n_large == expected["species"]["L"]["fraction_in_network"]
    assert a.n_small == expected["species"]["S"]["fraction_in_network"]
    assert a.z_nm[0, 1] == expected["z_partial"]["LS"]
    assert a.z_nm[1, 0] == expected["z_partial"]["SL"]


def test_options_reach_the_analysis_as_on_the_cli(tmp_path):
    expected = cli_frame(cli_analyze(DUMP, tmp_path, "--frame", 1, "--threshold", 1e-6,
                                     "--stiffness", 2e5, "--damping", 0.5,
                                     "--large-diameter", 0.004)["frames"][0])
    a = jamdem.analyze(jamdem.read_lammps_dump(DUMP, 1), stiffness=2e5, damping=0.5,
                       threshold=1e-6, large_diameter=0.004)
    assert a.summary == expected


def test_a_packing_made_from_arrays_is_the_one_read():
    p = jamdem.read_lammps_dump(DUMP)
    q = jamdem.Packing(p.positions, p.radii, p.box, species=p.species, velocities=p.velocities,
                       masses=p.masses)
    assert jamdem.analyze(q).summary == jamdem.analyze(p).summary
    # Species default to the distinct radii, largest first: here types 1 (large), 2 (small).
    np.testing.assert_array_equal(jamdem.Packing(p.positions, p.radii, p.box).species, p.species)
    # Bounds (lo, hi) shift the box to the origin; positions come back wrapped.
    lo = np.array([-1.0, 2.0, 0.5])
    shifted = jamdem.Packing(p.positions + lo, p.radii, np.stack([lo, lo + p.box]))
    np.testing.assert_allclose(shifted.positions, p.positions, atol=1e-12)
    assert np.all((shifted.positions >= 0) & (shifted.positions < p.box))


def test_contact_arrays_are_consistent_with_the_totals():
    p = jamdem.read_lammps_dump(DUMP, 1)
    a = jamdem.analyze(p)
    n = len(p)
    assert len(a.i) == a.contacts and np.all(a.i < a.j)
    np.testing.assert_array_equal(np.bincount(a.i, minlength=n) + np.bincount(a.j, minlength=n),
                                  a.contact_count)
    # Brute force: every pair's minimum-image overlap.
    d = p.positions[:, None, :] - p.positions[None, :, :]
    d -= p.box * np.round(d / p.box)
    r = np.sqrt((d ** 2).sum(-1))
    alpha = p.radii[:, None] + p.radii[None, :] - r
    ii, jj = np.nonzero(np.triu(alpha > 0, 1))
    np.testing.assert_array_equal(ii, a.i)
    np.testing.assert_array_equal(jj, a.j)
    np.testing.assert_allclose(a.overlap, alpha[ii, jj], rtol=1e-9)
    # Linear law with the dashpot: f = k α + γ dα/dt; virial and energy sums.
    dist = p.radii[a.i] + p.radii[a.j] - a.overlap
    volume = np.prod(p.box)
    assert np.sum(a.force * dist) / (3 * volume) == pytest.approx(a.virial_pressure, rel=1e-10)
    assert np.sum(0.5 * K_N * a.overlap ** 2) == pytest.approx(a.potential_energy, rel=1e-10)
    # Rattlers: the 4-core of the contact graph, removed one by one.
    alive = np.ones(n, bool)
    changed = True
    while changed:
        keep = alive[a.i] & alive[a.j]
        deg = np.bincount(a.i[keep], minlength=n) + np.bincount(a.j[keep], minlength=n)
        changed = bool(np.any(alive & (deg < 4)))
        alive &= deg >= 4
    np.testing.assert_array_equal(a.rattler, ~alive)
    assert a.rattlers == int(a.rattler.sum())
    n_large = np.sum(p.species == 0)
    assert a.n_large == np.sum(alive & (p.species == 0)) / n_large
    # N_L Z_LS = N_S Z_SL.
    assert n_large * a.z_nm[0, 1] == pytest.approx(np.sum(p.species == 1) * a.z_nm[1, 0])


def lattice(radius=0.501, side=6):
    g = np.arange(side) + 0.5
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    positions = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    return jamdem.Packing(positions, np.full(len(positions), radius), [side] * 3)


def test_simple_cubic_lattice_closed_form():
    a = jamdem.analyze(lattice())  # at rest: f = k_n α on each of 3 N contacts at r = 1
    assert a.contacts == 3 * 216 and a.z == 6.0 and a.rattlers == 0 and a.z_star == 6.0
    np.testing.assert_allclose(a.force, K_N * 0.002, rtol=1e-9)
    assert a.pressure == pytest.approx(3 * 216 * K_N * 0.002 / (3 * 216), rel=1e-9)
    assert a.n_large == 1.0 and a.n_small == 0.0
    loose = jamdem.analyze(lattice(radius=0.499))
    assert loose.contacts == 0 and loose.rattlers == 216 and loose.pressure == 0.0


def test_minimize_removes_an_isolated_overlap():
    p = jamdem.Packing([[0.010, 0.01, 0.01], [0.0115, 0.01, 0.01], [0.004, 0.004, 0.004]],
                       [1e-3, 1e-3, 1e-3], [0.02, 0.02, 0.02])
    assert jamdem.analyze(p).contacts == 1
    q, info = jamdem.minimize(p)
    assert info["converged"] and info["contacts"] == 0 and info["steps"] > 0
    assert jamdem.analyze(q).contacts == 0
    np.testing.assert_allclose(q.positions[2], p.positions[2], atol=1e-15)  # untouched


def test_minimize_relaxes_a_jammed_packing_without_threads_changing_it():
    p = jamdem.read_lammps_dump(DUMP, 1)
    q1, i1 = jamdem.minimize(p, threads=1)
    q2, i2 = jamdem.minimize(p, threads=2)
    assert i1["converged"] and i1 == i2
    np.testing.assert_array_equal(q1.positions, q2.positions)
    assert i1["potential_energy"] <= jamdem.analyze(p).potential_energy


def test_jamming_point_brackets_the_network():
    phi = np.arange(0.630, 0.650, 0.002)
    n_large = np.where(phi > 0.6405, 0.9, 0.0)
    branch = {"phi": phi, "n_large": n_large, "n_small": np.zeros_like(phi),
              "z_network": np.where(n_large > 0, 6.1, 0.0),
              "pressure_scaled": np.maximum(phi - 0.6405, 0) * 1e-2}
    j = jamdem.jamming_point(branch)
    assert j["status"] == "found"
    assert j["phi_j"] == pytest.approx((phi[5] + phi[6]) / 2)
    assert j["phi_j_resolution"] == pytest.approx((phi[6] - phi[5]) / 2)
    with pytest.raises(ValueError, match="same phi"):
        jamdem.jamming_point({**branch, "phi": np.full_like(phi, 0.64)})
    with pytest.raises(ValueError, match="n_large"):
        jamdem.jamming_point({"phi": phi})


def test_furnas_closed_form():
    assert jamdem.furnas(0.0) == pytest.approx(0.64)
    assert jamdem.furnas(1.0) == pytest.approx(0.64)
    x_star = (1 - 0.64) / (2 - 0.64)
    assert jamdem.furnas(x_star) == pytest.approx(0.64 * (2 - 0.64))
    np.testing.assert_allclose(jamdem.furnas([0.1, 0.5]), [0.64 / 0.9, 0.64 / (0.64 + 0.36 * 0.5)])
    with pytest.raises(ValueError, match="phi_rcp"):
        jamdem.furnas(0.1, phi_rcp=1.2)
    with pytest.raises(ValueError, match="x_small"):
        jamdem.furnas(1.5)


POS = np.array([[0.1, 0.1, 0.1], [0.3, 0.1, 0.1]])
RAD = np.array([0.05, 0.05])
BOX = np.array([1.0, 1.0, 1.0])


@pytest.mark.parametrize("kwargs, message", [
    (dict(positions=POS[:, :2]), r"positions: shape \(2, 2\) must be \(N, 3\)"),
    (dict(positions=POS.astype(complex)), "positions: dtype complex128 is not a real number"),
    (dict(positions=np.array([["a", "b", "c"]] * 2)), "positions: dtype <U1 is not a real"),
    (dict(positions=[[0.1, np.nan, 0.1], [0.3, 0.1, 0.1]]), "positions: particle 0: 'nan' is not a finite"),
    (dict(positions=[[0.1, 0.1, 0.1], [np.inf, 0.1, 0.1]]), "positions: particle 1: 'inf' is not a finite"),
    (dict(radii=[0.05]), r"radii: shape \(1,\) must be \(2,\)"),
    (dict(radii=[0.05, 0.0]), "radius and mass must be positive"),
    (dict(radii=[0.05, -1.0]), "radius and mass must be positive"),
    (dict(masses=[1.0, 0.0]), "radius and mass must be positive"),
    (dict(box=np.eye(3)), "triclinic boxes are not supported"),
    (dict(box=[1.0, 1.0]), r"box: shape \(2,\) must be"),
    (dict(box=[1.0, -1.0, 1.0]), "hi > lo"),
    (dict(box=[[0, 0, 0], [1, 1, np.nan]]), "box: particle 1: 'nan'"),
    (dict(species=[0, 1.5]), "species: particle 1: 1.5 is not an integer"),
    (dict(velocities=[[0, 0, 0]]), r"velocities: shape \(1, 3\) must be \(2, 3\)"),
    (dict(density=0.0), "density"),
    (dict(positions=np.zeros((0, 3)), radii=np.zeros(0)), "at least one particle"),
])
def test_bad_packings_raise_value_error(kwargs, message):
    args = dict(positions=POS, radii=RAD, box=BOX)
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        jamdem.Packing(**args)


def test_integer_positions_are_accepted():
    p = jamdem.Packing(np.array([[1, 1, 1], [3, 1, 1]]), [0.5, 0.5], [6, 6, 6])
    assert p.positions.dtype == np.float64
    assert p.phi == pytest.approx(2 * 4 / 3 * math.pi * 0.5 ** 3 / 216)


def test_a_box_narrower_than_a_sphere_is_the_cli_message():
    p = jamdem.Packing(POS, [0.6, 0.3], BOX)
    with pytest.raises(ValueError, match="is below the largest diameter"):
        jamdem.analyze(p)


@pytest.mark.parametrize("kwargs, message", [
    (dict(stiffness=0.0), "stiffness = 0 must be > 0"),
    (dict(damping=-1.0), "damping"),
    (dict(law="plastic"), 'law = "plastic" must be one of'),
    (dict(threshold=-1.0), "threshold"),
    (dict(threshold=math.nan), "threshold"),
    (dict(large_diameter=-1.0), "large_diameter"),
    (dict(min_contacts=0), "min_contacts"),
])
def test_bad_analysis_options_raise_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        jamdem.analyze(lattice(), **kwargs)


def test_bad_minimize_options_raise_value_error():
    with pytest.raises(ValueError, match="force_ratio"):
        jamdem.minimize(lattice(), force_ratio=0.0)
    with pytest.raises(ValueError, match="time_step"):
        jamdem.minimize(lattice(), time_step=1.0)
    with pytest.raises(TypeError):
        jamdem.analyze("not a packing")
