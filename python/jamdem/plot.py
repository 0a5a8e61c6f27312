"""The paper's Figs. 1-3 from a `jamdem sweep` directory (PNG and PDF): fig1, fig2, fig3 and
main (the command line of python/plot_sweep.py).

    /usr/bin/python3 python/plot_sweep.py SWEEP_DIR [--out DIR] [--fig2 DELTA,XS ...]
    python3 -c "import jamdem.plot, sys; sys.exit(jamdem.plot.main(['SWEEP_DIR']))"

Plotting only: every number drawn is read from the sweep's files (points.csv, summary.csv,
furnas.csv, points/*/states.csv); nothing is detected, fitted or averaged here. See
docs/figures.md for what each figure shows.

Exit codes: 0 figures written (a figure whose data is missing is skipped with one line saying
why), 2 points.csv missing or malformed, or bad command-line arguments.
"""

import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

PROG = "plot_sweep"

POINTS_COLUMNS = [
    "size_ratio", "x_small", "seed", "x_small_realised", "large", "small", "status", "phi_j",
    "phi_j_resolution", "phi_j_pressure", "second_transition", "phi_jc", "phi_jc_resolution",
    "n_large", "n_small", "n_small_star", "z_network", "wall_seconds", "directory",
]
SUMMARY_COLUMNS = [
    "size_ratio", "x_small", "seeds", "phi_j_mean", "phi_j_std", "second_transition_count",
    "phi_jc_mean", "phi_jc_std", "n_large_mean", "n_large_std", "n_small_mean", "n_small_std",
    "n_small_star_mean", "n_small_star_std",
]
FURNAS_COLUMNS = ["x_small", "phi_furnas"]
STATES_COLUMNS = ["phi", "z_ll", "z_ls", "z_sl", "z_ss", "z_mix", "n_large", "n_small"]

# Column types; anything not listed is a float ("nan", "inf" and "" read as nan / inf).
STRING_COLUMNS = {"status", "directory"}
INT_COLUMNS = {"seed", "large", "small", "second_transition", "seeds",
               "second_transition_count", "index", "branch_step", "contacts", "rattlers",
               "relaxation_steps", "converged"}
# Columns that must hold a finite number in every row (they identify the row).
KEY_COLUMNS = {"size_ratio", "x_small", "phi"}

# Fig. 3: the paper's two size ratios.
FIG3_DELTAS = (0.15, 0.28)
# Fig. 2 default: the X_S closest to this value, for every delta < 1.
FIG2_DEFAULT_XS = 0.1
TOL = 1e-9

plt.rcParams.update({
    "font.size": 11,
    "axes.labelsize": 13,
    "axes.titlesize": 12,
    "legend.fontsize": 10,
    "xtick.direction": "in",
    "ytick.direction": "in",
    "xtick.top": True,
    "ytick.right": True,
    "pdf.fonttype": 42,
    "savefig.dpi": 150,
})


class CsvError(Exception):
    """A CSV file is missing or malformed; str() is 'file[:line]: what'."""


# ----------------------------------------------------------------------------------------------
# Reading


def parse_float(text):
    """A float from a CSV field: 'nan' (any case) and the empty field give nan."""
    t = text.strip()
    if t == "" or t.lower() in ("nan", "-nan", "+nan"):
        return math.nan
    return float(t)  # accepts inf, -inf, 1e-3, ...; raises ValueError otherwise


def parse_int(text):
    t = text.strip().lower()
    if t in ("true", "false"):
        return 1 if t == "true" else 0
    v = float(t)  # "1", "1.0"
    if not math.isfinite(v) or v != int(v):
        raise ValueError("not an integer")
    return int(v)


