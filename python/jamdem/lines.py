"""The jamming diagram's lines located from the committed points of sweep directories
(docs/results.md, "The lines"): the onset δ* of the additional line, its ends in X_S at each δ,
and the position X_S* of the φ_J maximum with a bootstrap over seeds.

    /usr/bin/python3 python/transition_lines.py DIR [DIR ...] [--out FILE]

Definitions (docs/analysis.md, "Locating the lines"):
- the additional line is present at (δ, X_S) when at least two thirds of the seeds there, and
  at least two, show a second transition;
- it appears at δ when it is present at some X_S; δ* is bracketed by the largest δ where it
  appears and the next δ of the grid, where it does not;
- its ends at a δ where it appears: the lowest and the highest X_S where it is present, each
  with the grid X_S beyond it, where it is not (nan at the grid's edge);
- X_S*: a parabola fitted by least squares to every seed's φ_J at the X_S of the highest seed
  mean and the two grid points either side of it; its vertex, with the standard deviation of
  the vertex over kBootstrap resamplings of the seeds at each X_S (a fixed random seed: the
  same files give the same numbers). "Flat" when the curvature is not negative by two of its
  standard errors (from the residuals) or the vertex lies outside the fitted X_S.

Written to --out (default DIR/transition_lines.csv of the first DIR), one row per δ; the onset
is printed. Exit codes: 0 written, 2 a directory without complete points or bad arguments.
"""

import argparse
import math
import os
import sys

import numpy as np

from .points import InputError, key, read_points, write_csv

PROG = "transition_lines"
COLUMNS = ["size_ratio", "x_small_points", "seeds_min", "line", "x_small_low",
           "x_small_low_without", "x_small_high", "x_small_high_without", "x_small_star",
           "x_small_star_err", "x_small_star_flat", "phi_j_max_mean"]
kBootstrap = 2000
kBootstrapSeed = 20201118  # the paper's publication date
kWindow = 2  # grid points either side of the highest mean


def present(seeds, transitions):
    """Whether the additional line is present at a point: two thirds of its seeds, and two."""
    return transitions >= 2 and 3 * transitions >= 2 * seeds


def parabola(xs, ys):
    """Least squares of y = a x² + b x + c: (a, b, the standard error of a from the residuals;
    nan with no degree of freedom left)."""
    xs, ys = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
    design = np.column_stack([xs * xs, xs, np.ones_like(xs)])
    coef, _, _, _ = np.linalg.lstsq(design, ys, rcond=None)
    dof = len(xs) - 3
    if dof <= 0:
        return float(coef[0]), float(coef[1]), math.nan
    residual = ys - design @ coef
    cov = float(residual @ residual) / dof * np.linalg.pinv(design.T @ design)
    return float(coef[0]), float(coef[1]), math.sqrt(max(cov[0, 0], 0.0))


def maximum_position(by_x_small, rng):
    """(X_S*, its bootstrap standard deviation, flat) from {X_S: [φ_J of each seed]}; nan and
    not flat with fewer than three X_S in the window or no residual degree of freedom."""
    grid = sorted(by_x_small)
    means = [float(np.mean(by_x_small[x])) for x in grid]
    top = int(np.argmax(means))
    window = grid[max(0, top - kWindow):top + kWindow + 1]
    xs = [x for x in window for _ in by_x_small[x]]
    a, b, a_err = parabola(xs, [y for x in window for y in by_x_small[x]])
    if len(window) < 3 or not math.isfinite(a_err):
        return math.nan, math.nan, False
    star = -b / (2.0 * a) if a < 0.0 else math.nan
    if not (a < -2.0 * a_err and window[0] <= star <= window[-1]):
        return math.nan, math.nan, True
    resampled = []
    for _ in range(kBootstrap):
        ys = [y for x in window
              for y in rng.choice(by_x_small[x], size=len(by_x_small[x]))]
        ra, rb, _ = parabola(xs, ys)
        if ra < 0.0:
            resampled.append(-rb / (2.0 * ra))
    return star, float(np.std(resampled)), False


def lines(rows):
    """One dict per δ (COLUMNS), and the onset bracket (δ_below, δ_above) — nan where the
    grid does not bound it."""
    by_delta = {}
    for r in rows:
        by_delta.setdefault(key(r)[0], {}).setdefault(key(r)[1], []).append(r)
    rng = np.random.default_rng(kBootstrapSeed)
    out = []
    for delta in sorted(by_delta):
        points = by_delta[delta]
        grid = sorted(points)
        here = [present(len(points[x]), sum(p["second_transition"] for p in points[x]))
                for x in grid]
        row = {"size_ratio": delta, "x_small_points": len(grid),
               "seeds_min": min(len(points[x]) for x in grid), "line": int(any(here))}
        for end, idx, step in (("low", 0, -1), ("high", -1, 1)):
            on = [i for i, h in enumerate(here) if h]
            if on:
                i = on[idx]
                beyond = i + step
                row[f"x_small_{end}"] = grid[i]
                row[f"x_small_{end}_without"] = (grid[beyond] if 0 <= beyond < len(grid)
                                                 else math.nan)
            else:
                row[f"x_small_{end}"] = row[f"x_small_{end}_without"] = math.nan
        # X_S = 0 and 1 are one species: the maximum is sought between them.
        mixed = {x: [p["phi_j"] for p in points[x]] for x in grid if 0.0 < x < 1.0}
        star, err, flat = maximum_position(mixed, rng) if mixed else (math.nan, math.nan, False)
        row.update({"x_small_star": star, "x_small_star_err": err, "x_small_star_flat": int(flat),
                    "phi_j_max_mean": max(float(np.mean(v)) for v in mixed.values())
                    if mixed else math.nan})
        out.append(row)
    appearing = [r["size_ratio"] for r in out if r["line"]]
    if not appearing:
        return out, (math.nan, out[0]["size_ratio"] if out else math.nan)
    last = max(appearing)
    above = [r["size_ratio"] for r in out if r["size_ratio"] > last]
    return out, (last, min(above) if above else math.nan)


def main(argv=None):
    ap = argparse.ArgumentParser(prog=PROG, description="Locate the additional line's onset "
                                 "and ends and the phi_J maximum from jamdem sweep directories.")
    ap.add_argument("directories", metavar="DIR", nargs="+")
    ap.add_argument("--out", metavar="FILE",
                    help="output CSV (default DIR/transition_lines.csv of the first DIR)")
    args = ap.parse_args(argv)
    try:
        rows = [r for d in args.directories for r in read_points(d)]
    except InputError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    table, (below, above) = lines(rows)
    out = args.out or os.path.join(args.directories[0], "transition_lines.csv")
    write_csv(out, COLUMNS, table)
    if math.isnan(below):
        print(f"{PROG}: the additional line appears at no size ratio")
    else:
        print(f"{PROG}: the additional line appears up to size ratio {below:g}; "
              + (f"onset between {below:g} and {above:g}" if math.isfinite(above)
                 else "the grid holds nothing above it"))
    print(out)
    return 0
