"""A small made-up `jamdem sweep` directory for testing and developing python/plot_sweep.py.

The numbers are plausible in shape (phi_J rising then falling with X_S, a second jump of n_S
for small delta and X_S) but are NOT physics: they exist only so that every branch of the
plotting script is exercised. Run as a script to write one:

    /usr/bin/python3 tests/python/synthetic_sweep.py /tmp/jamdem_synthetic_sweep
"""

import math
import os
import random
import sys

POINTS_HEADER = ("size_ratio,x_small,seed,x_small_realised,large,small,status,phi_j,"
                 "phi_j_resolution,phi_j_pressure,second_transition,phi_jc,phi_jc_resolution,"
                 "n_large,n_small,n_small_star,z_network,wall_seconds,directory")
SUMMARY_HEADER = ("size_ratio,x_small,seeds,phi_j_mean,phi_j_std,second_transition_count,"
                  "phi_jc_mean,phi_jc_std,n_large_mean,n_large_std,n_small_mean,n_small_std,"
                  "n_small_star_mean,n_small_star_std")
STATES_HEADER = ("index,branch_step,phi,pressure,pressure_scaled,kinetic_energy,potential_energy,"
                 "contacts,z,z_ll,z_ls,z_sl,z_ss,z_mix,n_large,n_small,z_network,rattlers,"
                 "max_relative_overlap,relaxation_steps,converged")

NAN = float("nan")


def num(v):
    return "nan" if isinstance(v, float) and math.isnan(v) else f"{v:.10g}"


def furnas(x, rcp=0.64):
    return min(rcp / (1.0 - x) if x < 1.0 else math.inf, rcp / (rcp + (1.0 - rcp) * x))


def mean_std(v):
    if not v:
        return NAN, NAN
    m = sum(v) / len(v)
    if len(v) == 1:
        return m, 0.0
    return m, math.sqrt(sum((a - m) ** 2 for a in v) / (len(v) - 1))


def states_rows(phi_j, phi_jc, n_l_jump, n_s_jump, n_s_star, n_large, n_small, rng):
    """Made-up static states from phi = 0.90 down to 0.55 (decompression order)."""
    n = n_large + n_small
    rows = []
    for i in range(71):
        phi = 0.90 - 0.005 * i
        jam = math.isfinite(phi_j) and phi > phi_j
        if jam:
            up = phi - phi_j
            n_l = min(1.0, n_l_jump + 0.3 * up)
            if math.isfinite(phi_jc) and phi > phi_jc:
                n_s = min(1.0, n_s_star + 0.5 * (phi - phi_jc))
            else:
                n_s = min(1.0, n_s_jump + 0.4 * up)
            z_ll = n_l * (5.2 + 20 * up) * (1 - 0.5 * n_s * n_small / max(n, 1))
            z_ls = n_s * (6.0 + 30 * up) * (n_small / max(n, 1)) * 2
            z_sl = z_ls * n_large / max(n_small, 1)
            z_ss = n_s * (4.5 + 15 * up)
            p = 0.02 * up * (1 + 0.02 * rng.uniform(-1, 1))
        else:
            n_l = n_s = z_ll = z_ls = z_sl = z_ss = 0.0
            p = 0.0
        c_ls = n_large * z_ls
        z_mix = 2 * c_ls / n
        contacts = int(round((n_large * z_ll + n_small * z_ss) / 2 + c_ls))
        z = 2 * contacts / n
        rows.append([i, 10 * i, phi, p * 1e5 / 3e-3, p, 1e-12, p * 1e-6, contacts, z, z_ll, z_ls,
                     z_sl, z_ss, z_mix, n_l, n_s, z * 1.1 if jam else 0.0,
                     int(n - n_l * n_large - n_s * n_small), 0.01 * p, 5000,
                     0 if i == 3 else 1])
    return rows


