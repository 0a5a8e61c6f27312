"""The examples of docs/python.md run headless and print what they promise."""
import os
import subprocess
import sys

from conftest import ROOT


def example(name, *args, cwd):
    path = os.pathsep.join(os.path.abspath(p) for p in os.environ.get("PYTHONPATH", "").split(
        os.pathsep) if p)
    r = subprocess.run([sys.executable, os.path.join(ROOT, "examples", name), *args],
                       capture_output=True, text=True, cwd=cwd, timeout=600,
                       env={**os.environ, "PYTHONPATH": path})
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_analyze_a_packing(tmp_path):
    out = example("analyze_a_packing.py", "--out", "c.png", cwd=tmp_path)
    assert "Z_LS = " in out and "Z_SL = " in out and "n_L = " in out and "n_S = " in out
    assert (tmp_path / "c.png").stat().st_size > 1000


def test_jamming_branch(tmp_path):
    out = example("jamming_branch.py", "--particles", "300", "--out", "b", cwd=tmp_path)
    assert "static states; phi_J = " in out
    assert (tmp_path / "b" / "n_vs_phi.png").stat().st_size > 1000
    assert (tmp_path / "b" / "run" / "states.csv").exists()
