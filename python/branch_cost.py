#!/usr/bin/env python3
"""Where the work of quasistatic runs goes: particle force evaluations (FIRE steps x N) by
phase and per static state, from run directories (summary.json, states.csv, timeseries.csv).

    /usr/bin/python3 python/branch_cost.py RUN_DIR... [--states STATES_OUT.csv]

Prints one CSV row per run: its point, N, the evaluations of the compression, of the relaxation
at phi_max, of the decompression and of discarded coarse jumps, their total, the static states
and the states not converged. A run written before summary.json counted evaluations (no
"force_evaluations") is split from its files: the decompression is the sum of its states'
relaxation steps, the compression the rest of its steps. --states writes every state's
relaxation steps beside its phi, n_L and n_S.
"""
import argparse
import csv
import json
import os
import sys


def run_cost(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(directory, "states.csv")) as f:
        states = list(csv.DictReader(f))
    system = summary["system"]
    n = system["large_particles"] + system["small_particles"]
    if "force_evaluations" in summary:
        e = summary["force_evaluations"]
        phases = [e["compression"], e["relaxation_at_phi_max"], e["decompression"], e["discarded"]]
    else:
        decompression = n * sum(int(s["relaxation_steps"]) for s in states if int(s["index"]) > 0)
        at_max = n * sum(int(s["relaxation_steps"]) for s in states if int(s["index"]) == 0)
        phases = [n * summary["steps"] - decompression - at_max, at_max, decompression, 0]
    row = {
        "run": os.path.basename(os.path.normpath(directory)),
        "size_ratio": system["size_ratio"],
        "x_small": system["x_small_requested"],
        "seed": summary["seed"],
        "particles": n,
        "large_particles": system["large_particles"],
        "compression": phases[0],
        "relaxation_at_phi_max": phases[1],
        "decompression": phases[2],
        "discarded": phases[3],
        "total": sum(phases),
        "states": len(states),
        "not_converged": sum(1 for s in states if s["converged"] != "1"),
        "git_commit": summary.get("git_commit", ""),
    }
    return row, states


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--states", help="write every state's relaxation steps here")
    args = parser.parse_args()
    rows, per_state = [], []
    for directory in args.runs:
        row, states = run_cost(directory)
        rows.append(row)
        for s in states:
            per_state.append({"run": row["run"], "index": s["index"], "phi": s["phi"],
                              "n_large": s["n_large"], "n_small": s["n_small"],
                              "relaxation_steps": s["relaxation_steps"],
                              "converged": s["converged"]})
    writer = csv.DictWriter(sys.stdout, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
    if args.states:
        with open(args.states, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(per_state[0]))
            w.writeheader()
            w.writerows(per_state)


if __name__ == "__main__":
    main()
