"""The finite-size study (docs/results.md, "Finite size"): φ_J, the second transition and the
non-rattler fractions against the number of large spheres N_L, from the committed points of
one or more `jamdem sweep` directories, with φ_J extrapolated to N_L → ∞.

    /usr/bin/python3 python/finite_size.py DIR [DIR ...] [--also DIR ...] [--out DIR]

Each DIR is a sweep directory (results/finite_size/nl75, ...); every point in
DIR/points/*/summary.json that is complete counts, keyed by (δ, requested X_S, N_L). The
points of an --also directory (results/paper) join only at the (δ, X_S) that the DIRs hold, so
that the N = 6000 preset's points add the N_L they have there. Written to --out
(default results/finite_size):

- finite_size_table.csv: per (δ, X_S, N_L) the seeds, φ_J mean and standard deviation, the
  seeds with a second transition, φ_J^c, n_L, n_S, n_S* and the largest single-interval rise of
  n_S (`jump`, the step of the second transition where there is one) with its spread;
- finite_size_fits.csv: per (δ, X_S) the least-squares fit of every seed's φ_J to
  φ_J(N_L) = φ_∞ − a / √N_L, with standard errors from the residuals (nan with fewer than three
  points or two distinct N_L);
- finite_size.png and .pdf: φ_J against 1/√N_L with the fits, and the jump against N_L
  (with --branches a third panel: each branch's collapse width against N_L).

With --branches RUN_DIR ... (run directories: a summary.json and a states.csv each, such as a
sweep's points/* or the refined branches of results/refinement/) also

- finite_size_collapse.csv: per branch the collapse of n_S (`collapse`: the fall of n_S around
  the largest single-interval drop, its height, place and width beside the spacing of the
  states there), the measure of whether the small spheres leave by a step or over a width of
  their own.

Exit codes: 0 written, 2 a directory without complete points or bad arguments.
"""

import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .points import (  # noqa: E402,F401
    InputError, identity, key as _key, read_points, write_csv)

PROG = "finite_size"

TABLE_COLUMNS = [
    "size_ratio", "x_small", "large", "particles", "seeds", "phi_j_mean", "phi_j_std",
    "second_transition_count", "phi_jc_mean", "phi_jc_std", "n_large_mean", "n_small_mean",
    "n_small_star_mean", "jump_mean", "jump_std",
]
COLLAPSE_COLUMNS = ["size_ratio", "x_small", "large", "particles", "seed", "delta_phi",
                    "phi", "width", "top", "bottom", "largest_drop", "directory"]
FIT_COLUMNS = ["size_ratio", "x_small", "points", "large_min", "large_max", "phi_inf",
               "phi_inf_stderr", "a", "a_stderr"]


