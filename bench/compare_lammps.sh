#!/usr/bin/env bash
# jamdem against Debian's LAMMPS on the three peer cases (../shared/peers/lammps/README.md), side
# by side on this machine: repetitions interleave one LAMMPS run of every setting with one
# jamdem run, so drifts of the background load hit both alike. Same packings (the peer's data
# files), same dt, same skin (0.5 d_S), one core each.
# Usage: bench/compare_lammps.sh [reps=3] [out.csv=bench/results/<host>.csv]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
peer=$(cd "$here/../shared/peers/lammps" && pwd)
reps=${1:-3}
out=${2:-$here/bench/results/$(hostname -s | tr -c 'a-zA-Z0-9\n' '_').csv}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

command -v lmp >/dev/null || { echo "compare_lammps: needs LAMMPS (apt-get install lammps)"; exit 2; }
[ -f "$here/build/bench/CMakeCache.txt" ] || cmake --preset bench -G Ninja -S "$here" >/dev/null
cmake --build "$here/build/bench" --target jamdem_bench >/dev/null
for c in a b c; do zcat "$peer/data/lammps_$c.data.gz" > "$work/data.$c"; done

export OMP_NUM_THREADS=1
for r in $(seq 1 "$reps"); do
    echo "repetition $r/$reps: LAMMPS"
    SA=10000 SB=5000 SC=5000 CASES="a_multi a_bin b_multi b_bin c_bin a_multi_def a_bin_def" \
        bash "$peer/bench.sh" "$work" 1 >/dev/null 2>&1 || { echo "LAMMPS run failed"; exit 1; }
    mv "$work/bench_results.tsv" "$work/lammps.$r.tsv"
    echo "repetition $r/$reps: jamdem"
    "$here/build/bench/bench/jamdem_bench" --benchmark_filter=peer_benchmark --benchmark_format=json \
        > "$work/jamdem.$r.json" 2>/dev/null
done

/usr/bin/python3 - "$work" "$reps" "$out" <<'PY'
import csv, glob, json, os, statistics, sys
work, reps, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
lammps = {}  # case -> list over reps of the best neighbor style's throughput
for r in range(1, reps + 1):
    best = {}
    for row in csv.DictReader(open(f"{work}/lammps.{r}.tsv"), delimiter="\t"):
        key = row["case"] + ("_deform" if float(row["trate"]) != 0 else "")
        best[key] = max(best.get(key, 0.0), float(row["part_steps_per_s"]))
    for k, v in best.items():
        lammps.setdefault(k, []).append(v)
jamdem, hashes = {}, {}
for r in range(1, reps + 1):
    for b in json.load(open(f"{work}/jamdem.{r}.json"))["benchmarks"]:
        case = b["name"].split("/")[1]
        jamdem.setdefault(case, []).append(b["items_per_second"])
        hashes.setdefault(case, set()).add(b["hash"])
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
rows = []
for case in ["a", "b", "c", "a_deform"]:
    j, l = statistics.median(jamdem[case]), statistics.median(lammps[case])
    rows.append({"case": case, "jamdem_particle_steps_per_s": f"{j:.4g}",
                 "lammps_particle_steps_per_s": f"{l:.4g}", "ratio": f"{j / l:.2f}",
                 "jamdem_min": f"{min(jamdem[case]):.4g}", "jamdem_max": f"{max(jamdem[case]):.4g}",
                 "lammps_min": f"{min(lammps[case]):.4g}", "lammps_max": f"{max(lammps[case]):.4g}",
                 "reps": reps, "deterministic": "yes" if len(hashes[case]) == 1 else "NO",
                 "cpu": cpu})
os.makedirs(os.path.dirname(out), exist_ok=True)
with open(out + ".tmp", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
os.replace(out + ".tmp", out)
print(f"{'case':<10} {'jamdem':>12} {'LAMMPS':>12} {'ratio':>6}")
for r in rows:
    print(f"{r['case']:<10} {r['jamdem_particle_steps_per_s']:>12} {r['lammps_particle_steps_per_s']:>12} {r['ratio']:>6}")
print(f"written {out}")
PY