def read_csv(path, required):
    """Rows of a comma-separated file with a header line, as dicts of typed values.

    Every name in `required` must be in the header (extra columns are kept); every row must
    have as many fields as the header. Raises CsvError naming the file (and line)."""
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except FileNotFoundError:
        raise CsvError(f"{path}: no such file")
    except (OSError, UnicodeDecodeError) as e:
        raise CsvError(f"{path}: cannot read ({e})")
    numbered = [(i + 1, ln) for i, ln in enumerate(lines) if ln.strip() != ""]
    if not numbered:
        raise CsvError(f"{path}: empty file (expected a header line)")
    header_line, header = numbered[0][0], [h.strip() for h in numbered[0][1].split(",")]
    missing = [c for c in required if c not in header]
    if missing:
        raise CsvError(f"{path}:{header_line}: header lacks column(s) {', '.join(missing)}")
    rows = []
    for lineno, line in numbered[1:]:
        fields = line.split(",")
        if len(fields) != len(header):
            raise CsvError(f"{path}:{lineno}: {len(fields)} fields, header has {len(header)}")
        row = {}
        for name, text in zip(header, fields):
            try:
                if name in STRING_COLUMNS:
                    value = text.strip()
                elif name in INT_COLUMNS:
                    value = parse_int(text)
                else:
                    value = parse_float(text)
            except ValueError:
                raise CsvError(f"{path}:{lineno}: column {name}: '{text.strip()}' is not a number")
            if name in KEY_COLUMNS and not math.isfinite(value):
                raise CsvError(f"{path}:{lineno}: column {name}: '{text.strip()}' must be finite")
            row[name] = value
        rows.append(row)
    return rows


# ----------------------------------------------------------------------------------------------
# Helpers


def fmt_num(v):
    return f"{v:.4g}"


def same(a, b):
    return abs(a - b) <= TOL * max(1.0, abs(a), abs(b))


def finite(v):
    return v is not None and isinstance(v, (int, float)) and math.isfinite(v)


def err(v):
    """An error bar length: nan (nothing to show) is drawn as none."""
    return v if finite(v) else 0.0


def distinct(values):
    out = []
    for v in sorted(values):
        if not out or not same(out[-1], v):
            out.append(v)
    return out


def delta_colours(deltas):
    """Distinct colours in delta order (tab10; viridis when there are more than 10)."""
    n = len(deltas)
    if n <= 10:
        return {d: plt.get_cmap("tab10")(i) for i, d in enumerate(deltas)}
    cmap = plt.get_cmap("viridis")
    return {d: cmap(0.85 * i / (n - 1)) for i, d in enumerate(deltas)}


def delta_label(d):
    return rf"$\delta$ = {fmt_num(d)}"


def save(fig, out_dir, stem, written):
    os.makedirs(out_dir, exist_ok=True)
    for ext in ("png", "pdf"):
        path = os.path.join(out_dir, f"{stem}.{ext}")
        fig.savefig(path, bbox_inches="tight")
        written.append(path)
    plt.close(fig)


def skip(figure, why):
    print(f"{PROG}: skipping {figure}: {why}")


# ----------------------------------------------------------------------------------------------
# Fig. 1: phi_J and phi_J^c vs X_S, one colour per delta, Furnas limit