def _mean_std(values):
    v = [x for x in values if math.isfinite(x)]
    if not v:
        return math.nan, math.nan
    mean = sum(v) / len(v)
    std = math.sqrt(sum((x - mean) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else math.nan
    return mean, std


def joined_points(studied, also):
    """The points of the studied directories, and those of the --also directories at the
    studied (δ, X_S); points of one species (N_L = 0 or N_S = 0) have no size to vary."""
    rows = [r for d in studied for r in d if 0 < r["large"] < r["particles"]]
    keys = {_key(r) for r in rows}
    return rows + [r for d in also for r in d
                   if _key(r) in keys and 0 < r["large"] < r["particles"]]


def table(rows):
    """Rows grouped by (δ, X_S, N_L), in that order: seed means and sample standard
    deviations (nan for one seed)."""
    groups = {}
    for r in rows:
        groups.setdefault(_key(r) + (r["large"],), []).append(r)
    out = []
    for (delta, xs, large), g in sorted(groups.items()):
        phi_j = _mean_std([r["phi_j"] for r in g])
        phi_jc = _mean_std([r["phi_jc"] for r in g])
        jump = _mean_std([r["jump"] for r in g])
        out.append({
            "size_ratio": delta, "x_small": xs, "large": large,
            "particles": round(sum(r["particles"] for r in g) / len(g)), "seeds": len(g),
            "phi_j_mean": phi_j[0], "phi_j_std": phi_j[1],
            "second_transition_count": sum(r["second_transition"] for r in g),
            "phi_jc_mean": phi_jc[0], "phi_jc_std": phi_jc[1],
            "n_large_mean": _mean_std([r["n_large"] for r in g])[0],
            "n_small_mean": _mean_std([r["n_small"] for r in g])[0],
            "n_small_star_mean": _mean_std([r["n_small_star"] for r in g])[0],
            "jump_mean": jump[0], "jump_std": jump[1],
        })
    return out


def fit_inverse_sqrt(large, phi):
    """Least squares of φ = φ_∞ − a / √N_L over the given points: (φ_∞, its standard error,
    a, its standard error), the errors from the residuals' variance (n − 2 degrees of
    freedom). All nan with fewer than three points or two distinct N_L."""
    large = np.asarray(large, dtype=float)
    phi = np.asarray(phi, dtype=float)
    if len(phi) < 3 or len(np.unique(large)) < 2:
        return (math.nan,) * 4
    design = np.column_stack([np.ones_like(large), -1.0 / np.sqrt(large)])
    coef, _, _, _ = np.linalg.lstsq(design, phi, rcond=None)
    residual = phi - design @ coef
    variance = float(residual @ residual) / (len(phi) - 2)
    cov = variance * np.linalg.inv(design.T @ design)
    return (float(coef[0]), math.sqrt(cov[0, 0]), float(coef[1]), math.sqrt(cov[1, 1]))


def fits(rows):
    """One fit per (δ, X_S), over every seed's φ_J at every N_L."""
    groups = {}
    for r in rows:
        groups.setdefault(_key(r), []).append(r)
    out = []
    for (delta, xs), g in sorted(groups.items()):
        located = [r for r in g if math.isfinite(r["phi_j"])]
        large = [r["large"] for r in g]
        phi_inf, phi_err, a, a_err = fit_inverse_sqrt([r["large"] for r in located],
                                                      [r["phi_j"] for r in located])
        out.append({"size_ratio": delta, "x_small": xs, "points": len(located),
                    "large_min": min(large), "large_max": max(large), "phi_inf": phi_inf,
                    "phi_inf_stderr": phi_err, "a": a, "a_stderr": a_err})
    return out


def collapse(phi, n_small, window=0.01):
    """The fall of n_S along a decompression branch (φ in branch order, decreasing) around its
    largest drop between neighbouring states: top and bottom are the largest n_S within
    `window` above that drop and the smallest within `window` below it, and width = delta_phi
    (top − bottom) / largest_drop, the width of a linear fall of the same height at the
    steepest slope found. A step gives the spacing of the states, delta_phi (the fall is as
    steep as the branch can show); a logistic fall whose 10-90 % width is w gives 0.91 w once
    delta_phi ≤ w/5, more on a coarser branch. None for fewer than two states or a branch on
    which n_S never falls."""
    phi = [float(x) for x in phi]
    n = [float(x) for x in n_small]
    if len(phi) < 2:
        return None
    k = max(range(len(phi) - 1), key=lambda i: n[i] - n[i + 1])
    drop = n[k] - n[k + 1]
    if drop <= 0.0:
        return None
    top = max(n[i] for i in range(len(phi)) if phi[k] <= phi[i] <= phi[k] + window)
    bottom = min(n[i] for i in range(len(phi)) if phi[k + 1] - window <= phi[i] <= phi[k + 1])
    delta_phi = phi[k] - phi[k + 1]
    return {"delta_phi": delta_phi, "phi": 0.5 * (phi[k] + phi[k + 1]),
            "width": delta_phi * (top - bottom) / drop, "top": top, "bottom": bottom,
            "largest_drop": drop}


def read_branch(directory):
    """One run directory's system (from summary.json) and its states' φ and n_S, in branch
    order (states.csv)."""
    summary_path = os.path.join(directory, "summary.json")
    states_path = os.path.join(directory, "states.csv")
    try:
        with open(summary_path, encoding="utf-8") as f:
            s = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"{summary_path}: cannot read ({e})")
    try:
        row = {**identity(s), "directory": directory}
    except (KeyError, TypeError, ValueError) as e:
        raise InputError(f"{summary_path}: lacks or mistypes {e}")
    try:
        with open(states_path, encoding="utf-8", newline="") as f:
            states = list(csv.DictReader(f))
        phi = [float(r["phi"]) for r in states]
        n_small = [float(r["n_small"]) for r in states]
    except OSError as e:
        raise InputError(f"{states_path}: cannot read ({e})")
    except (KeyError, TypeError, ValueError) as e:
        raise InputError(f"{states_path}: lacks or mistypes {e}")
    return row, phi, n_small


def collapses(directories):
    """One row of COLLAPSE_COLUMNS per run directory whose n_S falls somewhere."""
    out = []
    for d in directories:
        row, phi, n_small = read_branch(d)
        c = collapse(phi, n_small)
        if c is not None:
            out.append({**row, **c})
    return out


def figure(table_rows, fit_rows, collapse_rows=()):
    """φ_J against 1/√N_L with the fits, and the jump against N_L; with collapse rows a third
    panel, the width of each branch's collapse against N_L beside the spacing of its states."""
    panels = 3 if collapse_rows else 2
    fig, axes = plt.subplots(1, panels, figsize=(5.5 * panels, 4.2))
    left, right = axes[0], axes[1]
    keys = sorted({(r["size_ratio"], r["x_small"]) for r in table_rows})
    colours = {k: plt.get_cmap("tab10")(i % 10) for i, k in enumerate(keys)}
    fit_of = {(f["size_ratio"], f["x_small"]): f for f in fit_rows}
    for k in keys:
        g = [r for r in table_rows if (r["size_ratio"], r["x_small"]) == k]
        if len(g) < 2:
            continue  # one N_L: nothing to say about its dependence
        c = colours[k]
        marker = "o" if k[0] < 0.2 else "s"
        label = rf"$\delta$ = {k[0]:g}, $X_S$ = {k[1]:g}"
        x = [1.0 / math.sqrt(r["large"]) for r in g]
        left.errorbar(x, [r["phi_j_mean"] for r in g],
                      yerr=[r["phi_j_std"] if math.isfinite(r["phi_j_std"]) else 0.0 for r in g],
                      color=c, marker=marker, ls="none", capsize=3, label=label)
        f = fit_of[k]
        if math.isfinite(f["phi_inf"]):
            xs = np.linspace(0.0, max(x), 20)
            left.plot(xs, f["phi_inf"] - f["a"] * xs, color=c, lw=1)
        for r in g:
            right.errorbar([r["large"]], [r["jump_mean"]],
                           yerr=[r["jump_std"] if math.isfinite(r["jump_std"]) else 0.0],
                           color=c, marker=marker, capsize=3,
                           mfc=c if r["second_transition_count"] * 2 >= r["seeds"] else "white")
        right.plot([r["large"] for r in g], [r["jump_mean"] for r in g], color=c, lw=1)
    left.set_xlabel(r"$1/\sqrt{N_L}$")
    left.set_ylabel(r"$\phi_J$")
    left.set_xlim(left=0.0)
    left.legend(fontsize=8)
    right.set_xscale("log")
    right.set_xlabel(r"$N_L$")
    right.set_ylabel(r"largest single-interval rise of $n_S$")
    right.set_ylim(0.0, 1.0)
    right.set_title("filled: a second transition in most seeds", fontsize=10)
    if collapse_rows:
        collapse_panel(axes[2], collapse_rows)
    # One N_L axis for the jump and the collapse, spanning every size either shows.
    sizes = [r["large"] for r in table_rows] + [r["large"] for r in collapse_rows]
    for ax in axes[1:] if sizes else ():
        ax.set_xlim(min(sizes) / 1.3, max(sizes) * 1.3)
    return fig


def collapse_panel(ax, collapse_rows):
    """Each branch's collapse width at its N_L, one marker per spacing Δφ of the states, with
    the width a step has at that spacing (Δφ itself) as a dotted line."""
    spacings = sorted({round(r["delta_phi"], 6) for r in collapse_rows}, reverse=True)
    markers = ["o", "s", "^", "D"]
    for i, spacing in enumerate(spacings):
        g = [r for r in collapse_rows if round(r["delta_phi"], 6) == spacing]
        c = plt.get_cmap("tab10")(i % 10)
        ax.plot([r["large"] for r in g], [r["width"] for r in g], ls="none",
                marker=markers[i % len(markers)], color=c, mfc="white",
                label=rf"$\Delta\phi$ = {spacing:g}")
        ax.axhline(spacing, color=c, ls=":", lw=1)
    ax.set_xscale("log")
    ax.set_xlabel(r"$N_L$")
    ax.set_ylabel(r"width of the collapse of $n_S$")
    ax.set_ylim(bottom=0.0)
    ax.set_title("dotted: a step at the branch's spacing", fontsize=10)
    ax.legend(fontsize=8)


def save_figure(fig, out_dir, written):
    os.makedirs(out_dir, exist_ok=True)
    for ext in ("png", "pdf"):
        path = os.path.join(out_dir, f"finite_size.{ext}")
        fig.savefig(path, bbox_inches="tight", dpi=150)
        written.append(path)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog=PROG, description="The finite-size table, fits and "
                                 "figure from jamdem sweep directories.")
    ap.add_argument("directories", metavar="DIR", nargs="+")
    ap.add_argument("--also", metavar="DIR", nargs="+", default=[],
                    help="directories whose points join at the DIRs' (size ratio, X_S) only")
    ap.add_argument("--branches", metavar="RUN_DIR", nargs="+", default=[],
                    help="run directories whose collapse of n_S is measured "
                    "(finite_size_collapse.csv)")
    ap.add_argument("--out", metavar="DIR", default=os.path.join("results", "finite_size"),
                    help="output directory (default results/finite_size)")
    args = ap.parse_args(argv)
    try:
        rows = joined_points([read_points(d) for d in args.directories],
                             [read_points(d) for d in args.also])
        collapse_rows = collapses(args.branches)
    except InputError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    table_rows, fit_rows = table(rows), fits(rows)
    os.makedirs(args.out, exist_ok=True)
    written = []
    tables = [("finite_size_table.csv", TABLE_COLUMNS, table_rows),
              ("finite_size_fits.csv", FIT_COLUMNS, fit_rows)]
    if args.branches:
        tables.append(("finite_size_collapse.csv", COLLAPSE_COLUMNS, collapse_rows))
    for name, columns, data in tables:
        path = os.path.join(args.out, name)
        write_csv(path, columns, data)
        written.append(path)
    save_figure(figure(table_rows, fit_rows, collapse_rows), args.out, written)
    for path in written:
        print(path)
    return 0
