"""Tests of python/finite_size.py on made-up sweep directories.

    /usr/bin/python3 -m unittest discover -s tests/python
"""

import csv
import json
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
SCRIPT = os.path.join(ROOT, "python", "finite_size.py")
sys.path.insert(0, os.path.join(ROOT, "python"))

import finite_size  # noqa: E402,F401 (puts the built package on the path)
from jamdem.finite_size import (  # noqa: E402
    collapse, figure, fit_inverse_sqrt, fits, joined_points, plt, read_points, table)

PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable


def write_point(sweep, delta, xs, large, seed, phi_j, jump, second=False, complete=True,
                status="found"):
    d = os.path.join(sweep, "points", f"d{delta:g}_x{xs:g}_s{seed}_nl{large}")
    os.makedirs(d)
    summary = {
        "complete": complete, "seed": seed,
        "system": {"size_ratio": delta, "x_small_requested": xs, "large_particles": large,
                   "small_particles": 10 * large},
        "jamming": {"status": status, "phi_j": phi_j, "phi_j_resolution": 0.001,
                    "second_transition": second,
                    "n_large": 0.98, "n_small": 0.01},
    }
    if jump is not None:  # a branch without a candidate for a second transition has none
        summary["jamming"]["steepest_rise"] = {"phi_jc": phi_j + 0.02, "n_small_star": 0.9,
                                               "jump": jump}
    with open(os.path.join(d, "summary.json"), "w", encoding="utf-8") as f:
        json.dump(summary, f)


class FitTest(unittest.TestCase):
    def test_exact_data_give_the_parameters_and_no_error(self):
        large = [75, 75, 300, 300, 1200]
        phi = [0.80 - 0.3 / math.sqrt(n) for n in large]
        phi_inf, phi_err, a, a_err = fit_inverse_sqrt(large, phi)
        self.assertAlmostEqual(phi_inf, 0.80, places=12)
        self.assertAlmostEqual(a, 0.3, places=10)
        self.assertLess(phi_err, 1e-12)
        self.assertLess(a_err, 1e-10)

    def test_noisy_data_bracket_the_limit(self):
        rng = random.Random(3)
        misses, slopes = 0, []
        for _ in range(200):
            large = [75] * 3 + [300] * 3 + [1200] * 2
            phi = [0.78 + 0.2 / math.sqrt(n) + rng.gauss(0.0, 0.005) for n in large]
            phi_inf, phi_err, a, _ = fit_inverse_sqrt(large, phi)
            slopes.append(a)
            misses += abs(phi_inf - 0.78) > 2.0 * phi_err
        # Two standard errors hold the true limit in ~91 % of the fits (t with 6 dof).
        self.assertLess(misses, 30)
        self.assertAlmostEqual(sum(slopes) / len(slopes), -0.2, delta=0.02)

    def test_one_size_or_two_points_give_no_fit(self):
        self.assertTrue(all(math.isnan(v) for v in fit_inverse_sqrt([75, 75, 75], [0.7] * 3)))
        self.assertTrue(all(math.isnan(v) for v in fit_inverse_sqrt([75, 300], [0.7, 0.71])))


def branch(delta_phi, fall, phi_max=0.84, phi_min=0.80):
    """States from phi_max down to phi_min, in branch order, with n_S = fall(φ)."""
    count = int(round((phi_max - phi_min) / delta_phi))
    phi = [phi_max - k * delta_phi for k in range(count + 1)]
    return phi, [fall(p) for p in phi]


def logistic(width, centre=0.818, top=0.92, bottom=0.01):
    """n_S rising with φ from bottom to top, 10-90 % of the rise within `width`."""
    scale = width / (2.0 * math.log(9.0))
    return lambda p: bottom + (top - bottom) / (1.0 + math.exp(-(p - centre) / scale))


def write_branch(directory, large, seed, phi, n_small):
    os.makedirs(directory)
    with open(os.path.join(directory, "summary.json"), "w", encoding="utf-8") as f:
        json.dump({"complete": True, "seed": seed,
                   "system": {"size_ratio": 0.15, "x_small_requested": 0.2,
                              "large_particles": large, "small_particles": 74 * large}}, f)
    with open(os.path.join(directory, "states.csv"), "w", encoding="utf-8") as f:
        f.write("index,phi,n_large,n_small\n")
        for i, (p, n) in enumerate(zip(phi, n_small)):
            f.write(f"{i},{p!r},1,{n!r}\n")