def fig1(summary, furnas, out_dir, written):
    name = "Fig. 1 (fig1_jamming_diagram)"
    if summary is None:
        return
    rows = [r for r in summary if finite(r["phi_j_mean"])]
    if not rows:
        skip(name, "summary.csv has no finite phi_j_mean")
        return
    deltas = distinct(r["size_ratio"] for r in rows)
    colours = delta_colours(deltas)
    fig, ax = plt.subplots(figsize=(7.8, 5.0))
    ys = []
    has_jc = False
    handles, labels = [], []
    for d in deltas:
        c = colours[d]
        sel = sorted((r for r in rows if same(r["size_ratio"], d)), key=lambda r: r["x_small"])
        x = np.array([r["x_small"] for r in sel])
        y = np.array([r["phi_j_mean"] for r in sel])
        e = np.array([err(r["phi_j_std"]) for r in sel])
        ys.extend(y - e)
        ys.extend(y + e)
        if d >= 1.0 - TOL and len(sel) == 1:
            # delta = 1: monodisperse, X_S is irrelevant: one point at X_S = 0 drawn across.
            h = ax.axhline(y[0], color=c, ls="--", lw=1.4)
            handles.append(h)
            labels.append(delta_label(d) + " (monodisperse)")
            if e[0] > 0:
                ax.axhspan(y[0] - e[0], y[0] + e[0], color=c, alpha=0.15, lw=0)
            ax.errorbar(x, y, yerr=e, fmt="o", color=c, ms=6, capsize=3, clip_on=False, zorder=4)
            continue
        h = ax.errorbar(x, y, yerr=e, fmt="o-", color=c, ms=5, lw=1.4, capsize=3, zorder=3)
        handles.append(h)
        labels.append(delta_label(d))
        jc = [r for r in sel if r["second_transition_count"] > 0 and finite(r["phi_jc_mean"])]
        if jc:
            has_jc = True
            xj = np.array([r["x_small"] for r in jc])
            yj = np.array([r["phi_jc_mean"] for r in jc])
            ej = np.array([err(r["phi_jc_std"]) for r in jc])
            ys.extend(yj - ej)
            ys.extend(yj + ej)
            ax.errorbar(xj, yj, yerr=ej, fmt="o", mfc="white", mec=c, mew=1.5, ecolor=c, ms=6,
                        ls=(0, (1, 1.5)) if len(jc) > 1 else "none", color=c, lw=1.2,
                        capsize=3, zorder=3)
    if furnas:
        fr = sorted((r for r in furnas if finite(r["phi_furnas"])), key=lambda r: r["x_small"])
        if fr:
            (h,) = ax.plot([r["x_small"] for r in fr], [r["phi_furnas"] for r in fr], "k--",
                           lw=1.5, zorder=2)
            handles.append(h)
            labels.append(r"Furnas, $\delta \to 0$")
    # Marker key: filled = phi_J, open = phi_J^c.
    handles.append(Line2D([], [], marker="o", color="0.3", ls="none", ms=6))
    labels.append(r"$\phi_J$ (mean $\pm$ s.d. over seeds where found)")
    if has_jc:
        handles.append(Line2D([], [], marker="o", mfc="white", mec="0.3", mew=1.5, ls="none",
                              ms=6))
        labels.append(r"$\phi_J^c$ (additional line)")
    ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False,
              borderaxespad=0.0)
    ys = [v for v in ys if math.isfinite(v)]
    lo = min([0.6] + [v - 0.01 for v in ys])
    hi = max([0.9] + [v + 0.01 for v in ys])
    ax.set_xlim(0.0, 1.0)
    ax.set_ylim(lo, hi)
    ax.set_xlabel(r"volume concentration of small particles, $X_\mathrm{S}$")
    ax.set_ylabel(r"jamming density, $\phi_J$, $\phi_J^c$")
    ax.grid(alpha=0.25)
    save(fig, out_dir, "fig1_jamming_diagram", written)


# ----------------------------------------------------------------------------------------------
# Fig. 2: Z_nm and n_L, n_S vs phi along the decompression branch of one point


def pick_point(points, delta, xs):
    """The seed-1 point (or the lowest seed) at exactly (delta, xs); None if none."""
    cands = [p for p in points if same(p["size_ratio"], delta) and same(p["x_small"], xs)]
    if not cands:
        return None
    seed1 = [p for p in cands if p["seed"] == 1]
    return seed1[0] if seed1 else min(cands, key=lambda p: p["seed"])


def fig2_requests_default(points):
    """For every delta < 1: the X_S closest to 0.1 (the smaller one on a tie)."""
    out = []
    for d in distinct(p["size_ratio"] for p in points):
        if d >= 1.0 - TOL:
            continue
        xs = distinct(p["x_small"] for p in points if same(p["size_ratio"], d))
        best = min(xs, key=lambda x: (round(abs(x - FIG2_DEFAULT_XS), 9), x))
        out.append((d, best))
    return out


def vline(ax, phi, half, colour, ls, label):
    if half is not None and finite(half) and half > 0:
        ax.axvspan(phi - half, phi + half, color=colour, alpha=0.12, lw=0)
    ax.axvline(phi, color=colour, ls=ls, lw=1.2, label=label)


