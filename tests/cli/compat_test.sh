#!/usr/bin/env bash
# Run directories written by older jamdems (tests/data/compat/): killed ones, by jamdem at
# bbaebd7 (checkpoint format 2) and at 4dac8d2 (format 3), resume and end with the states.csv and
# timeseries.csv that an uninterrupted run of this jamdem writes; the finished one (bbaebd7) is
# reported complete and left as it is.
#   compat_test.sh JAMDEM DATA_DIR
source "$(dirname "$0")/common.sh" "$1"
data=$2
config=$data/tiny.toml
"$jamdem" run -q "$config" -o "$work/straight" >/dev/null || fail "uninterrupted run failed"

for format in 2 3; do
    killed=$work/format${format}_killed
    cp -r "$data/format${format}_killed" "$killed"
    out=$("$jamdem" run -q "$config" -o "$killed" 2>&1); rc=$?
    [ "$rc" -eq 0 ] && grep -q "^resumed and finished" <<<"$out" \
        && echo "ok: format-$format checkpoint resumed" || fail "format-$format checkpoint: rc $rc: $out"
    for f in states.csv timeseries.csv; do
        cmp -s "$work/straight/$f" "$killed/$f" && echo "ok: format $format: $f identical to an uninterrupted run" \
            || fail "$f of the resumed format-$format run differs from an uninterrupted run"
    done
done

cp -r "$data/format2_finished" "$work/finished"
out=$("$jamdem" run -q "$config" -o "$work/finished" 2>&1); rc=$?
[ "$rc" -eq 0 ] && grep -q "is already complete (21 static states)" <<<"$out" \
    && echo "ok: finished format-2 run reported complete" || fail "finished run: rc $rc: $out"
cmp -s "$data/format2_finished/states.csv" "$work/finished/states.csv" \
    && [ ! -e "$work/finished/checkpoint.bin" ] && echo "ok: finished run left as it was" \
    || fail "the finished run was changed"
cmp -s "$data/format2_finished/states.csv" "$work/straight/states.csv" \
    && echo "ok: its states.csv is this jamdem's" || fail "the finished run's states differ from this jamdem's"

# An older format still is refused, in one line, as written by an older jamdem (exit code 2).
cp -r "$data/format2_killed" "$work/format1"
printf '1' | dd of="$work/format1/checkpoint.bin" bs=1 seek=6 conv=notrunc status=none
out=$("$jamdem" run -q "$config" -o "$work/format1" 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] && [ "$(wc -l <<<"$out")" -eq 1 ] && grep -q "checkpoint.bin: written by an older jamdem" <<<"$out" \
    && echo "ok: format 1 refused: $out" || fail "format 1: rc $rc: $out"
finish
