#!/usr/bin/env bash
# `jamdem run` as a user meets it: bad configs exit 2 with one line and leave no output; a run
# killed mid-way resumes to results identical, byte for byte, to an uninterrupted run.
source "$(dirname "$0")/common.sh" "$@"

bad() {  # bad PATTERN -- ARGS...: exit 2, one line matching PATTERN, no run directory
    local pattern=$1
    shift 2
    rm -rf "$work/out"
    local out rc
    out=$("$jamdem" run -q -o "$work/out" "$@" 2>&1 >/dev/null)
    rc=$?
    [ "$rc" -eq 2 ] || fail "run $* exited $rc, expected 2: $out"
    [ "$(wc -l <<<"$out")" -eq 1 ] || fail "run $*: error is not one line: $out"
    grep -q -- "$pattern" <<<"$out" || fail "run $*: '$out' lacks '$pattern'"
    [ ! -e "$work/out" ] || fail "run $* left output behind"
    echo "ok: bad input $* -> $out"
}

printf '[system]\nsizeratio = 0.5\n' > "$work/unknown.toml"
bad "system.sizeratio" -- "$work/unknown.toml"
bad "system.size_ratio.*(0, 1\]" -- --set system.size_ratio=0
bad "system.size_ratio.*(0, 1\]" -- --set system.size_ratio=1.2
bad "system.x_small.*\[0, 1\]" -- --set system.x_small=1.5
bad "protocol.phi_max.*initial_phi" -- --set protocol.phi_max=0.25
bad "system.particles.*\[2," -- --set system.particles=1
bad "material.stiffness" -- --set material.stiffness=-1e5
bad "no_such.toml" -- "$work/no_such.toml"

# A run going wrong stops with exit code 3, naming the step, the particles and what to change.
out=$("$jamdem" run -q "$configs/quickstart.toml" -o "$work/overlap" --set system.particles=300 \
      --set health.max_relative_overlap=0.01 --set health.check_every=100 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 3 ] && grep -q "step [0-9]*: particles [0-9]* and [0-9]* overlap" <<<"$out" \
    && grep -q "compression_rate" <<<"$out" && echo "ok: run going wrong -> $out" \
    || fail "overlap stop: rc $rc: $out"

# States stopped at relaxation.max_steps are counted, and a warning names the key and their φ.
out=$("$jamdem" run -q "$configs/energy_minimisation.toml" -o "$work/capped" \
      --set system.particles=300 --set protocol.phi_end=0.70 --set relaxation.max_steps=200 \
      2>&1 >"$work/capped.out"); rc=$?
summary=$(grep "^finished:" "$work/capped.out")
read -r states converged < <(sed -E 's/^finished: ([0-9]+) static states \(([0-9]+) converged\).*/\1 \2/' \
                             <<<"$summary")
[ "$rc" -eq 0 ] && [ "$converged" -lt "$states" ] && grep -q \
    "^warning: $((states - converged)) static states stopped at relaxation.max_steps = 200 .*phi = 0\.[0-9]" \
    <<<"$out" && echo "ok: unconverged states warned: $out" || fail "capped states: rc $rc: $out / $summary"
out=$("$jamdem" run -q "$configs/energy_minimisation.toml" -o "$work/uncapped" \
      --set system.particles=300 --set protocol.phi_end=0.70 2>&1 >/dev/null)
grep -q "^warning" <<<"$out" && fail "converged run warned: $out" || echo "ok: converged run, no warning"
# summary.json gives the size of the last checkpoint, the one left in the directory.
bytes=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["checkpoint"]["bytes"])' \
        "$work/uncapped/summary.json")
[ "$bytes" -gt 0 ] && [ "$bytes" -eq "$(stat -c %s "$work/uncapped/checkpoint.bin")" ] \
    && echo "ok: summary.json checkpoint bytes: $bytes" \
    || fail "summary.json checkpoint bytes $bytes, checkpoint.bin $(stat -c %s "$work/uncapped/checkpoint.bin")"
# summary.json's wall seconds by phase add up to its wall_seconds, each phase that ran took
# time, and the process's peak memory is there.
phases_add_up() {  # phases_add_up SUMMARY_JSON: prints the phases' seconds, or why not (rc 1)
    /usr/bin/python3 - "$1" 2>&1 <<'PY'

import json, sys
s = json.load(open(sys.argv[1]))
p = s["wall_seconds_by_phase"]
assert list(p) == ["random_start", "compression", "relaxation_at_phi_max", "decompression"], p
assert all(v > 0 for v in p.values()), p
assert abs(sum(p.values()) - s["wall_seconds"]) <= 1e-9 * s["wall_seconds"], (p, s["wall_seconds"])
assert s["peak_rss_bytes"] > 2**20, s["peak_rss_bytes"]
print(" ".join(f"{k} {v:.3f}" for k, v in p.items()), "peak", s["peak_rss_bytes"])
PY
}
if line=$(phases_add_up "$work/uncapped/summary.json"); then
    echo "ok: wall seconds by phase add up: $line"
else
    fail "wall seconds by phase: $line"
