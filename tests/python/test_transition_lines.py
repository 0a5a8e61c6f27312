"""Tests of python/transition_lines.py on made-up sweep directories.

    /usr/bin/python3 -m unittest discover -s tests/python
"""

import csv
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCRIPT = os.path.join(ROOT, "python", "transition_lines.py")
sys.path.insert(0, os.path.join(ROOT, "python"))
sys.path.insert(0, HERE)

import transition_lines  # noqa: E402,F401 (puts the built package on the path)
from jamdem.lines import ABSENT, PRESENT, UNDECIDED, lines, presence  # noqa: E402
from jamdem.points import read_points  # noqa: E402
from test_finite_size import write_point  # noqa: E402

PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
GRID = [0.0, 0.04, 0.08, 0.10, 0.12, 0.14, 0.16, 0.18, 0.20, 0.22, 0.24, 0.30, 0.50, 1.0]


def peaked(xs, at=0.21):
    return 0.80 - 10.0 * (xs - at) ** 2


class LinesTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="transition_lines_test_")
        self.rng = random.Random(5)

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def diagram(self, directory, phi_j, transitions, deltas=(0.15, 0.2, 0.25), seeds=3,
                noise=0.002):
        """Points on GRID; transitions(delta, xs, seed) says which show a second one."""
        for d in deltas:
            for xs in GRID:
                for s in range(1, seeds + 1):
                    write_point(directory, d, xs, 100, s, phi_j(d, xs) +
                                self.rng.gauss(0.0, noise), 0.5,
                                second=transitions(d, xs, s))

    def test_presence_needs_two_thirds_of_the_seeds_and_two(self):
        self.assertEqual(presence(3, 2), PRESENT)
        self.assertEqual(presence(2, 2), PRESENT)
        self.assertEqual(presence(3, 1), ABSENT)
        self.assertEqual(presence(4, 2), ABSENT)
        self.assertEqual(presence(2, 0), ABSENT)
        self.assertEqual(presence(1, 1), UNDECIDED)
        self.assertEqual(presence(1, 0), UNDECIDED)

    def test_onset_and_ends_are_bracketed_by_the_grid(self):
        def transitions(d, xs, s):
            if d == 0.15:
                return 0.10 <= xs <= 0.20
            if d == 0.2:
                return xs == 0.14 and s <= 2  # two of three: present
            return xs == 0.14 and s == 1  # one of three: absent
        self.diagram(self.tmp, lambda d, xs: peaked(xs), transitions)
        rows, onset = lines(read_points(self.tmp))
        self.assertEqual(onset, (0.2, 0.25))
        by = {r["size_ratio"]: r for r in rows}
        self.assertEqual((by[0.15]["x_small_low_without"], by[0.15]["x_small_low"]), (0.08, 0.10))
        self.assertEqual((by[0.15]["x_small_high"], by[0.15]["x_small_high_without"]), (0.20, 0.22))
        self.assertEqual((by[0.2]["x_small_low"], by[0.2]["x_small_high"]), (0.14, 0.14))
        self.assertEqual([by[d]["line"] for d in (0.15, 0.2, 0.25)], [PRESENT, PRESENT, ABSENT])
        self.assertTrue(math.isnan(by[0.25]["x_small_low"]))

    def test_a_size_ratio_with_one_seed_decides_nothing(self):
        # δ = 0.2 has one seed so far, with a transition everywhere; δ = 0.25 three, none.
        self.diagram(self.tmp, lambda d, xs: peaked(xs), lambda d, xs, s: d == 0.15 and
                     xs == 0.2, deltas=(0.15, 0.25))
        self.diagram(self.tmp, lambda d, xs: peaked(xs), lambda d, xs, s: True, deltas=(0.2,),
                     seeds=1)
        rows, onset = lines(read_points(self.tmp))
        by = {r["size_ratio"]: r for r in rows}
        self.assertEqual(by[0.2]["line"], UNDECIDED)
        self.assertEqual(onset, (0.15, 0.25))
        self.assertTrue(math.isnan(by[0.2]["x_small_star"]))  # one seed: no error to give
        self.assertEqual(by[0.2]["x_small_star_flat"], 0)

    def test_the_maximum_is_found_within_its_errors_and_a_plateau_is_flat(self):
        def phi_j(d, xs):
            return peaked(xs) if d < 0.5 else 0.65 + 0.01 * xs  # rising to the grid's end
        self.diagram(self.tmp, phi_j, lambda d, xs, s: False, deltas=(0.15, 0.7))
        rows, onset = lines(read_points(self.tmp))
        self.assertTrue(math.isnan(onset[0]))
        peak, plateau = rows
        self.assertEqual(peak["x_small_star_flat"], 0)
        self.assertGreater(peak["x_small_star_err"], 0.0)
        self.assertGreater(peak["x_small_star_bootstrap_maxima"], 0.9)
        self.assertLess(abs(peak["x_small_star"] - 0.21), 3.0 * peak["x_small_star_err"] + 0.005)
        self.assertEqual(plateau["x_small_star_flat"], 1)
        self.assertTrue(math.isnan(plateau["x_small_star"]))

    def test_seeds_that_agree_to_the_last_state_leave_the_resolution_as_the_error(self):
        # Every seed's φ_J on the states' grid (Δφ = 0.002, φ_J ± 0.001), all alike: the
        # spread over seeds is nil, the maximum is located only as well as the grid allows.
        def on_grid(d, xs):  # a broad maximum: 0.0016 lower 0.04 away from it
            return round((0.80 - (xs - 0.19) ** 2) / 0.002) * 0.002
        self.diagram(self.tmp, on_grid, lambda d, xs, s: False, deltas=(0.15,), noise=0.0)
        rows, _ = lines(read_points(self.tmp))
        (peak,) = rows
        self.assertGreater(peak["x_small_star_err"], 0.004)  # nil without the grid
        self.assertLess(peak["x_small_star_bootstrap_maxima"], 1.0)
        self.assertLess(abs(peak["x_small_star"] - 0.19), 2.0 * peak["x_small_star_err"])

    def test_the_command_writes_one_row_per_size_ratio_and_is_reproducible(self):
        self.diagram(self.tmp, lambda d, xs: peaked(xs), lambda d, xs, s: d == 0.15 and
                     xs == 0.2)
        out = [os.path.join(self.tmp, f"lines{i}.csv") for i in (1, 2)]
        for path in out:
            r = subprocess.run([PYTHON, SCRIPT, self.tmp, "--out", path], capture_output=True,
                               text=True, timeout=300)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("onset between 0.15 and 0.2", r.stdout)
        with open(out[0], encoding="utf-8") as f:
            table = list(csv.DictReader(f))
        self.assertEqual([row["size_ratio"] for row in table], ["0.15", "0.2", "0.25"])
        with open(out[0], encoding="utf-8") as a, open(out[1], encoding="utf-8") as b:
            self.assertEqual(a.read(), b.read())

    def test_a_missing_directory_is_a_one_line_error(self):
        missing = os.path.join(self.tmp, "missing")
        r = subprocess.run([PYTHON, SCRIPT, missing], capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertIn(missing, r.stderr)


if __name__ == "__main__":
    unittest.main()
