#!/usr/bin/env bash
# CLI behaviour: valid commands exit 0, bad input exits 2 with one line naming the option.
source "$(dirname "$0")/common.sh" "$@"

expect() {  # expect CODE PATTERN -- ARGS...
    local code=$1 pattern=$2
    shift 3
    local out rc
    out=$("$jamdem" "$@" 2>&1)
    rc=$?
    if [ "$rc" -ne "$code" ]; then
        fail "jamdem $* exited $rc, expected $code"; echo "$out"
    elif ! grep -q -- "$pattern" <<<"$out"; then
        fail "jamdem $* output lacks '$pattern'"; echo "$out"
    else
        echo "ok: jamdem $*"
    fi
    if [ "$code" -eq 2 ] && [ "$(wc -l <<<"$out")" -ne 1 ]; then
        fail "jamdem $* error is not one line"; echo "$out"
    fi
}

expect 0 "overdamped" -- regimes --size-ratio 0.15 --x-small 0.1
expect 0 "N_L = 177" -- regimes --size-ratio 0.15 --x-small 0.1
expect 0 "4.340082e-08" -- regimes --size-ratio 0.15 --x-small 0.1
expect 2 "size_ratio.*(0, 1\]" -- regimes --size-ratio 1.5
expect 2 "size_ratio.*(0, 1\]" -- regimes --size-ratio 0
expect 2 "x_small.*\[0, 1\]" -- regimes --x-small -0.1
expect 2 "particles" -- regimes --particles 1
expect 2 "restitution.*(0, 1\]" -- regimes --restitution 1.5
expect 2 "--no-such-flag" -- regimes --no-such-flag

data=$(cd "$(dirname "$0")/../data" && pwd)
expect 0 "contacts = 947" -- analyze "$data/lammps_frames.dump.gz" --frame 1
expect 0 "Z_SL = 2.6400" -- analyze "$data/lammps_frames.dump.gz" --frame 1
expect 0 "rattlers = 52, Z\* = 6.7581" -- analyze "$data/lammps_scaled.dump"
expect 0 "frame 1 " -- analyze "$data/lammps_frames.dump.gz" --json "$work/a.json"
if grep -q '"z_network"' "$work/a.json" && grep -q '"timestep": 62000' "$work/a.json"; then
    echo "ok: analyze --json wrote the frames"
else
    fail "analyze --json output lacks the frames"
fi
expect 0 "N = 3, phi = 0.001113, contacts = 0" -- analyze "$data/three_spheres.data"
expect 2 "frame.*\[0, 1\]" -- analyze "$data/lammps_frames.dump.gz" --frame 2
expect 2 "threshold" -- analyze "$data/lammps_frames.dump.gz" --threshold -1
expect 2 "stiffness" -- analyze "$data/lammps_frames.dump.gz" --stiffness 0
printf 'ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0.1 0.1 0.1 0.05\n' >"$work/cut.dump"
expect 2 "cut.dump:10: file ends after 1 of 2 atoms" -- analyze "$work/cut.dump"
expect 2 "no_such_file" -- analyze "$data/no_such_file.dump"
# A box narrower than twice the reach of the neighbour grid: two spheres (R = 0.26 m, linear
# k_n = 1e5 N/m) 0.5 m apart touch through both x images, each overlap 0.02 m: U = 2 k α²/2 =
# 40 J, p = 2 r k α / (3 V) = 666.67 Pa. The same two at one position are an error.
tiny='ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n'
printf "$tiny"'1 1 0.25 0.5 0.5 0.26\n2 1 0.75 0.5 0.5 0.26\n' >"$work/tiny.dump"
expect 0 "contacts = 2, Z = 2.0000" -- analyze "$work/tiny.dump"
expect 0 "p = 6.666667e+02 Pa (virial 6.666667e+02 Pa)" -- analyze "$work/tiny.dump"
expect 0 "E_pot = 4.000000e+01 J" -- analyze "$work/tiny.dump"
printf "$tiny"'1 1 0.25 0.5 0.5 0.26\n2 1 0.25 0.5 0.5 0.26\n' >"$work/same.dump"
expect 2 "atoms 1 and 2 are at the same position" -- analyze "$work/same.dump"
printf "$tiny"'1 1 0.25 0.5 0.5 0.6\n2 1 0.75 0.5 0.5 0.26\n' >"$work/huge.dump"
expect 2 "below the largest diameter 1.2 m" -- analyze "$work/huge.dump"
expect 0 "X_S\* = .* = 0.2647, phi = .* = 0.8704" -- furnas
expect 0 "0.5000    1.2800    0.7805    0.7805" -- furnas --step 0.1
expect 2 "phi-rcp.*(0, 1)" -- furnas --phi-rcp 1.5
expect 2 "step.*\[1e-4, 1\]" -- furnas --step 0

finish