def make_sweep(root, deltas=(0.15, 0.28, 0.5, 1.0), x_smalls=(0.05, 0.1, 0.21, 0.4, 0.7),
               seeds=(1, 2), states=True, n_total=2000):
    """Write points.csv, summary.csv, furnas.csv and points/*/states.csv under root."""
    rng = random.Random(12345)
    os.makedirs(os.path.join(root, "points"), exist_ok=True)
    points = []
    for d in deltas:
        xs_list = (0.0,) if d >= 1.0 else x_smalls
        for x in xs_list:
            for s in seeds:
                n_large = max(1, int(round(n_total / (1 + x / d ** 3 / (1 - x))))) if x > 0 \
                    else n_total
                n_small = n_total - n_large
                xr = n_small * d ** 3 / (n_large + n_small * d ** 3)
                weight = (1 - d) ** 2 if d < 1 else 0.0
                phi_j = 0.64 + (furnas(x) - 0.64) * weight + rng.uniform(-0.004, 0.004)
                status = "found"
                # One group that never jams, to produce an all-nan summary row.
                if math.isclose(d, 0.5) and math.isclose(x, 0.7):
                    status, phi_j = "never_jammed", NAN
                # One always-jammed seed elsewhere.
                if math.isclose(d, 0.28) and math.isclose(x, 0.05) and s == 2:
                    status, phi_j = "always_jammed", NAN
                second = (d <= 0.2 and 0.08 < x < 0.3) or \
                    (math.isclose(d, 0.28) and math.isclose(x, 0.21) and s == 1)
                second = second and status == "found"
                phi_jc = phi_j + 0.04 + 0.1 * x + rng.uniform(-0.003, 0.003) if second else NAN
                n_l_jump = 0.9 + rng.uniform(-0.03, 0.03) if status == "found" else NAN
                n_s_jump = (0.05 if d < 0.3 and x < 0.3 else 0.85) + rng.uniform(-0.02, 0.02)
                n_s_jump = n_s_jump if status == "found" else NAN
                n_s_star = 0.75 + rng.uniform(-0.05, 0.05) if second else NAN
                name = f"d{d:.4g}_x{x:.4g}_s{s}"
                directory = f"points/{name}"
                points.append(dict(
                    size_ratio=d, x_small=x, seed=s, x_small_realised=xr, large=n_large,
                    small=n_small, status=status, phi_j=phi_j,
                    phi_j_resolution=0.0025 if status == "found" else NAN,
                    phi_j_pressure=phi_j + 0.001 if status == "found" else NAN,
                    second_transition=1 if second else 0, phi_jc=phi_jc,
                    phi_jc_resolution=0.0025 if second else NAN, n_large=n_l_jump,
                    n_small=n_s_jump, n_small_star=n_s_star, z_network=6.1, wall_seconds=12.5,
                    directory=directory))
                if states:
                    pdir = os.path.join(root, directory)
                    os.makedirs(pdir, exist_ok=True)
                    sr = states_rows(phi_j if status == "found" else
                                     (0.5 if status == "always_jammed" else NAN),
                                     phi_jc, 0.9 if math.isnan(n_l_jump) else n_l_jump,
                                     0.5 if math.isnan(n_s_jump) else n_s_jump, n_s_star,
                                     n_large, n_small, rng)
                    with open(os.path.join(pdir, "states.csv"), "w") as f:
                        f.write(STATES_HEADER + "\n")
                        for r in sr:
                            f.write(",".join(num(v) if isinstance(v, float) else str(v)
                                             for v in r) + "\n")
    cols = POINTS_HEADER.split(",")
    with open(os.path.join(root, "points.csv"), "w") as f:
        f.write(POINTS_HEADER + "\n")
        for p in points:
            f.write(",".join(num(p[c]) if isinstance(p[c], float) else str(p[c])
                             for c in cols) + "\n")
    groups = {}
    for p in points:
        groups.setdefault((p["size_ratio"], p["x_small"]), []).append(p)
    with open(os.path.join(root, "summary.csv"), "w") as f:
        f.write(SUMMARY_HEADER + "\n")
        for (d, x), members in sorted(groups.items()):
            found = [m for m in members if m["status"] == "found"]
            sec = [m for m in found if m["second_transition"]]
            vals = [len(members)]
            for key, group in (("phi_j", found), ("phi_jc", sec)):
                vals += list(mean_std([m[key] for m in group]))
            vals.insert(3, len(sec))
            for key, group in (("n_large", found), ("n_small", found), ("n_small_star", sec)):
                vals += list(mean_std([m[key] for m in group]))
            f.write(",".join([num(d), num(x)] + [num(v) if isinstance(v, float) else str(v)
                                                 for v in vals]) + "\n")
    with open(os.path.join(root, "furnas.csv"), "w") as f:
        f.write("x_small,phi_furnas\n")
        for i in range(201):
            x = i / 200
            f.write(f"{num(x)},{num(furnas(x))}\n")
    return points


if __name__ == "__main__":
    target = sys.argv[1] if len(sys.argv) > 1 else "/tmp/jamdem_synthetic_sweep"
    make_sweep(target)
    print(target)
