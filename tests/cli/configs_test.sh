#!/usr/bin/env bash
# Smoke test: every example config runs to completion, shrunk by overrides to a few seconds.
# Run configs go through `jamdem run`, sweep configs (with a [sweep] section) through
# `jamdem sweep` reduced to one point.
source "$(dirname "$0")/common.sh" "$@"
shrink=(--set system.particles=2000 --set protocol.phi_max=0.70 --set protocol.phi_end=0.66
        --set protocol.delta_phi=0.01 --set protocol.compression_rate=0.05
        --set protocol.decompression_rate=0.01 --set relaxation.max_steps=2000
        --set protocol.coarse_delta_phi=0)
for config in "$configs"/*.toml; do
    name=$(basename "$config" .toml)
    if grep -q '^\[sweep\]' "$config"; then
        "$jamdem" sweep -q "$config" -o "$work/$name" "${shrink[@]}" \
            --set "sweep.size_ratios=[0.5]" --set "sweep.x_small=[0.3]" --set sweep.seeds=1 \
            >"$work/$name.log" 2>&1
        rc=$?
        states="$work/$name/points/d0.5_x0.3_s1/states.csv"
        table="$work/$name/points.csv"
    else
        "$jamdem" run -q "$config" -o "$work/$name" "${shrink[@]}" >"$work/$name.log" 2>&1
        rc=$?
        states="$work/$name/states.csv"
        table="$work/$name/summary.json"
    fi
    if [ "$rc" -eq 0 ] && [ -f "$table" ] && [ "$(grep -c '^[0-9]' "$states")" -ge 4 ]; then
        echo "ok: $name"
    else
        fail "$name"; cat "$work/$name.log"
    fi
done
finish
