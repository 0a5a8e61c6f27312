"""The complete points of a `jamdem sweep` directory, read from each point's summary.json,
and the tables made from them: what python/jamdem/finite_size.py and python/jamdem/lines.py
read and write."""

import glob
import json
import math
import os


class InputError(Exception):
    """A directory or summary.json that cannot be used; str() names it."""


def read_points(directory):
    """The complete points of a sweep directory, one dict per point (seed). φ_J (± its
    resolution, the half-width of the interval it lies in), n_L and n_S are nan unless the
    branch located φ_J (status "found"); `jump` (the largest rise of n_S
    within one interval) is nan where the branch had no candidate for a second transition."""
    if not os.path.isdir(directory):
        raise InputError(f"{directory}: no such directory")
    rows = []
    for path in sorted(glob.glob(os.path.join(directory, "points", "*", "summary.json"))):
        try:
            with open(path, encoding="utf-8") as f:
                s = json.load(f)
        except (OSError, ValueError) as e:
            raise InputError(f"{path}: cannot read ({e})")
        if not s.get("complete", False):
            continue
        try:
            jam = s["jamming"]
            # Only a branch that jams and unjams within its states locates φ_J; steepest_rise
            # is there only where the branch had a candidate for a second transition.
            found = jam["status"] == "found"
            rise = jam.get("steepest_rise")
            second = bool(jam["second_transition"])
            rows.append({
                **identity(s),
                "status": str(jam["status"]),
                "phi_j": float(jam["phi_j"]) if found else math.nan,
                "phi_j_resolution": float(jam["phi_j_resolution"]) if found else math.nan,
                "second_transition": second,
                "phi_jc": float(rise["phi_jc"]) if second else math.nan,
                "n_large": float(jam["n_large"]) if found else math.nan,
                "n_small": float(jam["n_small"]) if found else math.nan,
                "n_small_star": float(rise["n_small_star"]) if second else math.nan,
                "jump": float(rise["jump"]) if rise is not None else math.nan,
            })
        except (KeyError, TypeError, ValueError) as e:
            raise InputError(f"{path}: lacks or mistypes {e}")
    if not rows:
        raise InputError(f"{directory}: no complete point (points/*/summary.json)")
    return rows


def identity(summary):
    """A run's place in a study, from its summary.json: δ, requested X_S, N_L, N and seed.
    Raises KeyError, TypeError or ValueError where the summary lacks or mistypes them."""
    system = summary["system"]
    return {"size_ratio": float(system["size_ratio"]),
            "x_small": float(system["x_small_requested"]),
            "large": int(system["large_particles"]),
            "particles": int(system["large_particles"]) + int(system["small_particles"]),
            "seed": int(summary["seed"])}


def key(row):
    """(δ, requested X_S) of a point, rounded so that equal grid values compare equal."""
    return (round(row["size_ratio"], 9), round(row["x_small"], 9))


def write_csv(path, columns, rows):
    """A table of dicts, written whole under a temporary name and then renamed."""
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(",".join(columns) + "\n")
        for r in rows:
            f.write(",".join(f"{r[c]:.10g}" if isinstance(r[c], float) else str(r[c])
                             for c in columns) + "\n")
    os.replace(tmp, path)
