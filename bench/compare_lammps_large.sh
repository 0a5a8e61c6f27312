#!/usr/bin/env bash
# The large mode of bench/compare_lammps.sh: cases (a) δ = 0.15, X_S = 0.1 and (c) δ = 1 tiled
# 3 × 3 × 3 (N = 162 000), LAMMPS (`replicate`, each neighbor style of the case, the faster
# counted) then jamdem_bench's peer_scaling on the same core, repetition by repetition; the
# ratio reported is the median over repetitions. Memory: each process's peak resident set
# (/usr/bin/time), and LAMMPS's own report of its arrays ("Per MPI rank memory allocation").
# Usage: bench/compare_lammps_large.sh [reps=5] [out.csv=bench/results/<host>_large.csv]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
peer=$here/bench/peers/lammps
reps=${1:-5}
out=${2:-$here/bench/results/$(hostname -s | tr -c 'a-zA-Z0-9\n' '_')_large.csv}
tiles=3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

command -v lmp >/dev/null || { echo "compare_lammps: needs LAMMPS (apt-get install lammps)"; exit 2; }
[ -x /usr/bin/time ] || { echo "compare_lammps: needs /usr/bin/time (apt-get install time)"; exit 2; }
[ -f "$here/build/bench/CMakeCache.txt" ] || cmake --preset bench -G Ninja -S "$here" >/dev/null
cmake --build "$here/build/bench" --target jamdem_bench >/dev/null
for c in a c; do zcat "$peer/data/lammps_$c.data.gz" > "$work/data.$c"; done
cp "$peer"/*.lmp "$work"

export OMP_NUM_THREADS=1
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
declare -A delta=([a]=0.15 [c]=1) dt=([a]=4.340082e-08 [c]=8.234147e-07) \
    steps=([a]=300 [c]=150) styles=([a]="multi bin" [c]="bin")
for r in $(seq 1 "$reps"); do
    for case in a c; do
        echo "repetition $r/$reps: $case"
        for style in ${styles[$case]}; do
            (cd "$work" && "${pin[@]}" /usr/bin/time -f %M -o "rss.$r.$case.$style" \
                lmp -nocite -in in.bench.lmp -var data "data.$case" -var delta "${delta[$case]}" \
                -var dt "${dt[$case]}" -var nstyle "$style" -var nsteps "${steps[$case]}" \
                -var skinf 0.5 -var tr 0 -var tiles "$tiles" -log "log.$r.$case.$style" \
                -screen none) || { echo "LAMMPS run failed"; exit 1; }
        done
        "${pin[@]}" /usr/bin/time -f %M -o "$work/rss.$r.$case.jamdem" \
            "$here/build/bench/bench/jamdem_bench" \
            --benchmark_filter="peer_scaling/$case/threads:1/tiles:$tiles/" \
            --benchmark_format=json > "$work/jamdem.$r.$case.json" 2>/dev/null
    done
done

PYTHONPATH=$here/bench /usr/bin/python3 - "$work" "$reps" "$out" <<'PY'
import glob, json, re, statistics, sys
from bench_csv import cpu_model, write_rows
work, reps, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
rows = []
for case in ["a", "c"]:
    lammps, jamdem, ratios, lammps_rss, lammps_report, jamdem_rss, hashes = [], [], [], [], [], [], set()
    for r in range(1, reps + 1):
        best = None
        for log in glob.glob(f"{work}/log.{r}.{case}.*"):
            style = log.rsplit(".", 1)[1]
            t = open(log).read()
            m = re.search(r"Loop time of ([\d.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", t)
            rate = int(m.group(2)) * int(m.group(3)) / float(m.group(1))
            mem = float(re.search(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+) \|", t).group(1))
            rss = 1024.0 * float(open(f"{work}/rss.{r}.{case}.{style}").read().split()[-1])
            if best is None or rate > best[0]:
                best = (rate, mem, rss, int(m.group(3)))
        (b,) = json.load(open(f"{work}/jamdem.{r}.{case}.json"))["benchmarks"]
        n = best[3]
        lammps.append(best[0])
        jamdem.append(b["items_per_second"])
        ratios.append(b["items_per_second"] / best[0])
        lammps_report.append(best[1] * 2**20 / n)
        lammps_rss.append(best[2] / n)
        jamdem_rss.append(1024.0 * float(open(f"{work}/rss.{r}.{case}.jamdem").read().split()[-1]) / n)
        hashes.add(b["hash"])
    med = statistics.median
    rows.append({"case": case, "particles": n,
                 "jamdem_particle_steps_per_s": f"{med(jamdem):.4g}",
                 "lammps_particle_steps_per_s": f"{med(lammps):.4g}",
                 "ratio": f"{med(ratios):.2f}", "ratio_min": f"{min(ratios):.2f}",
                 "ratio_max": f"{max(ratios):.2f}",
                 "jamdem_peak_rss_bytes_per_particle": f"{med(jamdem_rss):.0f}",
                 "lammps_peak_rss_bytes_per_particle": f"{med(lammps_rss):.0f}",
                 "lammps_reported_bytes_per_particle": f"{med(lammps_report):.0f}",
                 "reps": reps, "deterministic": "yes" if len(hashes) == 1 else "NO",
                 "cpu": cpu_model()})
write_rows(out, rows)
for r in rows:
    print(f"{r['case']}: N {r['particles']}  jamdem {r['jamdem_particle_steps_per_s']}  LAMMPS "
          f"{r['lammps_particle_steps_per_s']}  ratio {r['ratio']} ({r['ratio_min']}-{r['ratio_max']})  "
          f"bytes/particle: jamdem RSS {r['jamdem_peak_rss_bytes_per_particle']}, LAMMPS RSS "
          f"{r['lammps_peak_rss_bytes_per_particle']}, LAMMPS report {r['lammps_reported_bytes_per_particle']}")
print(f"written {out}")
PY
