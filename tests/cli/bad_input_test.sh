#!/usr/bin/env bash
# Seventeen kinds of hostile input, each one line naming the key or file and exit code 2, with
# nothing written: non-finite and out-of-range values, unknown keys, a seed beyond 64 bits, an
# unstable time step, random bytes, truncated files, NaN coordinates, negative radii; a checkpoint whose arrays do not fit its
# run; and tables asked of a sweep directory that holds no points.
source "$(dirname "$0")/common.sh" "$@"
configs=$(cd "$(dirname "$0")/../../configs" && pwd)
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
bad "sweep.directory" -- sweep -q "$configs/quick_diagram.toml" -o "$work/out" --tables-only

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

# A checkpoint whose lengths fit its bytes but whose particles do not fit the run: a species
# index beyond the run's two (the first particle's byte of the species array).
"$jamdem" run -q "$configs/quickstart.toml" --set system.particles=300 --set protocol.phi_end=0.62 \
    -o "$work/corrupt" >/dev/null || fail "the run to corrupt failed"
rm "$work/corrupt/summary.json"  # else the finished run is read back from its kept files
/usr/bin/python3 - "$work/corrupt/checkpoint.bin" <<'PY'
import struct, sys
path = sys.argv[1]
b = bytearray(open(path, "rb").read())
u64 = lambda at: struct.unpack_from("<Q", b, at)[0]
at = 8                                  # magic
at += 8 + u64(at)                       # config text
at += 8 + u64(at)                       # protocol block: name,
at += 8                                 # version,
at += 8 + u64(at)                       # bytes (checkpoint format 3)
at += 8 + 8 + 8 + 72                    # step count, strain rate, solid volume, box
for size in (24, 24, 24, 8, 8):         # position, velocity, force, radius, inverse mass
    at += 8 + size * u64(at)
assert u64(at) == 300, u64(at)          # the species array
b[at + 8] = 7
open(path, "wb").write(b)
PY
out=$("$jamdem" run -q "$configs/quickstart.toml" --set system.particles=300 \
      --set protocol.phi_end=0.62 -o "$work/corrupt" 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] && grep -q "checkpoint.bin: truncated or corrupt" <<<"$out" \
    && echo "ok: inconsistent checkpoint -> $out" || fail "inconsistent checkpoint: rc $rc: $out"

finish
