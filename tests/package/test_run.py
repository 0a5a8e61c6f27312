"""jamdem.run and jamdem.sweep: the CLI's results, Ctrl-C and resume, progress, config errors."""
import filecmp
import json
import os
import signal

import numpy as np
import pytest

import jamdem
from conftest import SMALL_RUN, cli, cli_small_run


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("cli") / "run"
    cli_small_run(d)
    return d


def same_run(a, b):
    for f in ["states.csv", "timeseries.csv", "start.data"]:
        assert filecmp.cmp(a / f, b / f, shallow=False), f"{f} differs"
    snapshots = sorted(os.listdir(a / "snapshots"))
    assert snapshots, "no snapshots written"
    for f in snapshots:
        assert filecmp.cmp(a / "snapshots" / f, b / "snapshots" / f, shallow=False), f


def test_run_equals_the_cli(cli_run, tmp_path):
    reports = []
    r = jamdem.run(SMALL_RUN, tmp_path / "py", progress=reports.append)
    same_run(cli_run, tmp_path / "py")
    # The structured array is states.csv, every number exact.
    rows = np.genfromtxt(cli_run / "states.csv", delimiter=",", names=True)
    assert r.states.dtype.names == rows.dtype.names
    for name in rows.dtype.names:
        np.testing.assert_array_equal(r.states[name], rows[name])
    assert r.states["index"].dtype.kind == "i"
    summary = json.loads((cli_run / "summary.json").read_text())
    assert r.jamming == summary["jamming"]
    assert not r.resumed and not r.already_complete
    assert reports and all(0.2 < p.phi < 0.8 for p in reports)
    assert {p.phase for p in reports} <= {"compress", "relax at phi_max", "decompress"}
    assert [p.states for p in reports] == sorted(p.states for p in reports)
    # Called again, it reads the finished run back.
    again = jamdem.run(SMALL_RUN, tmp_path / "py")
    assert again.already_complete
    np.testing.assert_array_equal(again.states, r.states)
    # The branch analysis of the states is the run's.
    assert jamdem.jamming_point(r.states) == r.jamming


def test_states_stopped_at_the_step_limit_warn(tmp_path):
    capped = {**SMALL_RUN, "relaxation": {"method": "fire", "max_steps": 100},
              "protocol": {**SMALL_RUN["protocol"], "kind": "quasistatic"}}
    with pytest.warns(RuntimeWarning, match="relaxation.max_steps") as caught:
        r = jamdem.run(capped, tmp_path / "capped")
    stopped = int(np.sum(r.states["converged"] == 0))
    assert stopped > 0
    assert str(caught[0].message).startswith(f"{stopped} static states stopped")


def test_ctrl_c_stops_and_the_same_call_resumes(cli_run, tmp_path):
    d = tmp_path / "interrupted"
    seen = []

    def progress(p):
        if p.phase == "decompress":
            seen.append(p)
        # A Ctrl-C once the branch is decompressing, past a checkpoint.
        if p.phase == "decompress" and os.path.exists(d / "checkpoint.bin") and len(seen) == 1:
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        jamdem.run(SMALL_RUN, d, progress=progress)
    assert (d / "checkpoint.bin").exists()
    assert not (d / "summary.json").exists(), "the run finished before the interrupt"
    r = jamdem.run(SMALL_RUN, d)
    assert r.resumed
    same_run(cli_run, d)


def test_an_exception_in_progress_stops_the_run(cli_run, tmp_path):
    d = tmp_path / "raised"

    def progress(p):
        if p.phase == "decompress" and os.path.exists(d / "checkpoint.bin"):
            raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        jamdem.run(SMALL_RUN, d, progress=progress)
    assert jamdem.run(SMALL_RUN, d).resumed
    same_run(cli_run, d)


def test_sweep_point_is_the_run(cli_run, tmp_path):
    config = dict(SMALL_RUN)
    config["sweep"] = {"size_ratios": [1.0], "x_small": [0.0], "seeds": [1]}
    done = []
    s = jamdem.sweep(config, tmp_path / "sweep", progress=done.append)
    assert [(p.done, p.total) for p in done] == [(1, 1)]
    assert s.points["size_ratio"].tolist() == [1.0] and s.points["seed"].tolist() == [1]
    point = tmp_path / "sweep" / str(s.points["directory"][0])
    assert filecmp.cmp(point / "states.csv", cli_run / "states.csv", shallow=False)
    summary = json.loads((cli_run / "summary.json").read_text())
    assert s.points["phi_j"][0] == pytest.approx(summary["jamming"]["phi_j"], rel=1e-9)
    assert s.furnas["phi_furnas"][0] == jamdem.furnas(s.furnas["x_small"][0])


