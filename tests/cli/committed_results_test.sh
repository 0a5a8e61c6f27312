#!/usr/bin/env bash
# The committed results are complete for the sweep files that made them: every finished point
# of results/paper (its onset sweep, and the preset at φ_max = 0.94) and of
# results/finite_size/nl<N_L> (the finite-size sweep with system.large_particles = N_L) is read
# back by `jamdem sweep` of its config file without computing anything, whatever changed in the
# code since (the config's printer, keys added with their defaults); committed tables
# (points.csv, summary.csv, furnas.csv) are those `jamdem sweep --tables-only` writes from the
# committed points. The preset and its onset sweep are complete: `jamdem sweep` of either whole
# config computes nothing on a fresh checkout. Usage:
# committed_results_test.sh JAMDEM REPO_ROOT
source "$(dirname "$0")/common.sh" "$1"
repo=$2
checked=0
# "whole": the committed points are the whole sweep; "points": a part of it, read back point by point.
sweeps=("whole results/paper configs/paper_sweep.toml" "whole results/paper/onset configs/paper_onset_sweep.toml"
        "points results/paper/phi_max_0.94 configs/paper_sweep.toml --set protocol.phi_max=0.94")
for dir in "$repo"/results/finite_size/nl*/; do
    [ -d "$dir" ] || continue
    large=$(basename "$dir" | sed 's/^nl//')
    sweeps+=("points results/finite_size/nl$large configs/finite_size_sweep.toml --set system.large_particles=$large")
done
for entry in "${sweeps[@]}"; do
    set -- $entry
    mode=$1
    shift
    tree=$repo/$1 config=$repo/$2
    extra=("${@:3}")
    [ -d "$tree/points" ] || continue
    copy="$work/$(echo "$1" | tr / _)"
    mkdir -p "$copy"
    cp -r "$tree/points" "$copy/"
    touch "$work/before"
    if [ "$mode" = whole ]; then
        # A missing point would be computed (and found below); the limit keeps that short.
        out=$(timeout 300 "$jamdem" sweep "$config" -o "$copy" "${extra[@]}" 2>&1) \
            || fail "$1: the whole sweep failed or computed for minutes: $(echo "$out" | tail -n 2)"
        total=$(echo "$out" | sed -n 's|^points \([0-9]*\)/\([0-9]*\) done.*|\1 \2|p' | tail -n 1)
        read -r done all <<<"$total"
        [ -n "$all" ] && [ "$done" = "$all" ] || fail "$1: the sweep did not finish its points: $total"
        checked=$((checked + all))
    fi
    for summary in "$copy"/points/*/summary.json; do
        [ "$mode" = points ] || break
        [ -e "$summary" ] || continue
        point=$(/usr/bin/python3 -c 'import json, sys
j = json.load(open(sys.argv[1]))
print(j["system"]["size_ratio"], j["system"]["x_small_requested"], j["seed"])' "$summary")
        read -r delta x seed <<<"$point"
        out=$("$jamdem" sweep -q "$config" -o "$copy" "${extra[@]}" --set "sweep.size_ratios=[$delta]" \
              --set "sweep.x_small=[$x]" --set "sweep.seeds=[$seed]" 2>&1) \
            || fail "$1: point δ = $delta, X_S = $x, seed $seed: sweep failed: $out"
        checked=$((checked + 1))
    done
    changed=$(find "$copy/points" -newer "$work/before" -type f ! -name jamdem.lock | head -3)
    [ -z "$changed" ] && echo "ok: $1: every committed point reads back complete ($mode)" \
        || fail "$1: points were computed: $changed"
    # Committed tables are those of the committed points (`jamdem sweep --tables-only`).
    [ -e "$tree/points.csv" ] || continue
    "$jamdem" sweep -q "$config" -o "$copy" "${extra[@]}" --tables-only >/dev/null \
        || fail "$1: --tables-only failed"
    for t in points.csv summary.csv furnas.csv; do
        cmp -s "$tree/$t" "$copy/$t" && echo "ok: $1/$t is the table of the committed points" \
            || fail "$1/$t differs from the tables of the committed points"
    done
done
echo "ok: $checked committed points checked"
finish
