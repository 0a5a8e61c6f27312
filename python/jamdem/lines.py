"""The jamming diagram's lines located from the committed points of sweep directories: the
onset δ* of the additional line, its ends in X_S at each δ, and the position X_S* of the φ_J
maximum with a bootstrap over seeds.

    /usr/bin/python3 python/transition_lines.py DIR [DIR ...] [--out FILE]

Definitions (docs/analysis.md, "Across a sweep: the lines of the diagram"):
- at a point (δ, X_S) with at least two seeds the additional line is present when at least two
  thirds of them, and two, show a second transition, and absent otherwise; with fewer seeds it
  is undecided;
- at a δ the line appears (`line` = yes) when it is present at some X_S, is absent (no) when it
  is absent at every X_S, and is undecided otherwise; δ* is bracketed by the largest δ where it
  appears and the smallest δ above that where it is absent;
- its ends at a δ where it appears: the lowest and the highest X_S where it is present, each
  with the grid X_S beyond it if the line is absent there (nan at the grid's edge or where that
  point is undecided);
- X_S*: a parabola fitted by least squares to every seed's φ_J at the X_S of the highest seed
  mean and the two grid points either side of it (0 < X_S < 1); its vertex, with half the
  16–84 % range of the vertex over kBootstrap resamplings (a fixed random seed per δ: the same
  points give the same numbers), and the fraction of resamplings whose parabola has a maximum
  inside the window. A resampling draws the seeds at each X_S with replacement and shifts
  them by one uniform draw within ± their φ_J resolution h (every branch's states lie on one
  grid, so a φ_J is known only to the interval it lies in): seeds that agree to the last state
  do not make the vertex exact. "Flat" when the curvature is not negative by two of its
  standard errors (from the residuals) or the vertex lies outside the fitted X_S; nan (not
  flat) when an X_S of the window has fewer than two seeds.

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
           "x_small_star_err", "x_small_star_bootstrap_maxima", "x_small_star_flat",
           "phi_j_max_mean"]
kBootstrap = 2000
kBootstrapSeed = 20201118  # the paper's publication date
kWindow = 2  # grid points either side of the highest mean


PRESENT, ABSENT, UNDECIDED = "yes", "no", "undecided"


def presence(seeds, transitions):
    """The additional line at a point: PRESENT with two thirds of its seeds, and two, showing
    a second transition, UNDECIDED with fewer than two seeds, else ABSENT."""
    if seeds < 2:
        return UNDECIDED
    return PRESENT if transitions >= 2 and 3 * transitions >= 2 * seeds else ABSENT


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
    """(X_S*, its bootstrap error, the fraction of resamplings with a maximum, flat) from
    {X_S: [(φ_J, its resolution) of each seed]}; nan and not flat with fewer than three X_S in
    the window or one with fewer than two seeds."""
    grid = sorted(by_x_small)
    means = [float(np.mean([phi for phi, _ in by_x_small[x]])) for x in grid]
    top = int(np.argmax(means))
    window = grid[max(0, top - kWindow):top + kWindow + 1]
    if len(window) < 3 or min(len(by_x_small[x]) for x in window) < 2:
        return math.nan, math.nan, math.nan, False
    xs = [x for x in window for _ in by_x_small[x]]
    a, b, a_err = parabola(xs, [phi for x in window for phi, _ in by_x_small[x]])
    star = -b / (2.0 * a) if a < 0.0 else math.nan
    if not (a < -2.0 * a_err and window[0] <= star <= window[-1]):
        return math.nan, math.nan, math.nan, True
    vertices = []
    for _ in range(kBootstrap):
        ys = []
        for x in window:
            seeds = by_x_small[x]
            # The states of every seed's branch lie on one grid: a common shift within ± h.
            shift = rng.uniform(-1.0, 1.0)
            ys += [seeds[i][0] + shift * seeds[i][1]
                   for i in rng.integers(len(seeds), size=len(seeds))]
        ra, rb, _ = parabola(xs, ys)
        if ra < 0.0 and window[0] <= -rb / (2.0 * ra) <= window[-1]:
            vertices.append(-rb / (2.0 * ra))
    if not vertices:
        return star, math.nan, 0.0, False
    low, high = np.percentile(vertices, [16.0, 84.0])
    return star, 0.5 * float(high - low), len(vertices) / kBootstrap, False


def lines(rows):
    """One dict per δ (COLUMNS), and the onset bracket (δ_below, δ_above) — nan where the
    points do not bound it."""
    by_delta = {}
    for r in rows:
        by_delta.setdefault(key(r)[0], {}).setdefault(key(r)[1], []).append(r)
    out = []
    for delta in sorted(by_delta):
        points = by_delta[delta]
        grid = sorted(points)
        here = [presence(len(points[x]), sum(p["second_transition"] for p in points[x]))
                for x in grid]
        if PRESENT in here:
            line = PRESENT
        elif all(h == ABSENT for h in here):
            line = ABSENT
        else:
            line = UNDECIDED
        row = {"size_ratio": delta, "x_small_points": len(grid),
               "seeds_min": min(len(points[x]) for x in grid), "line": line}
        on = [i for i, h in enumerate(here) if h == PRESENT]
        for end, i, step in (("low", on[0] if on else None, -1),
                             ("high", on[-1] if on else None, 1)):
            beyond = None if i is None else i + step
            row[f"x_small_{end}"] = grid[i] if i is not None else math.nan
            row[f"x_small_{end}_without"] = (
                grid[beyond] if beyond is not None and 0 <= beyond < len(grid)
                and here[beyond] == ABSENT else math.nan)
        # X_S = 0 and 1 are one species: the maximum is sought between them, over the seeds
        # whose branch located φ_J.
        mixed = {x: v for x in grid if 0.0 < x < 1.0
                 for v in [[(p["phi_j"], p["phi_j_resolution"]) for p in points[x]
                            if math.isfinite(p["phi_j"])]] if v}
        rng = np.random.default_rng([kBootstrapSeed, round(delta * 1e6)])
        star, err, maxima, flat = (maximum_position(mixed, rng) if mixed
                                   else (math.nan, math.nan, math.nan, False))
        row.update({"x_small_star": star, "x_small_star_err": err,
                    "x_small_star_bootstrap_maxima": maxima, "x_small_star_flat": int(flat),
                    "phi_j_max_mean": max(float(np.mean([phi for phi, _ in v]))
                                          for v in mixed.values())
                    if mixed else math.nan})
        out.append(row)
    appearing = [r["size_ratio"] for r in out if r["line"] == PRESENT]
    last = max(appearing) if appearing else math.nan
    above = [r["size_ratio"] for r in out if r["line"] == ABSENT
             and not r["size_ratio"] <= last]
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
        print(f"{PROG}: the additional line appears at no size ratio"
              + (f"; absent from {above:g}" if math.isfinite(above) else ""))
    else:
        print(f"{PROG}: the additional line appears up to size ratio {below:g}; "
              + (f"onset between {below:g} and {above:g}" if math.isfinite(above)
                 else "no size ratio above it is decided absent"))
    print(out)
    return 0
