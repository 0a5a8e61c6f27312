#!/usr/bin/python3
"""Same start, two engines: one compression/decompression branch in jamdem and in Debian's LAMMPS.

jamdem makes the random start (start.data) and runs its dynamic protocol with the static-state
relaxation switched off (relaxation.max_steps = 1), so that both engines are compared on the
branch itself. LAMMPS reads start.data and runs the same schedule with the model of
bench/peers/lammps/common.lmp: the same compression steps at the same true strain rate,
the same decompression segments, a dump at the end of each. `jamdem analyze --branch` measures
the LAMMPS dumps exactly as jamdem measures its own states. Writes DIR/comparison.csv,
DIR/comparison.json and DIR/lammps_branch.png (pressure, Z, n_L against φ).

The one modelling difference: jamdem's dashpot sees the affine part of the overlap rate under
deformation, LAMMPS' (fix deform remap x) does not; at these rates it is a small effect.

Exit code 1 when φ_J differs by more than 2 Δφ + 0.001 or n_L (above φ_J + 0.01) by more than
0.05. Usage: lammps_branch.py JAMDEM OUTDIR [--size-ratio 1] [--x-small 0] [--particles 2000]
       [--seed 1] [--decompression-rate 1e-4] [--lmp lmp]
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MODEL = """units si
atom_style sphere
dimension 3
boundary p p p
atom_modify map array
read_data start.data
pair_style granular
pair_coeff * * hooke 1.0e5 1.0 tangential linear_nohistory 0.0 0.0 damping velocity
fix visc all viscous 1.0
fix int all nve/sphere
timestep {dt:.17g}
neighbor {skin:.17g} {nstyle}
neigh_modify delay 0 every 1 check yes
comm_modify {comm} vel yes
thermo_style custom step press ke
thermo 100000
"""


def run(cmd, **kw):
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, **kw)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("jamdem")
    ap.add_argument("outdir", help="working directory (its jamdem/ and lammps/ are replaced)")
    ap.add_argument("--size-ratio", type=float, default=1.0)
    ap.add_argument("--x-small", type=float, default=0.0)
    ap.add_argument("--particles", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--compression-rate", type=float, default=1e-2)
    ap.add_argument("--decompression-rate", type=float, default=1e-4)
    ap.add_argument("--phi-max", type=float, default=0.80)
    ap.add_argument("--phi-end", type=float, default=0.60)
    ap.add_argument("--delta-phi", type=float, default=0.002)
    ap.add_argument("--lmp", default="lmp")
    a = ap.parse_args()
    out = os.path.abspath(a.outdir)
    os.makedirs(out, exist_ok=True)
    jam = os.path.join(out, "jamdem")
    # A fresh comparison every time: jamdem refuses to resume a run directory of another
    # configuration (a changed default, say) and LAMMPS does not resume at all.
    for own in (jam, os.path.join(out, "lammps")):
        shutil.rmtree(own, ignore_errors=True)

    sets = {
        "system.particles": a.particles, "system.size_ratio": a.size_ratio,
        "system.x_small": a.x_small, "system.seed": a.seed,
        "protocol.compression_rate": a.compression_rate,
        "protocol.decompression_rate": a.decompression_rate,
        "protocol.phi_max": a.phi_max, "protocol.phi_end": a.phi_end,
        "protocol.delta_phi": a.delta_phi,
        # The branch itself, as LAMMPS has it: no relaxation, the rattler rule alone.
        "relaxation.method": "damped", "relaxation.max_steps": 1,
        "relaxation.potential_floor": 1e-300,
        "output.snapshot_every": 0, "output.threads": 1,
    }
    cmd = [a.jamdem, "run", "-q", "-o", jam]
    for k, v in sets.items():
        cmd += ["--set", f"{k}={v}"]
    run(cmd, stdout=subprocess.DEVNULL)
    summary = json.load(open(os.path.join(jam, "summary.json")))
    dt, tc = summary["time_step"], summary["reference_contact_time"]

    # The schedule, step for step as jamdem's branch steps it (protocol/branch.cpp, schedule.cpp).
    with open(os.path.join(jam, "start.data")) as f:
        lines = f.read().splitlines()
    side = float(next(w for w in lines if w.endswith("xlo xhi")).split()[1])
    atoms = lines[lines.index("Atoms # sphere") + 2:lines.index("Velocities") - 1]
    solid = sum(math.pi / 6 * float(w.split()[2]) ** 3 for w in atoms)
    phi0 = solid / side ** 3
    n_comp = math.ceil(math.log(a.phi_max / phi0) * tc / a.compression_rate / dt)
    script = MODEL.format(dt=dt, skin=summary["skin"],
                          nstyle="multi" if a.size_ratio < 0.5 else "bin",
                          comm="mode multi reduce/multi" if a.size_ratio < 0.5 else "mode single")
    trc = -math.log(a.phi_max / phi0) / (3.0 * n_comp * dt)
    script += f"fix def all deform 1 x trate {trc:.17g} y trate {trc:.17g} z trate {trc:.17g} remap x\n"
    script += f"run {n_comp}\nunfix def\nrun 1\n"
    dump = "write_dump all custom dump.{k:04d} id type x y z radius vx vy vz modify format float %.17g\n"
    script += dump.format(k=0)
    trd = a.decompression_rate / (3.0 * tc)
    script += f"fix def all deform 1 x trate {trd:.17g} y trate {trd:.17g} z trate {trd:.17g} remap x\n"
    k = 1
    while a.phi_max - k * a.delta_phi >= a.phi_end - 1e-12:
        phi_from = a.phi_max - (k - 1) * a.delta_phi
        phi_to = a.phi_max - k * a.delta_phi
        steps = max(1, math.ceil(math.log(phi_from / phi_to) * tc / a.decompression_rate / dt))
        script += f"run {steps} post no\n" + dump.format(k=k)
        k += 1
    lmp_dir = os.path.join(out, "lammps")
    os.makedirs(lmp_dir, exist_ok=True)
    run(["cp", os.path.join(jam, "start.data"), lmp_dir])
    with open(os.path.join(lmp_dir, "in.branch.lmp"), "w") as f:
        f.write(script)
    run([a.lmp, "-in", "in.branch.lmp", "-log", "log.lammps"], cwd=lmp_dir,
        stdout=subprocess.DEVNULL)
    dumps = sorted(os.path.join(lmp_dir, d) for d in os.listdir(lmp_dir) if d.startswith("dump."))
    analysis = os.path.join(out, "lammps_analysis.json")
    run([a.jamdem, "analyze", "--branch", "--json", analysis] + dumps, stdout=subprocess.DEVNULL)
    lam = json.load(open(analysis))

    jstates = sorted(csv.DictReader(open(os.path.join(jam, "states.csv"))),
                     key=lambda r: -float(r["phi"]))
    lframes = sorted(lam["frames"], key=lambda f: -f["phi"])
    rows = []
    for js, lf in zip(jstates, lframes):
        big = "L" if "L" in lf["species"] and lf["species"]["L"]["particles"] > 0 else "S"
        rows.append({
            "phi_jamdem": float(js["phi"]), "phi_lammps": lf["phi"],
            "p_jamdem": float(js["pressure_scaled"]), "p_lammps": lf["pressure_dimensionless"],
            "z_jamdem": float(js["z"]), "z_lammps": lf["z"],
            "n_L_jamdem": float(js["n_large"]) if big == "L" else float(js["n_small"]),
            "n_L_lammps": lf["species"][big]["fraction_in_network"],
        })
    with open(os.path.join(out, "comparison.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    jb, lb = summary["jamming"], lam["branch"]
    above = [r for r in rows if r["phi_jamdem"] > max(jb["phi_j"], lb["phi_j"]) + 0.01]
    result = {
        "system": summary["system"], "seed": a.seed, "time_step": dt,
        "decompression_rate": a.decompression_rate,
        "phi_j": {"jamdem": jb["phi_j"], "lammps": lb["phi_j"], "resolution": jb["phi_j_resolution"]},
        "phi_j_pressure": {"jamdem": jb["phi_j_pressure"], "lammps": lb["phi_j_pressure"]},
        "jammed_states_compared": len(above),
        "max_relative_pressure_difference": max(
            abs(r["p_jamdem"] - r["p_lammps"]) / r["p_jamdem"] for r in above),
        "max_z_difference": max(abs(r["z_jamdem"] - r["z_lammps"]) for r in above),
        "max_n_L_difference": max(abs(r["n_L_jamdem"] - r["n_L_lammps"]) for r in above),
    }
    with open(os.path.join(out, "comparison.json"), "w") as f:
        json.dump(result, f, indent=2)
    print(json.dumps(result, indent=2))

    fig, ax = plt.subplots(1, 3, figsize=(12, 3.6))
    for key, axis, label in (("p", ax[0], "p d_L / k_n"), ("z", ax[1], "Z"), ("n_L", ax[2], "n_L")):
        axis.plot([r["phi_jamdem"] for r in rows], [r[key + "_jamdem"] for r in rows], "o",
                  ms=4, mfc="none", label="jamdem")
        axis.plot([r["phi_lammps"] for r in rows], [r[key + "_lammps"] for r in rows], "x",
                  ms=4, label="LAMMPS")
        axis.set_xlabel("φ")
        axis.set_ylabel(label)
    ax[0].legend()
    s = summary["system"]
    fig.suptitle(f"same start, two engines: δ = {s['size_ratio']}, X_S = {s['x_small']:.3f}, "
                 f"N = {s['large_particles'] + s['small_particles']}, decompression "
                 f"{a.decompression_rate:g}/t_c; φ_J jamdem {jb['phi_j']:.4f}, LAMMPS {lb['phi_j']:.4f}")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "lammps_branch.png"), dpi=120)
    # Two realisations of the same protocol, diverging chaotically from the same start: their
    # φ_J agree within a few Δφ and their networks above it within a few per cent.
    ok = (abs(jb["phi_j"] - lb["phi_j"]) <= 2 * a.delta_phi + 0.001
          and result["max_n_L_difference"] <= 0.05)
    print("agreement within the bands" if ok else "FAIL: the engines disagree beyond the bands")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
