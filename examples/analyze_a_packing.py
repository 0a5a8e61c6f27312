#!/usr/bin/python3
"""Load a LAMMPS dump, analyse it, print Z_nm, n_L and n_S, and plot the contact-number
distribution of each species.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/analyze_a_packing.py \
        [DUMP] [--frame K] [--out contacts.png]

DUMP defaults to tests/data/lammps_frames.dump.gz (300 spheres, delta = 0.5, X_S = 0.2, made
by LAMMPS with the paper's contact model).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import jamdem  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dump", nargs="?", default=os.path.join(ROOT, "tests", "data",
                                                            "lammps_frames.dump.gz"))
    ap.add_argument("--frame", type=int, default=1)
    ap.add_argument("--out", default="contacts.png")
    args = ap.parse_args()

    packing = jamdem.read_lammps_dump(args.dump, frame=args.frame)
    a = jamdem.analyze(packing)  # the paper's material: k_n = 1e5 N/m, gamma_n = 1 kg/s
    names = "LS"
    print(f"{len(packing)} spheres, phi = {a.phi:.4f}, {a.contacts} contacts, "
          f"{a.rattlers} rattlers")
    for n in range(a.z_nm.shape[0]):
        print("  ".join(f"Z_{names[n]}{names[m]} = {a.z_nm[n, m]:.3f}"
                        for m in range(a.z_nm.shape[1])))
    print(f"Z = {a.z:.3f}, Z* = {a.z_star:.3f}, n_L = {a.n_large:.3f}, n_S = {a.n_small:.3f}, "
          f"p = {a.pressure:.4g} Pa")

    fig, ax = plt.subplots(figsize=(5, 3.5))
    bins = np.arange(a.contact_count.max() + 2) - 0.5
    for s, label in enumerate(["large", "small"]):
        counts = a.contact_count[packing.species == s]
        if counts.size:
            ax.hist(counts, bins=bins, alpha=0.6, label=f"{label} ({counts.size})")
    ax.set_xlabel("contacts per sphere")
    ax.set_ylabel("spheres")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"written {args.out}")


if __name__ == "__main__":
    main()
