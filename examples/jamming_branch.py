#!/usr/bin/python3
"""Run a small bidisperse branch from Python and plot n_L and n_S against phi.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/jamming_branch.py \
        [--particles 400] [--out DIR]

N spheres at delta = 0.5, X_S = 0.3, prepared by energy minimisation (FIRE after each affine
jump of the box: configs/energy_minimisation.toml's protocol), compressed to phi = 0.80 and
decompressed in steps of 0.005. Running it again on the same directory reads the finished
branch back.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import jamdem  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--particles", type=int, default=400)
    ap.add_argument("--out", default="jamming_branch")
    args = ap.parse_args()

    config = {
        "system": {"particles": args.particles, "size_ratio": 0.5, "x_small": 0.3, "seed": 1},
        "protocol": {"kind": "quasistatic", "phi_max": 0.80, "phi_end": 0.60,
                     "delta_phi": 0.005, "compression_delta_phi": 0.02},
        "output": {"snapshot_every": 0},
    }

    def progress(p):
        print(f"\r{p.phase:<18} phi = {p.phi:.4f}  states {p.states:3d}", end="", flush=True)

    result = jamdem.run(config, os.path.join(args.out, "run"), progress=progress)
    print()
    s = result.states
    j = result.jamming
    print(f"{len(s)} static states; phi_J = {j['phi_j']:.4f} +- {j['phi_j_resolution']:.4f} "
          f"({j['status']})")

    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(s["phi"], s["n_large"], "o-", ms=3, label="$n_L$")
    ax.plot(s["phi"], s["n_small"], "s-", ms=3, label="$n_S$")
    if j["status"] == "found":
        ax.axvline(j["phi_j"], color="0.5", ls="--", lw=1, label=r"$\phi_J$")
    ax.set_xlabel(r"$\phi$")
    ax.set_ylabel("fraction in the force network")
    ax.legend()
    fig.tight_layout()
    path = os.path.join(args.out, "n_vs_phi.png")
    fig.savefig(path)
    print(f"written {path}")


if __name__ == "__main__":
    main()
