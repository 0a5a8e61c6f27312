#!/usr/bin/env bash
# Two processes on one directory: a second run on a live run's directory exits 5 naming the
# holder; SIGKILL releases the lock; two sweeps on one directory share the points (none computed
# twice) and both end with the tables of a single sweep.
source "$(dirname "$0")/common.sh" "$@"

run=(run "$configs/quickstart.toml" --set system.particles=300 --set protocol.phi_end=0.55
     --set output.checkpoint_every=2000)
"$jamdem" "${run[@]}" -q -o "$work/busy" >/dev/null &
pid=$!
for _ in $(seq 1 600); do
    [ -f "$work/busy/checkpoint.bin" ] && break
    sleep 0.05
done
out=$("$jamdem" "${run[@]}" -q -o "$work/busy" 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 5 ] && [ "$(wc -l <<<"$out")" -eq 1 ] \
    && grep -q "output.directory = $work/busy: in use by process $pid on $(hostname)" <<<"$out" \
    && echo "ok: second run on a busy directory -> $out" || fail "busy directory: rc $rc: $out"
kill -0 "$pid" 2>/dev/null || fail "the first run ended before the second was tried"
kill -9 "$pid"
wait "$pid" 2>/dev/null
out=$("$jamdem" "${run[@]}" -q -o "$work/busy" 2>&1); rc=$?
[ "$rc" -eq 0 ] && grep -q "resumed" <<<"$out" && echo "ok: SIGKILL released the lock: resumed" \
    || fail "after SIGKILL: rc $rc: $out"

# Two sweeps at once on one directory, each one point at a time, against a single sweep.
# Short points of the dynamic protocol.
sweep=(sweep "$configs/quick_diagram.toml" -j 1 --set protocol.kind=dynamic --set system.particles=400
       --set protocol.phi_max=0.75 --set protocol.phi_end=0.62 --set protocol.compression_rate=0.02
       --set protocol.decompression_rate=0.005 --set relaxation.max_steps=5000
       --set "sweep.size_ratios=[0.5, 1.0]" --set "sweep.x_small=[0.0, 0.2]" --set sweep.seeds=2)
table() { cut -d, -f1-17,19 "$1"; }  # all columns but wall_seconds (18th)
"$jamdem" "${sweep[@]}" -q -o "$work/single" >/dev/null || fail "single sweep failed"
"$jamdem" "${sweep[@]}" -o "$work/shared" >"$work/a.out" 2>&1 &
a=$!
"$jamdem" "${sweep[@]}" -o "$work/shared" >"$work/b.out" 2>&1 &
b=$!
wait "$a"; rc_a=$?
wait "$b"; rc_b=$?
[ "$rc_a" -eq 0 ] && [ "$rc_b" -eq 0 ] && echo "ok: both concurrent sweeps exit 0" \
    || { fail "concurrent sweeps exited $rc_a and $rc_b"; cat "$work/a.out" "$work/b.out"; }
runs=$(ls "$work/single/points" | wc -l)
computed=$(cat "$work/a.out" "$work/b.out" | grep -c "computed)")
names=$(cat "$work/a.out" "$work/b.out" | grep -o "([^ ]* computed)" | sort -u | wc -l)
[ "$computed" -eq "$runs" ] && [ "$names" -eq "$runs" ] && echo "ok: $runs runs, each computed once by the two sweeps" \
    || { fail "$computed computations for $runs runs"; cat "$work/a.out" "$work/b.out"; }
grep -q "skipped for now: .*in use by process" "$work/a.out" "$work/b.out" \
    && echo "ok: a sweep skipped a point the other held" || fail "no point was found busy"
for t in points.csv summary.csv; do
    cmp -s <(table "$work/single/$t") <(table "$work/shared/$t") \
        && echo "ok: $t of the shared directory equals the single sweep's" \
        || fail "$t of the concurrent sweeps differs from the single sweep's"
done
ls "$work/shared" "$work/shared/points"/* | grep -q '\.tmp\.' && fail "temporary files left behind"

# A sweep waiting for a point whose holder dies resumes that point itself.
"$jamdem" "${sweep[@]}" -q -o "$work/orphan" >/dev/null 2>&1 &
a=$!
for _ in $(seq 1 600); do
    ls "$work/orphan/points/"*/checkpoint.bin >/dev/null 2>&1 && break
    sleep 0.05
done
"$jamdem" "${sweep[@]}" -o "$work/orphan" >"$work/c.out" 2>&1 &
b=$!
for _ in $(seq 1 600); do
    grep -q "skipped for now" "$work/c.out" && break
    sleep 0.05
done
kill -9 "$a"
wait "$a" 2>/dev/null
wait "$b" || fail "the sweep waiting for a killed sweep's point failed"
grep -q "skipped for now" "$work/c.out" || fail "the second sweep found no point busy"
cmp -s <(table "$work/single/points.csv") <(table "$work/orphan/points.csv") \
    && echo "ok: the waiting sweep resumed the killed sweep's point" \
    || { fail "tables after the holder's death differ"; cat "$work/c.out"; }

finish