def fig2(sweep_dir, points, requests, out_dir, written):
    for delta, xs in requests:
        stem = f"fig2_contacts_d{fmt_num(delta)}_x{fmt_num(xs)}"
        name = f"Fig. 2 ({stem})"
        p = pick_point(points, delta, xs)
        if p is None:
            skip(name, f"points.csv has no point with size_ratio = {fmt_num(delta)} "
                       f"and x_small = {fmt_num(xs)}")
            continue
        states_path = os.path.join(sweep_dir, p["directory"], "states.csv")
        try:
            states = read_csv(states_path, STATES_COLUMNS)
        except CsvError as e:
            skip(name, str(e))
            continue
        if not states:
            skip(name, f"{states_path}: no static states")
            continue
        states.sort(key=lambda s: -s["phi"])  # decompression order
        phi = np.array([s["phi"] for s in states])

        fig, (top, bot) = plt.subplots(2, 1, sharex=True, figsize=(8.2, 7.2),
                                       gridspec_kw={"hspace": 0.06})
        series = [("z_ll", r"$Z_\mathrm{LL}$", "C0", "o"), ("z_ls", r"$Z_\mathrm{LS}$", "C1", "s"),
                  ("z_sl", r"$Z_\mathrm{SL}$", "C2", "^"), ("z_ss", r"$Z_\mathrm{SS}$", "C3", "v"),
                  ("z_mix", r"$Z_\mathrm{mix}$", "C4", "D")]
        # A species with no particles (delta = 1 has X_S = 0) has no curves of its own.
        has = {"l": p["large"] > 0, "s": p["small"] > 0}
        for col, lab, c, m in series:
            pair = col[2:]
            if col != "z_mix" and not all(has[k] for k in pair):
                continue
            if col == "z_mix" and not (has["l"] and has["s"]):
                continue
            top.plot(phi, [s[col] for s in states], marker=m, ms=3.5, lw=1.2, color=c, label=lab)
        bad = [s for s in states if s.get("converged", 1) == 0]
        for key, col, lab, c, m in (("l", "n_large", r"$n_\mathrm{L}$", "C0", "o"),
                                    ("s", "n_small", r"$n_\mathrm{S}$", "C3", "s")):
            if not has[key]:
                continue
            bot.plot(phi, [s[col] for s in states], marker=m, ms=3.5, lw=1.4, color=c, label=lab)
            if bad:
                bot.plot([s["phi"] for s in bad], [s[col] for s in bad], "kx", ms=6, mew=1.2,
                         label="state not converged" if key == "s" or not has["s"] else None)

        notes = []
        if p["status"] == "found" and finite(p["phi_j"]):
            for ax in (top, bot):
                vline(ax, p["phi_j"], p["phi_j_resolution"], "0.25", "--",
                      rf"$\phi_J$ = {p['phi_j']:.4f}" if ax is bot else None)
        else:
            notes.append(f"status: {p['status'].replace('_', ' ')}")
        if p["second_transition"] == 1 and finite(p["phi_jc"]):
            for ax in (top, bot):
                vline(ax, p["phi_jc"], p["phi_jc_resolution"], "C3", ":",
                      rf"$\phi_J^c$ = {p['phi_jc']:.4f}" if ax is bot else None)

        top.set_ylabel(r"partial contact number, $Z_\mathrm{nm}$")
        bot.set_ylabel(r"fraction in force network, $n$")
        bot.set_xlabel(r"packing fraction, $\phi$ (decompression branch)")
        bot.set_ylim(-0.03, 1.03)
        top.set_ylim(bottom=min(0.0, top.get_ylim()[0]))
        for ax in (top, bot):
            ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False,
                      borderaxespad=0.0)
        for ax in (top, bot):
            ax.grid(alpha=0.25)
        xr = p["x_small_realised"]
        title = (rf"$\delta$ = {fmt_num(p['size_ratio'])}, $X_\mathrm{{S}}$ = {fmt_num(xs)}"
                 + (f" (realised {xr:.4f})" if finite(xr) and not same(xr, xs) and
                    abs(xr - xs) > 5e-5 else "")
                 + f", seed {p['seed']}, $N_\mathrm{{L}}$ = {p['large']}, "
                   f"$N_\mathrm{{S}}$ = {p['small']}")
        if notes:
            title += "\n" + "; ".join(notes)
        top.set_title(title)
        save(fig, out_dir, stem, written)


# ----------------------------------------------------------------------------------------------
# Fig. 3: n_S, n_L, n_S* vs X_S for two size ratios


def fig3_deltas(summary):
    present = distinct(r["size_ratio"] for r in summary if r["size_ratio"] < 1.0 - TOL)
    chosen = [d for d in present if any(same(d, w) for w in FIG3_DELTAS)]
    if len(chosen) < 2:
        for d in present:
            if len(chosen) >= 2:
                break
            if not any(same(d, c) for c in chosen):
                chosen.append(d)
    return sorted(chosen)


