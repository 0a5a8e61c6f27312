#!/usr/bin/env bash
# Smoke test: every example config runs to completion, shrunk by overrides to a few seconds.
set -u
jamdem=$1
configs=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
for config in "$configs"/*.toml; do
    name=$(basename "$config" .toml)
    if "$jamdem" run -q "$config" -o "$work/$name" \
        --set system.particles=2000 --set protocol.phi_max=0.70 --set protocol.phi_end=0.66 \
        --set protocol.delta_phi=0.01 --set protocol.compression_rate=0.05 \
        --set protocol.decompression_rate=0.01 --set relaxation.max_steps=2000 >"$work/$name.log" 2>&1 \
        && [ "$(grep -c '^[0-9]' "$work/$name/states.csv")" -ge 4 ] && [ -f "$work/$name/summary.json" ]; then
        echo "ok: $name"
    else
        echo "FAIL: $name"; cat "$work/$name.log"; failures=$((failures + 1))
    fi
done
echo "$failures failed"
[ "$failures" -eq 0 ]
