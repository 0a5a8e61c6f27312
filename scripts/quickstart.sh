#!/usr/bin/env bash
# README's first command: install what is missing, build, run the main job on its default.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/release/apps/jamdem/jamdem run configs/quickstart.toml -o runs/quickstart "$@"