def test_a_cancelled_sweep_resumes(cli_run, tmp_path):
    config = dict(SMALL_RUN)
    config["sweep"] = {"size_ratios": [1.0], "x_small": [0.0], "seeds": [1, 2]}

    def progress(p):
        raise KeyboardInterrupt  # after the first finished point, while the second runs

    with pytest.raises(KeyboardInterrupt):
        jamdem.sweep(config, tmp_path / "sweep", progress=progress)
    assert len(jamdem.read_table(tmp_path / "sweep" / "points.csv")) == 1
    # Tabulating what is finished computes nothing: the second seed stays at its checkpoint.
    for table in ("points.csv", "summary.csv"):
        (tmp_path / "sweep" / table).unlink()
    second = tmp_path / "sweep" / "points" / "d1_x0_s2"
    before = {p: p.stat().st_mtime_ns for p in second.rglob("*")}
    partial = jamdem.sweep(config, tmp_path / "sweep", tables_only=True)
    assert partial.points["seed"].tolist() == [1]
    assert partial.summary["seeds"].tolist() == [1]
    assert {p: p.stat().st_mtime_ns for p in second.rglob("*")} == before
    assert not (second / "summary.json").exists()
    with pytest.raises(ValueError, match="sweep.directory"):
        jamdem.sweep(config, tmp_path / "empty", tables_only=True)
    # Points computed with other settings are refused, and the tables are left as they were.
    other = dict(config, relaxation={"force_ratio": 1e-3})
    with pytest.raises(ValueError, match="another configuration"):
        jamdem.sweep(other, tmp_path / "sweep", tables_only=True)
    assert len(jamdem.read_table(tmp_path / "sweep" / "points.csv")) == 1
    s = jamdem.sweep(config, tmp_path / "sweep")
    assert s.points["seed"].tolist() == [1, 2]
    first = tmp_path / "sweep" / str(s.points["directory"][0])
    assert filecmp.cmp(first / "states.csv", cli_run / "states.csv", shallow=False)


@pytest.mark.parametrize("config, message", [
    ({"system": {"particles": -5}}, "system.particles"),
    ({"system": {"no_such_key": 1}}, "no_such_key"),
    ({"protocol": {"phi_max": 1.5}}, "protocol.phi_max"),
    ({"nonsense": {"x": 1}}, "nonsense"),
    ({"system": {"size_ratio": "big"}}, "system.size_ratio"),
    (42, "config"),
])
def test_bad_configs_raise_value_error_naming_the_key(config, message, tmp_path):
    with pytest.raises(ValueError, match=message):
        jamdem.run(config, tmp_path / "bad")
    assert not (tmp_path / "bad" / "checkpoint.bin").exists()


def test_config_errors_carry_the_cli_text(tmp_path):
    r = None
    try:
        jamdem.run({"protocol": {"phi_max": 1.5}}, tmp_path / "bad")
    except ValueError as e:
        r = str(e)
    import subprocess
    from conftest import cli_path
    p = subprocess.run([cli_path(), "run", "--set", "protocol.phi_max=1.5", "-o",
                        str(tmp_path / "bad2")], capture_output=True, text=True)
    assert p.returncode == 2
    assert r in p.stderr


def test_missing_config_file_is_an_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        jamdem.run(tmp_path / "none.toml", tmp_path / "x")
    with pytest.raises(ValueError, match="jobs"):
        jamdem.sweep({"sweep": {"size_ratios": [1.0]}}, tmp_path / "s", jobs=0)


def test_a_run_going_wrong_is_a_simulation_error_with_the_cli_text(tmp_path):
    config = {"system": {"particles": 300}, "health": {"max_relative_overlap": 0.01},
              "protocol": {"phi_max": 0.75, "compression_rate": 1e-2}}
    with pytest.raises(jamdem.SimulationError, match="overlap by .* compress more slowly"):
        jamdem.run(config, tmp_path / "wrong")
    assert issubclass(jamdem.SimulationError, RuntimeError)
