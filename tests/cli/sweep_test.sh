#!/usr/bin/env bash
# `jamdem sweep`: results do not depend on --jobs; a sweep killed mid-way resumes without
# recomputing or losing a finished point, and ends with the same tables as a straight sweep;
# --tables-only tabulates what is finished without computing anything.
source "$(dirname "$0")/common.sh" "$@"
args=(-q "$configs/quick_diagram.toml" --set system.particles=400 --set protocol.phi_max=0.75
      --set protocol.phi_end=0.62 --set protocol.compression_rate=0.02
      --set protocol.decompression_rate=0.005 --set relaxation.max_steps=5000
      --set "sweep.size_ratios=[0.5, 1.0]" --set "sweep.x_small=[0.0, 0.2]" --set sweep.seeds=2)
# Columns without wall_seconds (18th), which is the only thing allowed to differ.
table() { cut -d, -f1-17,19 "$1"; }

"$jamdem" sweep "${args[@]}" -j 1 -o "$work/serial" >/dev/null || fail "serial sweep failed"
"$jamdem" sweep "${args[@]}" -j 2 -o "$work/parallel" >/dev/null || fail "parallel sweep failed"
[ "$(grep -c '^0.5,\|^1,' "$work/serial/points.csv")" -eq 6 ] || fail "expected 6 points"
[ "$(ls "$work/serial/points" | wc -l)" -eq 4 ] || fail "expected 4 runs (X_S = 0 shared by every δ)"
grep -q '^0.5,0,1,.*,points/d1_x0_s1$' "$work/serial/points.csv" || fail "(0.5, 0) should read the run d1_x0_s1"
cmp -s <(table "$work/serial/points.csv") <(table "$work/parallel/points.csv") \
    && echo "ok: points.csv identical for -j 1 and -j 2" || fail "-j 1 and -j 2 differ"
cmp -s "$work/serial/summary.csv" "$work/parallel/summary.csv" \
    && echo "ok: summary.csv identical" || fail "summary.csv differs between -j 1 and -j 2"
grep -q '^0.5,0.2,2,' "$work/serial/summary.csv" || fail "summary.csv lacks the (0.5, 0.2) row over 2 seeds"

# Kill after the first point has finished, then resume.
"$jamdem" sweep "${args[@]}" -j 1 -o "$work/killed" >/dev/null &
pid=$!
for _ in $(seq 1 1200); do
    [ "$(grep -c '^[01]' "$work/killed/points.csv" 2>/dev/null)" -ge 1 ] && break
    sleep 0.05
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
first=$(grep '^[01]' "$work/killed/points.csv" | head -1 | cut -d, -f19)
[ -n "$first" ] || fail "no point finished before the kill"
stamp=$(stat -c %Y "$work/killed/$first/states.csv")
sleep 1
"$jamdem" sweep "${args[@]}" -j 1 -o "$work/killed" >/dev/null || fail "resumed sweep failed"
[ "$(stat -c %Y "$work/killed/$first/states.csv")" = "$stamp" ] \
    && echo "ok: finished point $first was not recomputed" || fail "finished point $first was recomputed"
cmp -s <(table "$work/serial/points.csv") <(table "$work/killed/points.csv") \
    && echo "ok: killed and resumed sweep equals the straight one" || fail "resumed sweep differs"

# A results tree as git keeps it (.gitignore: no checkpoint, start, time series or snapshots)
# is complete: a sweep on it computes nothing and writes the same tables.
cp -r "$work/serial" "$work/committed"
find "$work/committed/points" \( -name checkpoint.bin -o -name start.data -o -name timeseries.csv \) -delete
find "$work/committed/points" -name snapshots -type d -prune -exec rm -rf {} +
sleep 1
touch "$work/before"
"$jamdem" sweep "${args[@]}" -j 1 -o "$work/committed" >/dev/null || fail "sweep on the kept files failed"
newer() { find "$work/committed/points" -newer "$work/before" -type f ! -name jamdem.lock; }
[ -z "$(newer)" ] && echo "ok: a results tree without checkpoints is complete: nothing recomputed" \
    || fail "a kept point was recomputed: $(newer | head -3)"
cmp -s <(table "$work/serial/points.csv") <(table "$work/committed/points.csv") \
    && echo "ok: its tables equal the straight sweep's" || fail "tables from the kept files differ"

# --tables-only on a grid larger than what is finished: the tables of the finished points, the
# runs missing counted, nothing computed or created.
cp -r "$work/committed" "$work/partial"
rm -f "$work/partial"/*.csv
touch "$work/before"
out=$("$jamdem" sweep "${args[@]}" --set "sweep.x_small=[0.0, 0.2, 0.3]" -o "$work/partial" \
      --tables-only) || fail "--tables-only failed: $out"
grep -q '^jamdem sweep: 6 of 8 points finished .*; 2 runs not finished, first d0.5_x0.3_s1$' <<<"$out" \
    && echo "ok: --tables-only counts 6 of 8 points finished, 2 runs missing" \
    || fail "--tables-only reports: $(head -1 <<<"$out")"
[ "$(ls "$work/partial/points" | wc -l)" -eq 4 ] || fail "--tables-only created run directories"
[ -z "$(find "$work/partial/points" -newer "$work/before" ! -name jamdem.lock)" ] \
    || fail "--tables-only wrote into the points"
cmp -s <(table "$work/serial/points.csv") <(table "$work/partial/points.csv") \
    && cmp -s "$work/serial/summary.csv" "$work/partial/summary.csv" \
    && echo "ok: its tables equal the straight sweep's over the finished points" \
    || fail "--tables-only tables differ from the straight sweep's"
# Points computed with other settings: refused in one line naming a point, tables untouched.
cp "$work/partial/points.csv" "$work/points_before.csv"
out=$("$jamdem" sweep "${args[@]}" --set relaxation.max_steps=4000 -o "$work/partial" \
      --tables-only 2>&1 >/dev/null)
rc=$?
[ "$rc" -eq 2 ] && [ "$(wc -l <<<"$out")" -eq 1 ] && grep -q 'points/d.*another configuration' <<<"$out" \
    && cmp -s "$work/points_before.csv" "$work/partial/points.csv" \
    && echo "ok: --tables-only over points of another configuration: exit 2, '$out'" \
    || fail "--tables-only over foreign points: exit $rc, '$out'"

finish