def fig3(summary, out_dir, written):
    name = "Fig. 3 (fig3_fractions)"
    if summary is None:
        return
    deltas = fig3_deltas(summary)
    if not deltas:
        skip(name, "summary.csv has no size ratio below 1")
        return
    panels = []
    for d in deltas:
        sel = sorted((r for r in summary if same(r["size_ratio"], d)), key=lambda r: r["x_small"])
        if any(finite(r["n_large_mean"]) or finite(r["n_small_mean"]) for r in sel):
            panels.append((d, sel))
    if not panels:
        skip(name, "summary.csv has no finite n_large_mean / n_small_mean for "
                   + ", ".join(delta_label(d).replace("$", "").replace("\\", "") for d in deltas))
        return
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.4), sharey=True,
                             squeeze=False)
    for k, (ax, (d, sel)) in enumerate(zip(axes[0], panels)):
        def draw(col, lab, c, m, open_marker=False, cond=None):
            rs = [r for r in sel if finite(r[col + "_mean"]) and (cond is None or cond(r))]
            if not rs:
                return
            x = [r["x_small"] for r in rs]
            y = [r[col + "_mean"] for r in rs]
            e = [err(r[col + "_std"]) for r in rs]
            kw = dict(mfc="white", mew=1.5) if open_marker else {}
            ax.errorbar(x, y, yerr=e, fmt=m, ls="-" if not open_marker else (0, (1, 1.5)),
                        color=c, mec=c, ms=6, lw=1.3, capsize=3, label=lab, **kw)

        draw("n_small", r"$n_\mathrm{S}$", "C3", "s")
        draw("n_large", r"$n_\mathrm{L}$", "C0", "o")
        draw("n_small_star", r"$n_\mathrm{S}^{*}$ (additional line)", "C3", "D",
             open_marker=True, cond=lambda r: r["second_transition_count"] > 0)
        ax.set_xlim(0.0, 1.0)
        ax.set_ylim(-0.03, 1.05)
        ax.set_xlabel(r"small-particle volume concentration, $X_\mathrm{S}$")
        if k == 0:
            ax.set_ylabel(r"fraction in force network, $n$")
        ax.set_title(f"({chr(ord('a') + k)}) " + delta_label(d))
        ax.grid(alpha=0.25)
        ax.legend(loc="best", framealpha=0.9, edgecolor="none")
    fig.tight_layout()
    save(fig, out_dir, "fig3_fractions", written)


# ----------------------------------------------------------------------------------------------


def parse_fig2(text):
    try:
        a, b = text.split(",")
        d, x = float(a), float(b)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}': expected DELTA,XS, e.g. 0.15,0.1")
    if not (math.isfinite(d) and math.isfinite(x)):
        raise argparse.ArgumentTypeError(f"'{text}': DELTA and XS must be finite")
    return (d, x)


def main(argv=None):
    ap = argparse.ArgumentParser(prog=PROG, description="Draw Figs. 1-3 of Petit et al. (2020) "
                                 "from a jamdem sweep directory, as PNG and PDF.")
    ap.add_argument("sweep_dir", metavar="SWEEP_DIR")
    ap.add_argument("--out", metavar="DIR", help="output directory (default SWEEP_DIR/figures)")
    ap.add_argument("--fig2", metavar="DELTA,XS", type=parse_fig2, action="append",
                    help="draw Fig. 2 for this point (repeatable); default: for every delta < 1 "
                         "the X_S closest to 0.1")
    args = ap.parse_args(argv)
    sweep = args.sweep_dir
    out_dir = args.out or os.path.join(sweep, "figures")

    try:
        points = read_csv(os.path.join(sweep, "points.csv"), POINTS_COLUMNS)
        if not points:
            raise CsvError(f"{os.path.join(sweep, 'points.csv')}: no data rows")
    except CsvError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2

    summary = furnas = None
    try:
        summary = read_csv(os.path.join(sweep, "summary.csv"), SUMMARY_COLUMNS)
    except CsvError as e:
        skip("Fig. 1 and Fig. 3", str(e))
    try:
        furnas = read_csv(os.path.join(sweep, "furnas.csv"), FURNAS_COLUMNS)
    except CsvError as e:
        if summary is not None:
            print(f"{PROG}: Fig. 1 without the Furnas curve: {e}")

    written = []
    fig1(summary, furnas, out_dir, written)
    requests = args.fig2 if args.fig2 else fig2_requests_default(points)
    if not requests:
        skip("Fig. 2", "no size ratio below 1 in points.csv (and no --fig2 given)")
    fig2(sweep, points, requests, out_dir, written)
    fig3(summary, out_dir, written)
    for path in written:
        print(path)
    if not written:
        print(f"{PROG}: no figures written")
    return 0

