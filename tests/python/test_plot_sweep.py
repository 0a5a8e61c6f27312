"""Tests of python/plot_sweep.py on made-up sweep directories.

    /usr/bin/python3 -m unittest discover -s tests/python
"""

import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCRIPT = os.path.join(ROOT, "python", "plot_sweep.py")
sys.path.insert(0, os.path.join(ROOT, "python"))
sys.path.insert(0, HERE)

import plot_sweep  # noqa: E402
import synthetic_sweep  # noqa: E402

PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable


def run(*args):
    return subprocess.run([PYTHON, SCRIPT, *args], capture_output=True, text=True, timeout=300)


class PlotSweepTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="plot_sweep_test_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def sweep(self, name="sweep", **kw):
        d = os.path.join(self.tmp, name)
        synthetic_sweep.make_sweep(d, **kw)
        return d

    def assert_files(self, out_dir, stems, stdout):
        for stem in stems:
            for ext in ("png", "pdf"):
                path = os.path.join(out_dir, f"{stem}.{ext}")
                self.assertTrue(os.path.isfile(path), f"missing {path}\n{stdout}")
                self.assertGreater(os.path.getsize(path), 1000, path)
                self.assertIn(path, stdout.splitlines(), "written path not printed")

    def test_full_sweep(self):
        d = self.sweep()
        r = run(d)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_files(os.path.join(d, "figures"),
                          ["fig1_jamming_diagram", "fig2_contacts_d0.15_x0.1",
                           "fig2_contacts_d0.28_x0.1", "fig2_contacts_d0.5_x0.1",
                           "fig3_fractions"], r.stdout)
        # No Fig. 2 for delta = 1.
        self.assertFalse(any(f.startswith("fig2_contacts_d1_")
                             for f in os.listdir(os.path.join(d, "figures"))))
        with open(os.path.join(d, "figures", "fig1_jamming_diagram.png"), "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open(os.path.join(d, "figures", "fig3_fractions.pdf"), "rb") as f:
            self.assertEqual(f.read(5), b"%PDF-")

    def test_out_and_fig2_options(self):
        d = self.sweep()
        out = os.path.join(self.tmp, "elsewhere")
        r = run(d, "--out", out, "--fig2", "0.15,0.21", "--fig2", "0.28,0.4",
                "--fig2", "0.9,0.5")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_files(out, ["fig1_jamming_diagram", "fig2_contacts_d0.15_x0.21",
                                "fig2_contacts_d0.28_x0.4", "fig3_fractions"], r.stdout)
        self.assertFalse(os.path.exists(os.path.join(out, "fig2_contacts_d0.15_x0.1.png")))
        skipped = [ln for ln in r.stdout.splitlines() if "skipping" in ln]
        self.assertEqual(len(skipped), 1, r.stdout)
        self.assertIn("0.9", skipped[0])

    def test_single_delta_single_seed_no_second_transition(self):
        d = self.sweep(deltas=(0.5,), x_smalls=(0.1, 0.4), seeds=(3,))
        r = run(d)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_files(os.path.join(d, "figures"),
                          ["fig1_jamming_diagram", "fig2_contacts_d0.5_x0.1", "fig3_fractions"],
                          r.stdout)

    def test_monodisperse_only(self):
        d = self.sweep(deltas=(1.0,), seeds=(1,))
        r = run(d)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_files(os.path.join(d, "figures"), ["fig1_jamming_diagram"], r.stdout)
        skipped = [ln for ln in r.stdout.splitlines() if "skipping" in ln]
        self.assertEqual(len(skipped), 2, r.stdout)  # Fig. 2 and Fig. 3, one line each

    def test_missing_data(self):
        d = self.sweep(states=False)
        os.remove(os.path.join(d, "furnas.csv"))
        r = run(d)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_files(os.path.join(d, "figures"), ["fig1_jamming_diagram", "fig3_fractions"],
                          r.stdout)
        skipped = [ln for ln in r.stdout.splitlines() if "skipping Fig. 2" in ln]
        self.assertEqual(len(skipped), 3, r.stdout)  # one per delta < 1, states.csv missing
        self.assertTrue(all("states.csv" in ln for ln in skipped))

    def test_missing_summary(self):
        d = self.sweep()
        os.remove(os.path.join(d, "summary.csv"))
        r = run(d)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_files(os.path.join(d, "figures"), ["fig2_contacts_d0.15_x0.1"], r.stdout)
        self.assertFalse(os.path.exists(os.path.join(d, "figures", "fig1_jamming_diagram.png")))
        self.assertEqual(len([ln for ln in r.stdout.splitlines() if "summary.csv" in ln]), 1)

    def check_bad(self, d, what):
        r = run(d)
        self.assertEqual(r.returncode, 2, f"{what}: {r.stdout}{r.stderr}")
        lines = [ln for ln in (r.stdout + r.stderr).splitlines() if ln.strip()]
        self.assertEqual(len(lines), 1, f"{what}: {lines}")
        self.assertIn("points.csv", lines[0], what)
        return lines[0]

    def test_bad_points(self):
        d = self.sweep(states=False)
        path = os.path.join(d, "points.csv")
        with open(path) as f:
            good = f.read()
        header, first = good.splitlines()[:2]
        fields = first.split(",")
        fields[header.split(",").index("phi_j")] = "abc"
        not_a_number = ",".join(fields)
        cases = {
            "truncated row": good + "0.15,0.1,1\n",
            "not a number": header + "\n" + not_a_number + "\n",
            "missing column": header.replace("phi_j,", "phi_x,") + "\n" + first + "\n",
            "empty": "",
            "header only": header + "\n",
        }
        for what, text in cases.items():
            with open(path, "w") as f:
                f.write(text)
            self.check_bad(d, what)
        os.remove(path)
        self.assertIn("no such file", self.check_bad(d, "missing"))
        self.assertIn("no such file", self.check_bad(os.path.join(self.tmp, "nowhere"),
                                                     "missing directory"))

    def test_read_csv_nan(self):
        path = os.path.join(self.tmp, "t.csv")
        with open(path, "w") as f:
            f.write("size_ratio,x_small,phi_jc,status,seed,second_transition\n"
                    "0.15,0.1,nan,found,1,0\n"
                    "0.15,0.2,NaN,found,2,1\n"
                    "0.15,0.3,0.75,never_jammed,1,1\n"
                    "0.15,0.4,,found,1,0\n")
        rows = plot_sweep.read_csv(path, ["size_ratio", "phi_jc"])
        self.assertEqual(len(rows), 4)
        self.assertTrue(math.isnan(rows[0]["phi_jc"]))
        self.assertTrue(math.isnan(rows[1]["phi_jc"]))
        self.assertTrue(math.isnan(rows[3]["phi_jc"]))
        self.assertEqual(rows[2]["phi_jc"], 0.75)
        self.assertEqual(rows[2]["status"], "never_jammed")
        self.assertEqual(rows[1]["seed"], 2)
        self.assertIsInstance(rows[1]["seed"], int)
        self.assertEqual(rows[1]["second_transition"], 1)
        self.assertTrue(math.isnan(plot_sweep.parse_float(" nan ")))
        self.assertEqual(plot_sweep.parse_float("1e-3"), 1e-3)
        # A key column must be finite; a required column must be in the header.
        with open(path, "w") as f:
            f.write("size_ratio,x_small\nnan,0.1\n")
        with self.assertRaises(plot_sweep.CsvError) as c:
            plot_sweep.read_csv(path, ["size_ratio"])
        self.assertIn(f"{path}:2", str(c.exception))
        with self.assertRaises(plot_sweep.CsvError):
            plot_sweep.read_csv(path, ["phi_j"])

    def test_default_fig2_choice(self):
        pts = [dict(size_ratio=d, x_small=x, seed=s) for d, x, s in
               [(0.15, 0.05, 1), (0.15, 0.12, 2), (0.15, 0.12, 1), (0.15, 0.3, 1),
                (0.3, 0.08, 2), (0.3, 0.12, 1), (1.0, 0.0, 1)]]
        self.assertEqual(plot_sweep.fig2_requests_default(pts), [(0.15, 0.12), (0.3, 0.08)])
        self.assertEqual(plot_sweep.pick_point(pts, 0.15, 0.12)["seed"], 1)
        self.assertEqual(plot_sweep.pick_point(pts, 0.3, 0.08)["seed"], 2)
        self.assertIsNone(plot_sweep.pick_point(pts, 0.3, 0.5))

    def test_fig3_delta_choice(self):
        def rows(*ds):
            return [dict(size_ratio=d) for d in ds]
        self.assertEqual(plot_sweep.fig3_deltas(rows(0.1, 0.15, 0.2, 0.28, 1.0)), [0.15, 0.28])
        self.assertEqual(plot_sweep.fig3_deltas(rows(0.15, 0.4, 0.5)), [0.15, 0.4])
        self.assertEqual(plot_sweep.fig3_deltas(rows(0.3, 0.5, 0.7, 1.0)), [0.3, 0.5])
        self.assertEqual(plot_sweep.fig3_deltas(rows(0.5, 1.0)), [0.5])
        self.assertEqual(plot_sweep.fig3_deltas(rows(1.0)), [])


if __name__ == "__main__":
    unittest.main()
