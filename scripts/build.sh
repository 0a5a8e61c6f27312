#!/usr/bin/env bash
# Configures (once) and builds the release preset: build/release/apps/jamdem/jamdem.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/release/CMakeCache.txt ] || cmake --preset release -G Ninja >/dev/null
cmake --build --preset release -j "$(nproc)"
