#!/usr/bin/env bash
# CLI behaviour: valid commands exit 0, bad input exits 2 with one line naming the option.
set -u
jamdem=$1
failures=0

expect() {  # expect CODE PATTERN -- ARGS...
    local code=$1 pattern=$2
    shift 3
    local out rc
    out=$("$jamdem" "$@" 2>&1)
    rc=$?
    if [ "$rc" -ne "$code" ]; then
        echo "FAIL: jamdem $* exited $rc, expected $code"; echo "$out"; failures=$((failures + 1))
    elif ! grep -q -- "$pattern" <<<"$out"; then
        echo "FAIL: jamdem $* output lacks '$pattern'"; echo "$out"; failures=$((failures + 1))
    else
        echo "ok: jamdem $*"
    fi
    if [ "$code" -eq 2 ] && [ "$(wc -l <<<"$out")" -ne 1 ]; then
        echo "FAIL: jamdem $* error is not one line"; echo "$out"; failures=$((failures + 1))
    fi
}

expect 0 "overdamped" -- regimes --size-ratio 0.15 --x-small 0.1
expect 0 "N_L = 177" -- regimes --size-ratio 0.15 --x-small 0.1
expect 0 "4.340082e-08" -- regimes --size-ratio 0.15 --x-small 0.1
expect 2 "size-ratio.*(0, 1\]" -- regimes --size-ratio 1.5
expect 2 "size-ratio.*(0, 1\]" -- regimes --size-ratio 0
expect 2 "x-small.*\[0, 1\]" -- regimes --x-small -0.1
expect 2 "particles" -- regimes --particles 1
expect 2 "restitution.*(0, 1\]" -- regimes --restitution 1.5
expect 2 "--no-such-flag" -- regimes --no-such-flag
expect 0 "neighbor-list rebuilds" -- demo --particles 200 --steps 2000 --phi-max 0.5

echo "$failures failed"
[ "$failures" -eq 0 ]
