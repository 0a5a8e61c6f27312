#!/usr/bin/env bash
# `mpirun -np 2 jamdem sweep` (loopback, oversubscribed) gives the threaded sweep's tables.
set -u
jamdem=$1
configs=$2
mpirun=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # CI runs as root
export OMPI_MCA_btl=self,vader OMPI_MCA_plm_rsh_agent=false      # one host, no ssh
args=("$configs/quick_diagram.toml" --set system.particles=400 --set protocol.phi_max=0.75
      --set protocol.phi_end=0.62 --set protocol.compression_rate=0.02
      --set protocol.decompression_rate=0.005 --set relaxation.max_steps=5000
      --set "sweep.size_ratios=[0.5, 1.0]" --set "sweep.x_small=[0.2, 0.4]" --set sweep.seeds=1)
table() { cut -d, -f1-17,19 "$1"; }
"$jamdem" sweep -q "${args[@]}" -j 2 -o "$work/threads" >/dev/null || { echo "FAIL: threaded sweep"; exit 1; }
out=$("$mpirun" -np 2 --oversubscribe "$jamdem" sweep "${args[@]}" -o "$work/mpi" 2>&1) \
    || { echo "FAIL: mpirun sweep: $out"; exit 1; }
by0=$(grep -c "rank 0: point .* done" <<<"$out")
by1=$(grep -c "rank 1: point .* done" <<<"$out")
echo "points run by rank 0: $by0, by rank 1: $by1"
[ "$by0" -ge 1 ] && [ "$by1" -ge 1 ] || { echo "FAIL: both ranks should run points"; echo "1 failed"; exit 1; }
if cmp -s <(table "$work/threads/points.csv") <(table "$work/mpi/points.csv") \
    && cmp -s "$work/threads/summary.csv" "$work/mpi/summary.csv"; then
    echo "ok: mpirun -np 2 tables identical to the threaded sweep"
    echo "0 failed"
else
    echo "FAIL: tables differ"; diff <(table "$work/threads/points.csv") <(table "$work/mpi/points.csv")
    echo "1 failed"; exit 1
fi
