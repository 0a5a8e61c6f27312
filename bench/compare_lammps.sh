#!/usr/bin/env bash
# jamdem against Debian's LAMMPS on the three peer cases (bench/peers/lammps/README.md), side
# by side on this machine: in each repetition every case runs in LAMMPS (each neighbor style)
# and then in jamdem, on the same core, so the two runs of a ratio are seconds apart and drifts
# of the host hit both alike; the ratio reported is the median over repetitions. Same packings
# (the peer's data files), same dt, same skin (0.5 d_S), one core each.
# Usage: bench/compare_lammps.sh [reps=3] [out.csv=bench/results/<host>.csv]
#        bench/compare_lammps.sh large [reps=5] [out.csv=bench/results/<host>_large.csv]
# The large mode runs cases (a) and (c) tiled 3 × 3 × 3 (N = 162 000: LAMMPS's `replicate`,
# jamdem_bench's peer_scaling) and adds each engine's memory: LAMMPS's own report ("Per MPI
# rank memory allocation") and both processes' peak resident set.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
peer=$here/bench/peers/lammps
if [ "${1:-}" = large ]; then
    exec bash "$here/bench/compare_lammps_large.sh" "${@:2}"
fi
reps=${1:-3}
out=${2:-$here/bench/results/$(hostname -s | tr -c 'a-zA-Z0-9\n' '_').csv}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

command -v lmp >/dev/null || { echo "compare_lammps: needs LAMMPS (apt-get install lammps)"; exit 2; }
[ -f "$here/build/bench/CMakeCache.txt" ] || cmake --preset bench -G Ninja -S "$here" >/dev/null
cmake --build "$here/build/bench" --target jamdem_bench >/dev/null
for c in a b c; do zcat "$peer/data/lammps_$c.data.gz" > "$work/data.$c"; done

export OMP_NUM_THREADS=1
# Both engines on the same core: a VM's vCPUs can differ in speed for minutes at a time, and a
# process the scheduler happens to place on the slower one would lose alone.
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
# Case by case, LAMMPS then jamdem, so that the two runs of a ratio are seconds apart.
declare -A settings=([a]="a_multi a_bin" [b]="b_multi b_bin" [c]="c_bin"
                     [a_deform]="a_multi_def a_bin_def")
for r in $(seq 1 "$reps"); do
    for case in a b c a_deform; do
        echo "repetition $r/$reps: $case"
        SA=10000 SB=5000 SC=5000 CASES="${settings[$case]}" \
            "${pin[@]}" bash "$peer/bench.sh" "$work" 1 >/dev/null 2>&1 || { echo "LAMMPS run failed"; exit 1; }
        mv "$work/bench_results.tsv" "$work/lammps.$r.$case.tsv"
        "${pin[@]}" "$here/build/bench/bench/jamdem_bench" --benchmark_filter="peer_benchmark/$case/" \
            --benchmark_format=json > "$work/jamdem.$r.$case.json" 2>/dev/null
    done
done

PYTHONPATH=$here/bench /usr/bin/python3 - "$work" "$reps" "$out" <<'PY'
import csv, json, statistics, sys
from bench_csv import cpu_model, write_rows
work, reps, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
cases = ["a", "b", "c", "a_deform"]
lammps, jamdem, ratios, hashes = {}, {}, {}, {}  # case -> one value per repetition
for r in range(1, reps + 1):
    for case in cases:
        # LAMMPS's faster neighbor style of the repetition.
        l = max(float(row["part_steps_per_s"])
                for row in csv.DictReader(open(f"{work}/lammps.{r}.{case}.tsv"), delimiter="\t"))
        (b,) = json.load(open(f"{work}/jamdem.{r}.{case}.json"))["benchmarks"]
        j = b["items_per_second"]
        lammps.setdefault(case, []).append(l)
        jamdem.setdefault(case, []).append(j)
        ratios.setdefault(case, []).append(j / l)
        hashes.setdefault(case, set()).add(b["hash"])
cpu = cpu_model()
rows = []
for case in cases:
    j, l = statistics.median(jamdem[case]), statistics.median(lammps[case])
    rows.append({"case": case, "jamdem_particle_steps_per_s": f"{j:.4g}",
                 "lammps_particle_steps_per_s": f"{l:.4g}",
                 "ratio": f"{statistics.median(ratios[case]):.2f}",
                 "ratio_min": f"{min(ratios[case]):.2f}", "ratio_max": f"{max(ratios[case]):.2f}",
                 "jamdem_min": f"{min(jamdem[case]):.4g}", "jamdem_max": f"{max(jamdem[case]):.4g}",
                 "lammps_min": f"{min(lammps[case]):.4g}", "lammps_max": f"{max(lammps[case]):.4g}",
                 "reps": reps, "deterministic": "yes" if len(hashes[case]) == 1 else "NO",
                 "cpu": cpu})
write_rows(out, rows)
print(f"{'case':<10} {'jamdem':>12} {'LAMMPS':>12} {'ratio':>6} {'range':>11}")
for r in rows:
    print(f"{r['case']:<10} {r['jamdem_particle_steps_per_s']:>12} {r['lammps_particle_steps_per_s']:>12} "
          f"{r['ratio']:>6} {r['ratio_min']:>5}-{r['ratio_max']}")
print(f"written {out}")
PY
