"""Shared helpers of the Python package's tests (run by ctest with PYTHONPATH=build/.../python
and JAMDEM_CLI naming the CLI built beside it)."""
import json
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "tests", "data")
CONFIGS = os.path.join(ROOT, "configs")

# A small dynamic run (seconds): configs/quickstart.toml at N = 300, as the CLI's
# kill-and-resume test runs it, with a snapshot every 5 states.
SMALL_RUN = {
    "system": {"particles": 300, "size_ratio": 1.0, "seed": 1},
    "protocol": {"compression_rate": 1e-2, "decompression_rate": 1e-3, "phi_max": 0.75,
                 "phi_end": 0.62, "delta_phi": 0.002},
    "relaxation": {"max_steps": 50000},
    "output": {"snapshot_every": 5, "checkpoint_every": 3000},
}


def cli_path():
    path = os.environ.get("JAMDEM_CLI", os.path.join(ROOT, "build", "release", "apps", "jamdem",
                                                     "jamdem"))
    if not os.path.exists(path):
        pytest.fail(f"the CLI {path} is not built (set JAMDEM_CLI)")
    return path


def cli(*args):
    """Runs the CLI; returns its stdout, failing the test on a non-zero exit."""
    r = subprocess.run([cli_path(), *map(str, args)], capture_output=True, encoding="utf-8",
                       timeout=600)
    assert r.returncode == 0, r.stderr
    return r.stdout


def cli_analyze(path, tmp_path, *args):
    out = tmp_path / "analysis.json"
    cli("analyze", path, "--json", out, *args)
    return json.loads(out.read_text())


def cli_small_run(directory, *extra):
    """The CLI's run of SMALL_RUN in `directory`, with `extra` arguments (--set ...)."""
    sets = list(extra)
    for section, table in SMALL_RUN.items():
        for key, value in table.items():
            sets += ["--set", f"{section}.{key}={value}"]
    cli("run", "-q", *sets, "-o", directory)
