#!/usr/bin/env bash
# Sixteen kinds of hostile input, each one line naming the key or file and exit code 2, with
# nothing written: non-finite and out-of-range values, unknown keys, a seed beyond 64 bits, an
# unstable time step, random bytes, truncated files, NaN coordinates, negative radii.
source "$(dirname "$0")/common.sh" "$@"
data=$(cd "$(dirname "$0")/../data" && pwd)

bad() {  # bad PATTERN -- ARGS...: exit 2, one line matching PATTERN, no output directory
    local pattern=$1
    shift 2
    rm -rf "$work/out"
    local out rc
    out=$("$jamdem" "$@" 2>&1 >/dev/null)
    rc=$?
    [ "$rc" -eq 2 ] || fail "$* exited $rc, expected 2: $out"
    [ "$(wc -l <<<"$out")" -eq 1 ] || fail "$*: error is not one line: $out"
    grep -q -- "$pattern" <<<"$out" || fail "$*: '$out' lacks '$pattern'"
    [ ! -e "$work/out" ] || fail "$* left output behind"
    echo "ok: $* -> $out"
}
run=(run -q -o "$work/out")

bad "system.size_ratio" -- "${run[@]}" --set system.size_ratio=nan
bad "system.x_small" -- "${run[@]}" --set system.x_small=inf
bad "material.stiffness" -- "${run[@]}" --set material.stiffness=-inf
bad "protocol.phi_max" -- "${run[@]}" --set protocol.phi_max=nan
bad "dynamics.time_step" -- "${run[@]}" --set dynamics.time_step=nan
bad "relaxation.max_steps" -- "${run[@]}" --set relaxation.max_steps=-1
printf '[system]\nparticles = 300\n[nonsense]\nx = 1\n' >"$work/section.toml"
bad "nonsense" -- "${run[@]}" "$work/section.toml"
bad "system.seed" -- "${run[@]}" --set system.seed=12345678901234567890
bad "dynamics.time_step" -- "${run[@]}" --set dynamics.time_step=1e-3
printf '[sweep]\nsize_ratios = [0.5]\nx_small = [nan]\nseeds = 1\n' >"$work/sweep.toml"
bad "x_small" -- sweep -q "$work/sweep.toml" -o "$work/out"

LC_ALL=C awk 'BEGIN { srand(7); for (i = 0; i < 4096; i++) printf "%c", int(rand() * 256) }' >"$work/random.dump"
printf 'ITEM: ' | cat - "$work/random.dump" >"$work/random_item.dump"
bad "random_item.dump" -- analyze "$work/random_item.dump"
bad "random.dump" -- analyze "$work/random.dump"
gzip -c "$data/lammps_scaled.dump" | head -c 3000 >"$work/cut.dump.gz"
bad "cut.dump.gz" -- analyze "$work/cut.dump.gz"
sed '12s/^\([^ ]* [^ ]*\) [^ ]*/\1 nan/' "$data/lammps_scaled.dump" >"$work/nan.dump"
bad "nan.dump:12" -- analyze "$work/nan.dump"
sed '12s/^[^ ]*/-0.0015/' "$data/lammps_scaled.dump" >"$work/negative.dump"
bad "negative.dump:12" -- analyze "$work/negative.dump"
sed 's/^2 2 0.0015 /2 2 -0.0015 /' "$data/three_spheres.data" >"$work/negative.data"
bad "negative.data" -- analyze "$work/negative.data"

finish
