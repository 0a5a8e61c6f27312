#!/usr/bin/env bash
# Golden regression: three short runs whose states.csv and timeseries.csv must hash to the
# committed values in tests/data/golden/ (release build, x86-64, g++): a DEM cycle, the same on
# two threads (the same bits), and an energy-minimisation branch with adaptive decompression.
# A change of results is a deliberate update of those files (the reason in its commit):
#   golden_test.sh JAMDEM CONFIGS GOLDEN_DIR --update
source "$(dirname "$0")/common.sh" "$1" "$2"
golden=$3
update=${4:-}
small=(--set system.particles=400 --set system.size_ratio=0.5 --set system.x_small=0.3
       --set system.seed=4 --set protocol.phi_end=0.62 --set output.snapshot_every=0)
run() {  # run NAME ARGS...: the run's hashes against tests/data/golden/NAME.sha256
    local name=$1
    shift
    "$jamdem" run -q "$@" "${small[@]}" -o "$work/$name" >/dev/null || { fail "$name: run failed"; return; }
    (cd "$work/$name" && sha256sum states.csv timeseries.csv) >"$work/$name.sha256"
    if [ "$update" = --update ]; then
        cp "$work/$name.sha256" "$golden/$name.sha256"
        echo "updated: $golden/$name.sha256"
    elif cmp -s "$work/$name.sha256" "$golden/$name.sha256"; then
        echo "ok: $name: states.csv and timeseries.csv as committed"
    else
        fail "$name: results differ from tests/data/golden/$name.sha256 ($(grep -o '"phi_j": [0-9.]*' "$work/$name/summary.json" | head -1))"
    fi
}
run dem "$configs/quickstart.toml" --set protocol.phi_max=0.72 --set protocol.compression_rate=0.01 \
    --set protocol.decompression_rate=0.002
run dem_two_threads "$configs/quickstart.toml" --set protocol.phi_max=0.72 \
    --set protocol.compression_rate=0.01 --set protocol.decompression_rate=0.002 --set dynamics.threads=2
run adaptive "$configs/energy_minimisation.toml" --set protocol.phi_max=0.72 \
    --set protocol.delta_phi=0.002 --set protocol.coarse_delta_phi=0.01 --set protocol.compression_delta_phi=0.01
cmp -s "$golden/dem.sha256" "$golden/dem_two_threads.sha256" \
    && echo "ok: two threads give the one-thread bits" || fail "two threads differ from one"
finish
