#!/usr/bin/env bash
# jamdem and LAMMPS on the same state: a few hundred steps at fixed volume, same dt, same model,
# must give the same trajectory to round-off: kinetic energy (relative 1e-9), positions (1e-9 of
# a small diameter) and net forces (1e-9 of a contact force, p d_S²) at the end. The virial pressure is
# printed, not compared exactly: jamdem observes the dashpot part at the full-step velocities,
# LAMMPS at the half-step ones of its last force evaluation (a 1e-7 difference here).
# Usage: twin_test.sh JAMDEM TWIN_STEPS LMP CONFIGS_DIR
set -euo pipefail
jamdem=$1 twin=$2 lmp=$3 configs=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A dense bidisperse state from jamdem itself (δ = 0.5, X_S = 0.5, N = 400, at φ_max = 0.75).
"$jamdem" run -q "$configs/quickstart.toml" -o "$work/run" --set system.particles=400 \
    --set system.size_ratio=0.5 --set system.x_small=0.5 --set protocol.phi_end=0.745 \
    --set output.snapshot_every=1 >/dev/null
steps=400 every=50
"$twin" "$work/run/snapshots/state_0000.data" "$work/twin.data" $steps $every "$work/jamdem_final.txt" \
    > "$work/jamdem.txt"
dt=$(awk '/^dt/{print $2}' "$work/jamdem.txt")
(cd "$work" && "$lmp" -in "$here/in.twin.lmp" -var data twin.data -var dt "$dt" \
    -var steps $steps -var every $every -var skin 0.00075 -log lammps.log >/dev/null)
awk '/^ *Step/{on=1; next} /^Loop time/{on=0} on && NF==3 {print $1, $2, $3}' "$work/lammps.log" \
    > "$work/lammps.txt"
grep -v '^dt' "$work/jamdem.txt" > "$work/jamdem_rows.txt"
[ "$(wc -l < "$work/lammps.txt")" -eq $((steps / every + 1)) ] || {
    echo "FAIL: LAMMPS printed $(wc -l < "$work/lammps.txt") rows"; cat "$work/lammps.log"; exit 1; }
paste "$work/jamdem_rows.txt" "$work/lammps.txt" | awk '
    function rel(a, b) { d = a - b; if (d < 0) d = -d; s = (a < 0 ? -a : a); return s > 0 ? d / s : d }
    { if ($1 != $4) { print "FAIL: step mismatch"; exit 1 }
      rp = rel($2, $5); rk = rel($3, $6); if (rp > worst_p) worst_p = rp; if (rk > worst_k) worst_k = rk
      printf "step %4d  p_vir jamdem %.12e LAMMPS %.12e   E_kin jamdem %.12e LAMMPS %.12e\n", $1, $2, $5, $3, $6 }
    END { printf "worst relative difference: virial pressure %.3g, kinetic energy %.3g\n", worst_p, worst_k
          if (worst_k > 1e-9) { print "FAIL: kinetic energy beyond round-off"; exit 1 } }'
# Positions (minimum image, box side L) and forces of every particle at the last step.
L=$(awk '/ITEM: BOX BOUNDS/{getline; print $2 - $1; exit}' "$work/final.txt")
awk '/ITEM: ATOMS/{on=1; next} on' "$work/final.txt" > "$work/lammps_final.txt"
pressure=$(tail -1 "$work/lammps.txt" | awk '{print $2}')
paste -d' ' "$work/jamdem_final.txt" "$work/lammps_final.txt" | awk -v L="$L" -v dS=0.0015 -v p="$pressure" '
    function abs(x) { return x < 0 ? -x : x }
    function img(d) { while (d > L / 2) d -= L; while (d < -L / 2) d += L; return d }
    { if ($1 != $8) { print "FAIL: id mismatch"; exit 1 }
      for (c = 2; c <= 4; ++c) { d = abs(img($c - $(c + 7))); if (d > dx) dx = d }
      for (c = 5; c <= 7; ++c) { d = abs($c - $(c + 7)); if (d > df) df = d } }
    END { f = p * dS * dS
          printf "%d particles: largest position difference %.3g d_S, net force difference %.3g p d_S^2\n", NR, dx / dS, df / f
          if (dx > 1e-9 * dS || df > 1e-9 * f) { print "FAIL: beyond round-off"; exit 1 } }'
echo "0 failed"