fi
# summary.json says how the run's threads shared its steps (dynamics.exchange).
threads=$(/usr/bin/python3 -c 'import json, sys; t = json.load(open(sys.argv[1]))["threads"]
print(t["dynamics"], t["exchange"], t["passes_on_copies"] + t["passes_in_place"])' \
          "$work/uncapped/summary.json")
[ "$threads" = "1 auto 0" ] && echo "ok: summary.json threads: $threads" \
    || fail "summary.json threads: '$threads', expected '1 auto 0' (one thread: no shared passes)"
"$jamdem" run -q "$configs/quickstart.toml" -o "$work/copies" --set system.particles=300 \
    --set dynamics.threads=2 --set dynamics.exchange=copies >/dev/null 2>&1
threads=$(/usr/bin/python3 -c 'import json, sys; t = json.load(open(sys.argv[1]))["threads"]
print(t["dynamics"], t["exchange"], t["passes_on_copies"] > 0, t["passes_in_place"])' \
          "$work/copies/summary.json")
[ "$threads" = "2 copies True 0" ] && echo "ok: summary.json threads: $threads" \
    || fail "summary.json threads: '$threads', expected '2 copies True 0'"

# Kill and resume: the same small run, once straight through, once killed after a checkpoint.
kill_and_resume() {  # kill_and_resume [--early] NAME ARGS...: --early kills at the first
    local early=0      # checkpoint (mid-compression for quasistatic runs), else after a state
    [ "$1" = "--early" ] && { early=1; shift; }
    local name=$1
    shift
    local args=("$@")
    local straight="$work/$name.straight" killed="$work/$name.killed"
    "$jamdem" run "${args[@]}" -o "$straight" >/dev/null || fail "$name: straight run failed"
    "$jamdem" run "${args[@]}" -o "$work/$name.three" --set output.threads=3 >/dev/null \
        || fail "$name: 3-thread run failed"
    for f in states.csv timeseries.csv; do
        cmp -s "$straight/$f" "$work/$name.three/$f" \
            && echo "ok: $name: $f identical with 3 relaxation threads" \
            || fail "$name: $f depends on the thread count"
    done
    "$jamdem" run "${args[@]}" -o "$killed" >/dev/null &
    local pid=$!
    for _ in $(seq 1 600); do
        [ -f "$killed/checkpoint.bin" ] && { [ "$early" -eq 1 ] || grep -q "^[0-9]" "$killed/states.csv" 2>/dev/null; } && break
        sleep 0.05
    done
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    [ -f "$killed/summary.json" ] && fail "$name: the run finished before it could be killed"
    local out
    out=$("$jamdem" run "${args[@]}" -o "$killed")
    grep -q "resumed" <<<"$out" || fail "$name: second run did not resume: $out"
    cmp -s <(grep -v '^directory' "$straight/config.toml") <(grep -v '^directory' "$killed/config.toml") \
        || fail "$name: config.toml differs beyond output.directory"
    for f in states.csv timeseries.csv; do
        cmp -s "$straight/$f" "$killed/$f" && echo "ok: $name: $f identical after kill and resume" \
            || fail "$name: $f differs after kill and resume"
    done
    for f in "$straight/snapshots/"*; do
        [ -e "$f" ] || continue  # no snapshots (output.snapshot_every = 0)
        cmp -s "$f" "$killed/snapshots/$(basename "$f")" || fail "$name: snapshot $(basename "$f") differs"
    done
    local line
    if line=$(phases_add_up "$killed/summary.json"); then
        echo "ok: $name: wall seconds by phase add up after kill and resume: $line"
    else
        fail "$name: wall seconds by phase after kill and resume: $line"
    fi
    out=$("$jamdem" run "${args[@]}" -o "$killed")
    grep -q "already complete" <<<"$out" || fail "$name: third run did not report completion: $out"
}
kill_and_resume dynamic -q "$configs/quickstart.toml" --set system.particles=300 \
    --set output.checkpoint_every=3000 --set protocol.phi_end=0.62
kill_and_resume quasistatic -q "$configs/energy_minimisation.toml" --set system.particles=300 \
    --set output.checkpoint_every=3000 --set protocol.phi_end=0.62
# Bidisperse, killed between two compression jumps: the jump targets follow φ, whose solid
# volume the checkpoint keeps (summed again over re-sorted radii it differs in the last bit).
kill_and_resume --early compression -q "$configs/energy_minimisation.toml" --set system.particles=400 \
    --set system.size_ratio=0.5 --set system.x_small=0.2 --set output.checkpoint_every=3000 \
    --set protocol.phi_end=0.62 --set output.snapshot_every=0
kill_and_resume adaptive -q "$configs/energy_minimisation.toml" --set system.particles=300 \
    --set output.checkpoint_every=3000 --set protocol.phi_end=0.62 \
    --set protocol.coarse_delta_phi=0.01 --set protocol.compression_force_ratio=0.01

# A different configuration must not resume someone else's run.
out=$("$jamdem" run -q "$configs/quickstart.toml" -o "$work/dynamic.killed" 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] && grep -q "different configuration" <<<"$out" && echo "ok: foreign run refused" \
    || fail "foreign config: rc $rc: $out"

finish