class CollapseTest(unittest.TestCase):
    def test_a_step_is_narrower_than_the_spacing_of_the_states(self):
        for dphi in (0.002, 0.0005):
            phi, n = branch(dphi, lambda p: 0.92 if p > 0.8181 else 0.01)
            c = collapse(phi, n)
            self.assertAlmostEqual(c["width"], dphi, places=12)
            self.assertAlmostEqual(c["largest_drop"], 0.91)
            self.assertAlmostEqual(c["delta_phi"], dphi, places=12)
            self.assertLess(abs(c["phi"] - 0.8181), 0.5 * dphi)

    def test_a_smooth_fall_gives_its_own_width_once_resolved(self):
        w = 0.004
        expected = 2.0 * w / math.log(9.0)  # four logistic scales: 0.91 w
        resolved = []
        for dphi in (w / 5, w / 10):
            c = collapse(*branch(dphi, logistic(w)))
            self.assertAlmostEqual(c["width"], expected, delta=0.03 * w)
            self.assertLess(abs(c["phi"] - 0.818), dphi)
            resolved.append(c["width"])
        coarse = collapse(*branch(0.002, logistic(w)))  # Δφ = w/2: no steeper than a step
        self.assertGreater(coarse["width"], max(resolved))
        self.assertGreaterEqual(coarse["width"], 0.002)

    def test_binomial_noise_at_the_number_of_small_spheres_keeps_the_width(self):
        rng = random.Random(5)
        small, w = 22222, 0.004
        smooth = logistic(w)
        widths = []
        for _ in range(20):
            def noisy(p):
                q = smooth(p)
                return q + rng.gauss(0.0, math.sqrt(q * (1.0 - q) / small))
            widths.append(collapse(*branch(w / 5, noisy))["width"])
        self.assertAlmostEqual(sum(widths) / len(widths), 2.0 * w / math.log(9.0),
                               delta=0.05 * w)
        steps = []
        for _ in range(20):
            phi, n = branch(0.0005, lambda p: 0.92 if p > 0.8181 else 0.01)
            n = [q + rng.gauss(0.0, math.sqrt(q * (1.0 - q) / small)) for q in n]
            steps.append(collapse(phi, n)["width"])
        self.assertLess(max(steps), 0.0005 * 1.02)

    def test_a_branch_on_which_n_s_never_falls_has_none(self):
        self.assertIsNone(collapse([0.82, 0.81], [0.1, 0.2]))
        self.assertIsNone(collapse([0.82], [0.5]))

    def test_the_command_writes_one_row_per_branch(self):
        tmp = tempfile.mkdtemp(prefix="finite_size_collapse_")
        self.addCleanup(shutil.rmtree, tmp, True)
        sweep = os.path.join(tmp, "nl")
        write_point(sweep, 0.15, 0.2, 75, 1, 0.79, 0.8, second=True)
        write_point(sweep, 0.15, 0.2, 300, 1, 0.80, 0.5)
        runs = []
        for large, w in ((80, 0.0), (300, 0.004)):
            fall = (lambda p: 0.92 if p > 0.8181 else 0.01) if w == 0.0 else logistic(w)
            runs.append(os.path.join(tmp, f"nl{large}"))
            write_branch(runs[-1], large, 1, *branch(0.0005, fall))
        out = os.path.join(tmp, "out")
        r = subprocess.run([PYTHON, SCRIPT, sweep, "--branches", *runs, "--out", out],
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        path = os.path.join(out, "finite_size_collapse.csv")
        self.assertIn(path, r.stdout.splitlines())
        with open(path, encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([int(x["large"]) for x in rows], [80, 300])
        self.assertAlmostEqual(float(rows[0]["width"]), 0.0005, delta=1e-9)
        self.assertAlmostEqual(float(rows[1]["width"]), 2.0 * 0.004 / math.log(9.0),
                               delta=0.0002)
        bad = subprocess.run([PYTHON, SCRIPT, sweep, "--branches", os.path.join(tmp, "none"),
                              "--out", os.path.join(tmp, "o2")],
                             capture_output=True, text=True, timeout=300)
        self.assertEqual(bad.returncode, 2)
        self.assertEqual(len(bad.stderr.strip().splitlines()), 1, bad.stderr)
        self.assertIn("summary.json", bad.stderr)
        self.assertFalse(os.path.exists(os.path.join(tmp, "o2")))

    def test_the_figure_shows_each_branch_width_at_its_size(self):
        rows = [{"large": 80, "delta_phi": 0.002, "width": 0.0025},
                {"large": 300, "delta_phi": 0.002, "width": 0.0042},
                {"large": 300, "delta_phi": 0.0005, "width": 0.0009}]
        fig = figure([], [], rows)
        self.addCleanup(plt.close, fig)
        self.assertEqual(len(fig.axes), 3)
        panel = fig.axes[2]
        shown = [(float(x), float(y)) for line in panel.get_lines()
                 for x, y in zip(line.get_xdata(), line.get_ydata())]
        for r in rows:
            self.assertIn((r["large"], r["width"]), shown)
        levels = [[float(y) for y in line.get_ydata()] for line in panel.get_lines()]
        for spacing in (0.002, 0.0005):  # the width of a step at each spacing, dotted
            self.assertIn([spacing, spacing], levels)
        lo, hi = panel.get_xlim()
        self.assertLess(lo, 80)
        self.assertGreater(hi, 300)
        two = figure([{"size_ratio": 0.15, "x_small": 0.2, "large": 75}], [])
        self.addCleanup(plt.close, two)
        self.assertEqual(len(two.axes), 2)


class TableTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="finite_size_test_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_seeds_are_grouped_by_size_and_incomplete_points_skipped(self):
        a = os.path.join(self.tmp, "nl75")
        write_point(a, 0.15, 0.2, 75, 1, 0.79, 0.8, second=True)
        write_point(a, 0.15, 0.2, 75, 2, 0.81, 0.6, second=True)
        write_point(a, 0.15, 0.2, 75, 3, 0.99, 0.1, complete=False)
        write_point(a, 0.15, 0.2, 300, 1, 0.80, 0.7, second=False)
        rows = table(read_points(a))
        self.assertEqual([(r["large"], r["seeds"]) for r in rows], [(75, 2), (300, 1)])
        r = rows[0]
        self.assertAlmostEqual(r["phi_j_mean"], 0.80)
        self.assertAlmostEqual(r["phi_j_std"], math.sqrt(2) * 0.01)
        self.assertAlmostEqual(r["jump_mean"], 0.7)
        self.assertEqual(r["second_transition_count"], 2)
        self.assertAlmostEqual(r["phi_jc_mean"], 0.82)
        self.assertTrue(math.isnan(rows[1]["phi_j_std"]))  # one seed
        self.assertTrue(math.isnan(rows[1]["phi_jc_mean"]))  # no transition

    def test_a_branch_that_did_not_locate_phi_j_counts_as_a_seed_without_numbers(self):
        a = os.path.join(self.tmp, "nl75")
        write_point(a, 0.15, 0.2, 75, 1, 0.79, 0.8)
        write_point(a, 0.15, 0.2, 75, 2, 0.0, None, status="never_jammed")
        write_point(a, 0.15, 0.2, 300, 1, 0.80, 0.7)
        write_point(a, 0.15, 0.2, 1200, 1, 0.81, 0.7)
        rows = read_points(a)
        never = [r for r in rows if r["status"] == "never_jammed"]
        self.assertEqual(len(never), 1)
        self.assertTrue(math.isnan(never[0]["phi_j"]) and math.isnan(never[0]["jump"]))
        r = table(rows)[0]
        self.assertEqual(r["seeds"], 2)
        self.assertAlmostEqual(r["phi_j_mean"], 0.79)
        self.assertAlmostEqual(r["jump_mean"], 0.8)
        fit = fits(rows)[0]
        self.assertEqual(fit["points"], 3)
        self.assertTrue(math.isfinite(fit["phi_inf"]))

    def test_also_directories_join_at_the_studied_points_only(self):
        a, b, c = (os.path.join(self.tmp, n) for n in "abc")
        write_point(a, 0.15, 0.2, 75, 1, 0.79, 0.8)
        write_point(b, 0.28, 0.1, 300, 1, 0.70, 0.1)
        write_point(c, 0.15, 0.2, 80, 1, 0.80, 0.7)
        write_point(c, 0.5, 0.3, 6000, 1, 0.70, 0.1)
        rows = joined_points([read_points(a), read_points(b)], [read_points(c)])
        self.assertEqual(sorted((r["size_ratio"], r["x_small"], r["large"]) for r in rows),
                         [(0.15, 0.2, 75), (0.15, 0.2, 80), (0.28, 0.1, 300)])

    def test_the_command_writes_the_tables_and_the_figure(self):
        a = os.path.join(self.tmp, "nl")
        for large, phi in ((75, 0.76), (300, 0.77), (1200, 0.775)):
            for seed in (1, 2):
                write_point(a, 0.15, 0.2, large, seed, phi + 0.002 * seed, 0.7, second=True)
        out = os.path.join(self.tmp, "out")
        r = subprocess.run([PYTHON, SCRIPT, a, "--out", out], capture_output=True, text=True,
                           timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        for name in ("finite_size_table.csv", "finite_size_fits.csv", "finite_size.png",
                     "finite_size.pdf"):
            self.assertIn(os.path.join(out, name), r.stdout.splitlines())
        with open(os.path.join(out, "finite_size_fits.csv"), encoding="utf-8") as f:
            fit = list(csv.DictReader(f))
        self.assertEqual(len(fit), 1)
        self.assertEqual(fit[0]["points"], "6")
        self.assertGreater(float(fit[0]["phi_inf"]), 0.775)

    def test_a_directory_without_points_is_a_one_line_error(self):
        empty = os.path.join(self.tmp, "empty")
        os.makedirs(empty)
        for d in (empty, os.path.join(self.tmp, "missing")):
            r = subprocess.run([PYTHON, SCRIPT, d, "--out", os.path.join(self.tmp, "o")],
                               capture_output=True, text=True, timeout=300)
            self.assertEqual(r.returncode, 2)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
            self.assertIn(d, r.stderr)
            self.assertFalse(os.path.exists(os.path.join(self.tmp, "o")))


if __name__ == "__main__":
    unittest.main()
