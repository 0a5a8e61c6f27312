#!/usr/bin/env bash
# README's second command: build and run the default test suite (label "slow" excluded).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --preset release "$@"
