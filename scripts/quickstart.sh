#!/usr/bin/env bash
# README's first command: install what is missing, build, run the main job on its default —
# a coarse jamming diagram (configs/quick_diagram.toml) and its figures in runs/quick_diagram/.
# Arguments go to `jamdem sweep` (e.g. --jobs 1, or --set key=value).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/release/apps/jamdem/jamdem sweep configs/quick_diagram.toml "$@"
/usr/bin/python3 python/plot_sweep.py runs/quick_diagram
